#pragma once
// What the navigator needs of a trained model, as an interface: embed views (h), predict the
// embedding after an action (f), the geodesic attractor (p+), and f†'s logits. The bundle
// implements it (ModelsLatent); tests implement it analytically, without any network.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "o4a/core/observation.h"

namespace o4a::learn {
class Models;
}

namespace o4a::nav {

using Embedding = std::vector<float>;

class LatentModel {
 public:
  virtual ~LatentModel() = default;
  virtual int dim() const = 0;
  virtual Embedding Embed(const Image& front, const Image& back) const = 0;
  // f(x, a) for each action of `actions` (Action ids), written row after row into `out`.
  virtual void Forward(const Embedding& x, const std::vector<std::int8_t>& actions,
                       std::vector<float>* out) const = 0;
  // p+(x_k, goal) for `count` rows of `xs`.
  virtual void Attractor(const float* xs, int count, const Embedding& goal, float* out) const = 0;
  // f† logits (NOT_CONNECTED, STOP, FORWARD, LEFT, RIGHT) of the pair (x, y).
  virtual std::vector<float> IkLogits(const Embedding& x, const Embedding& y) const = 0;
  // d_h of one action (the median over consecutive training frames); 0 when unknown.
  virtual double StepDistance() const { return 0.0; }
};

// The bundle's models for one environment's geodesic regressor. InputError when the bundle
// has no forward kinematics or no p+ for `env` (use a bundle trained on that map).
std::unique_ptr<LatentModel> MakeModelsLatent(std::shared_ptr<const learn::Models> models,
                                              const std::string& env);

}  // namespace o4a::nav
