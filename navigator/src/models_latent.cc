#include "o4a/core/errors.h"
#include "o4a/core/ik_class.h"
#include "o4a/learn/models.h"
#include "o4a/navigator/latent_model.h"

namespace o4a::nav {
namespace {

class ModelsLatent : public LatentModel {
 public:
  ModelsLatent(std::shared_ptr<const learn::Models> models, int env)
      : models_(std::move(models)), env_(env) {}
  int dim() const override { return models_->dim(); }
  Embedding Embed(const Image& front, const Image& back) const override {
    return models_->Embed(front, back);
  }
  void Forward(const Embedding& x, const std::vector<std::int8_t>& actions,
               std::vector<float>* out) const override {
    const int n = static_cast<int>(actions.size()), d = dim();
    std::vector<float> xs(static_cast<std::size_t>(n) * d);
    for (int k = 0; k < n; ++k)
      std::copy(x.begin(), x.end(), xs.begin() + static_cast<std::ptrdiff_t>(k) * d);
    out->resize(xs.size());
    models_->ForwardKinematics(xs.data(), actions.data(), n, out->data());
  }
  void Attractor(const float* xs, int count, const Embedding& goal, float* out) const override {
    const int d = dim();
    std::vector<float> goals(static_cast<std::size_t>(count) * d);
    for (int k = 0; k < count; ++k)
      std::copy(goal.begin(), goal.end(), goals.begin() + static_cast<std::ptrdiff_t>(k) * d);
    models_->Geodesic(env_, xs, goals.data(), count, out);
  }
  std::vector<float> IkLogits(const Embedding& x, const Embedding& y) const override {
    std::vector<float> logits(kNumIkClasses);
    models_->InverseKinematicsLogits(x.data(), y.data(), 1, logits.data());
    return logits;
  }
  double StepDistance() const override { return models_->info().step_distance; }

 private:
  std::shared_ptr<const learn::Models> models_;
  int env_;
};

}  // namespace

std::unique_ptr<LatentModel> MakeModelsLatent(std::shared_ptr<const learn::Models> models,
                                              const std::string& env) {
  if (!models->has_fk())
    throw InputError("bundle", "fk", "the bundle has no forward kinematics f: run `o4a train fk` first");
  const int index = models->GeodesicIndex(env);
  if (index < 0) {
    std::string known;
    for (const auto& e : models->info().geodesic_envs) known += (known.empty() ? "" : ", ") + e;
    throw InputError("bundle", "geodesic",
                     "no geodesic regressor for environment '" + env +
                         "' (it has: " + (known.empty() ? "none" : known) + ")");
  }
  return std::make_unique<ModelsLatent>(std::move(models), index);
}

}  // namespace o4a::nav
