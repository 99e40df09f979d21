#include "o4a/learn/models.h"

#include <Eigen/Dense>

#include "backbone.h"
#include "forward_kinematics.h"
#include "geodesic_regressor.h"
#include "inverse_kinematics.h"
#include "module_io.h"
#include "o4a/core/errors.h"

namespace o4a::learn {

namespace {

using RowMatrix = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// An MLP's weights copied out of libtorch: y = W x + b with ReLU between layers.
struct EigenMlp {
  std::vector<RowMatrix> w;  // out × in
  std::vector<Eigen::VectorXf> b;

  explicit EigenMlp(const Mlp& mlp) {
    for (const auto& layer : mlp->layers) {
      const auto weight = layer->weight.detach().contiguous();
      const auto bias = layer->bias.detach().contiguous();
      w.emplace_back(Eigen::Map<const RowMatrix>(weight.data_ptr<float>(), weight.size(0), weight.size(1)));
      b.emplace_back(Eigen::Map<const Eigen::VectorXf>(bias.data_ptr<float>(), bias.size(0)));
    }
  }
  // Rows of `x` are inputs; returns rows of outputs. Row by row (matrix-vector
  // products): for the few rows of navigation this beats Eigen's GEMM (BENCHMARKS.md).
  RowMatrix Forward(const RowMatrix& x) const {
    RowMatrix out(x.rows(), w.back().rows());
    Eigen::VectorXf v, y;
    for (Eigen::Index r = 0; r < x.rows(); ++r) {
      v = x.row(r).transpose();
      for (size_t i = 0; i < w.size(); ++i) {
        y.noalias() = w[i] * v;
        y += b[i];
        if (i + 1 < w.size()) y = y.cwiseMax(0.0f);
        v.swap(y);
      }
      out.row(r) = v.transpose();
    }
    return out;
  }
};

torch::Tensor Wrap(const float* data, int rows, int cols) {
  return torch::from_blob(const_cast<float*>(data), {rows, cols}, torch::kFloat32);
}

}  // namespace

struct Models::Impl {
  BundleInfo info;
  BackboneNet backbone{nullptr};
  IkNet ik{nullptr};
  FkNet fk{nullptr};
  std::vector<GeodesicNet> geodesic;
  std::unique_ptr<EigenMlp> ik_eigen, fk_eigen;
  std::vector<EigenMlp> geo_code_eigen, geo_head_eigen;
  std::vector<float> geo_scale;
};

Models::Models() : impl_(std::make_unique<Impl>()) {}
Models::~Models() = default;

std::unique_ptr<Models> Models::Load(const std::string& dir) {
  std::unique_ptr<Models> m(new Models());
  Impl& p = *m->impl_;
  p.info = ReadBundleInfo(dir);
  if (!p.info.has_local)
    throw InputError(dir + "/bundle.yaml", "modules.local", "the bundle has no trained backbone yet");
  torch::NoGradGuard no_grad;
  p.backbone = BackboneNet(p.info.model);
  LoadModule(p.backbone, BackbonePath(dir));
  p.backbone->eval();
  p.ik = IkNet(p.info.model);
  LoadModule(p.ik, InverseKinematicsPath(dir));
  p.ik_eigen = std::make_unique<EigenMlp>(p.ik->mlp);
  if (p.info.has_fk) {
    p.fk = FkNet(p.info.model);
    LoadModule(p.fk, ForwardKinematicsPath(dir));
    p.fk_eigen = std::make_unique<EigenMlp>(p.fk->mlp);
  }
  for (const auto& env : p.info.geodesic_envs) {
    GeodesicNet g(p.info.model);
    LoadModule(g, GeodesicPath(dir, env));
    p.geo_code_eigen.emplace_back(g->code);
    p.geo_head_eigen.emplace_back(g->head);
    p.geo_scale.push_back(g->scale.item<float>());
    p.geodesic.push_back(g);
  }
  return m;
}

const BundleInfo& Models::info() const { return impl_->info; }
int Models::dim() const { return impl_->info.model.embedding_dim; }
int Models::code_dim() const { return impl_->info.model.geo_code_dim; }
bool Models::has_fk() const { return impl_->info.has_fk; }

int Models::GeodesicIndex(const std::string& env) const {
  const auto& envs = impl_->info.geodesic_envs;
  for (size_t i = 0; i < envs.size(); ++i)
    if (envs[i] == env) return static_cast<int>(i);
  return -1;
}

void Models::Embed(const std::uint8_t* front, const std::uint8_t* back, int count, float* out) const {
  torch::NoGradGuard no_grad;
  const int h = impl_->info.model.image_height, w = impl_->info.model.image_width;
  auto f = torch::from_blob(const_cast<std::uint8_t*>(front), {count, h, w, 3}, torch::kUInt8);
  auto b = torch::from_blob(const_cast<std::uint8_t*>(back), {count, h, w, 3}, torch::kUInt8);
  const auto x = impl_->backbone->forward(ImagesToTensor(f), ImagesToTensor(b)).contiguous();
  std::memcpy(out, x.data_ptr<float>(), sizeof(float) * count * dim());
}

std::vector<float> Models::Embed(const Image& front, const Image& back) const {
  const auto& m = impl_->info.model;
  if (front.width != m.image_width || front.height != m.image_height || back.width != m.image_width ||
      back.height != m.image_height)
    throw InputError("observation", "",
                     "image size " + std::to_string(front.width) + "x" + std::to_string(front.height) +
                         " differs from the bundle's " + std::to_string(m.image_width) + "x" +
                         std::to_string(m.image_height));
  std::vector<float> x(static_cast<size_t>(dim()));
  Embed(front.rgb.data(), back.rgb.data(), 1, x.data());
  return x;
}

void Models::InverseKinematicsLogits(const float* xi, const float* xj, int count, float* logits) const {
  const int n = dim();
  RowMatrix in(count, 2 * n);
  in.leftCols(n) = Eigen::Map<const RowMatrix>(xi, count, n);
  in.rightCols(n) = Eigen::Map<const RowMatrix>(xj, count, n);
  Eigen::Map<RowMatrix>(logits, count, kNumIkClasses) = impl_->ik_eigen->Forward(in);
}

int Models::ik_hidden() const { return impl_->info.model.ik_hidden; }

void Models::InverseKinematicsHalves(const float* x, int count, float* a, float* b) const {
  torch::NoGradGuard no_grad;
  const int n = dim(), h = ik_hidden();
  const auto& first = impl_->ik->mlp->layers[0];
  const auto xs = Wrap(x, count, n);
  const auto ha = torch::addmm(first->bias, xs, first->weight.slice(1, 0, n).t()).contiguous();
  const auto hb = torch::mm(xs, first->weight.slice(1, n, 2 * n).t()).contiguous();
  std::memcpy(a, ha.data_ptr<float>(), sizeof(float) * count * h);
  std::memcpy(b, hb.data_ptr<float>(), sizeof(float) * count * h);
}

void Models::InverseKinematicsLogitsFromHalves(const float* a, const float* b, const std::int32_t* i,
                                               const std::int32_t* j, int count, float* logits,
                                               Precision precision) const {
  torch::NoGradGuard no_grad;
  const int h = ik_hidden();
  std::vector<std::int64_t> ii(i, i + count), jj(j, j + count);
  const auto ti = torch::from_blob(ii.data(), {count}, torch::kInt64);
  const auto tj = torch::from_blob(jj.data(), {count}, torch::kInt64);
  // Only the rows named are read, so the halves are wrapped with their full extent by the caller.
  const std::int64_t rows = std::max(ti.max().item<std::int64_t>(), tj.max().item<std::int64_t>()) + 1;
  const auto ta = torch::from_blob(const_cast<float*>(a), {rows, h}, torch::kFloat32);
  const auto tb = torch::from_blob(const_cast<float*>(b), {rows, h}, torch::kFloat32);
  const auto type = precision == Precision::kBFloat16 ? torch::kBFloat16 : torch::kFloat32;
  auto x = torch::relu(ta.index_select(0, ti) + tb.index_select(0, tj)).to(type);
  const auto& layers = impl_->ik->mlp->layers;
  for (size_t k = 1; k < layers.size(); ++k) {
    x = torch::addmm(layers[k]->bias.to(type), x, layers[k]->weight.to(type).t());
    if (k + 1 < layers.size()) x = torch::relu(x);
  }
  x = x.to(torch::kFloat32).contiguous();
  std::memcpy(logits, x.data_ptr<float>(), sizeof(float) * count * kNumIkClasses);
}

// Batches above this size go through libtorch (OpenBLAS GEMM), below through Eigen.
constexpr int kEigenMaxRows = 8;

void Models::ForwardKinematics(const float* x, const std::int8_t* actions, int count, float* out) const {
  O4A_CHECK(impl_->fk_eigen != nullptr, "the bundle has no forward kinematics head");
  if (count > kEigenMaxRows) return ForwardKinematicsTorch(x, actions, count, out);
  const int n = dim();
  RowMatrix in = RowMatrix::Zero(count, n + 4);
  in.leftCols(n) = Eigen::Map<const RowMatrix>(x, count, n);
  for (int k = 0; k < count; ++k) {
    O4A_CHECK(actions[k] >= 0 && actions[k] < 4, "action id out of range");
    in(k, n + actions[k]) = 1.0f;
  }
  Eigen::Map<RowMatrix>(out, count, n) =
      impl_->fk_eigen->Forward(in) + Eigen::Map<const RowMatrix>(x, count, n);
}

void Models::Geodesic(int env, const float* xs, const float* xt, int count, float* out) const {
  O4A_CHECK(env >= 0 && env < static_cast<int>(impl_->geodesic.size()), "unknown geodesic regressor");
  if (count > kEigenMaxRows) return GeodesicTorch(env, xs, xt, count, out);
  const int n = dim();
  const auto& code = impl_->geo_code_eigen[env];
  const RowMatrix diff = code.Forward(Eigen::Map<const RowMatrix>(xt, count, n)) -
                         code.Forward(Eigen::Map<const RowMatrix>(xs, count, n));
  const RowMatrix y = impl_->geo_head_eigen[env].Forward(diff);
  for (int k = 0; k < count; ++k) {
    const float v = y(k, 0);
    out[k] = ((v > 0 ? v : std::expm1(v)) + 1.0f) * impl_->geo_scale[env];  // (ELU + 1) · scale
  }
}

void Models::GeodesicCode(int env, const float* x, int count, float* out) const {
  O4A_CHECK(env >= 0 && env < static_cast<int>(impl_->geodesic.size()), "unknown geodesic regressor");
  Eigen::Map<RowMatrix>(out, count, code_dim()) =
      impl_->geo_code_eigen[env].Forward(Eigen::Map<const RowMatrix>(x, count, dim()));
}

void Models::ForwardKinematicsTorch(const float* x, const std::int8_t* actions, int count, float* out) const {
  torch::NoGradGuard no_grad;
  std::vector<std::int64_t> a(actions, actions + count);
  const auto y = impl_->fk->forward(Wrap(x, count, dim()), torch::from_blob(a.data(), {count}, torch::kInt64))
                     .contiguous();
  std::memcpy(out, y.data_ptr<float>(), sizeof(float) * count * dim());
}

void Models::GeodesicTorch(int env, const float* xs, const float* xt, int count, float* out) const {
  torch::NoGradGuard no_grad;
  const auto y = impl_->geodesic[env]->forward(Wrap(xs, count, dim()), Wrap(xt, count, dim())).contiguous();
  std::memcpy(out, y.data_ptr<float>(), sizeof(float) * count);
}

}  // namespace o4a::learn
