#pragma once
// The torch-free inference interface to a trained bundle, used by the navigator and
// the analysis tools: embed observations with h, and evaluate f†, f and p+ on batches
// of embeddings. The heads run as plain Eigen forward passes of the same weights
// (faster than libtorch for the small batches of navigation, see BENCHMARKS.md).
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "o4a/core/observation.h"
#include "o4a/learn/bundle.h"

namespace o4a::learn {

class Models {
 public:
  // Loads every module the bundle lists; InputError on a bad or incomplete bundle.
  static std::unique_ptr<Models> Load(const std::string& bundle_dir);
  ~Models();

  const BundleInfo& info() const;
  int dim() const;
  bool has_fk() const;
  // Index of an environment's geodesic regressor, -1 when absent.
  int GeodesicIndex(const std::string& env) const;

  // h on `count` observations of H×W×3 uint8 images each.
  void Embed(const std::uint8_t* front, const std::uint8_t* back, int count, float* out) const;
  std::vector<float> Embed(const Image& front, const Image& back) const;
  // f†: logits (NOT_CONNECTED, STOP, FORWARD, LEFT, RIGHT) for pairs (xi[k], xj[k]).
  void InverseKinematicsLogits(const float* xi, const float* xj, int count, float* logits) const;
  // f† for many pairs (graph building): the first layer's two halves per node,
  // a = Wa x + b1 and b = Wb x (count × ik_hidden each), then the logits of pairs
  // (i[k], j[k]) from those halves. Runs through libtorch (large batches); bfloat16 runs
  // the hidden layers in about a third of the time on CPUs with AVX512-BF16 (rounding activations
  // and weights: the graph builder scores its near ties again in float32).
  enum class Precision { kFloat32, kBFloat16 };
  int ik_hidden() const;
  void InverseKinematicsHalves(const float* x, int count, float* a, float* b) const;
  void InverseKinematicsLogitsFromHalves(const float* a, const float* b, const std::int32_t* i,
                                         const std::int32_t* j, int count, float* logits,
                                         Precision precision = Precision::kFloat32) const;
  // f: predicted embedding after action a (0..3) from x.
  void ForwardKinematics(const float* x, const std::int8_t* actions, int count, float* out) const;
  // p+ of one environment for pairs (xs[k], xt[k]); non-negative.
  void Geodesic(int env, const float* xs, const float* xt, int count, float* out) const;
  // g(x), the geodesic regressor's code (what the PCA renderings show).
  void GeodesicCode(int env, const float* x, int count, float* out) const;
  int code_dim() const;

  // The same heads through libtorch, for the benchmark that picks the backend.
  void ForwardKinematicsTorch(const float* x, const std::int8_t* actions, int count, float* out) const;
  void GeodesicTorch(int env, const float* xs, const float* xt, int count, float* out) const;

 private:
  Models();
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace o4a::learn
