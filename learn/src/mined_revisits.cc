#include "mined_revisits.h"

#include <algorithm>
#include <vector>

#include "ik_predictions.h"
#include "o4a/core/ik_class.h"
#include "o4a/learn/torch_runtime.h"

namespace o4a::learn {
namespace {
// The kinds of a mined row (its fourth column).
constexpr std::int64_t kRevisit = 0, kRevisitFar = 1, kRegisteredFar = 2, kRegisteredNear = 3;
}  // namespace

torch::Tensor MineRevisits(BackboneNet& backbone, IkNet& ik, const FrameStore& store, const Chains& pieces,
                           const RevisitSearch& search, double far_m, const RegisteredSearch* registered,
                           const std::function<bool(std::int32_t)>& keep, bool bfloat16) {
  torch::NoGradGuard no_grad;
  backbone->eval();
  Embeddings e;
  e.num = store.size();
  e.dim = 0;
  constexpr std::int64_t kChunk = 512;
  for (std::int64_t begin = 0; begin < e.num; begin += kChunk) {
    std::vector<std::int64_t> idx;
    for (std::int64_t i = begin; i < std::min(e.num, begin + kChunk); ++i) idx.push_back(i);
    const auto x =
        [&] {
          const BFloat16Autocast autocast(bfloat16);
          return backbone->forward(CameraImages(store, idx, 0), CameraImages(store, idx, 1));
        }()
            .to(torch::kFloat32)
            .contiguous();
    if (e.dim == 0) {
      e.dim = x.size(1);
      e.values.resize(static_cast<size_t>(e.num * e.dim));
    }
    std::copy_n(x.data_ptr<float>(), x.numel(), e.values.data() + begin * e.dim);
  }
  backbone->train();
  const LabelledPairs pairs = FindRevisits(pieces, e, search, keep);
  LabelledPairs across;
  if (registered)
    across = FindRegisteredPairs(
                 pieces, e, search.steps, *registered,
                 [&](const auto& from, const auto& to) { return IkClasses(ik, e, from, to); },
                 [&](std::int32_t t) { return !keep(t); })
                 .train;
  auto rows = torch::empty({static_cast<std::int64_t>(pairs.size() + across.size()), 4}, torch::kInt64);
  auto r = rows.accessor<std::int64_t, 2>();
  constexpr int kNotConnected = ToInt(IkClass::kNotConnected);
  for (size_t k = 0; k < pairs.size(); ++k) {
    r[k][0] = pairs.from[k];
    r[k][1] = pairs.to[k];
    r[k][2] = pairs.label[k];
    r[k][3] = pairs.label[k] == kNotConnected && pairs.distance_m[k] > far_m ? kRevisitFar : kRevisit;
  }
  for (size_t k = 0; k < across.size(); ++k) {
    const auto row = static_cast<std::int64_t>(pairs.size() + k);
    r[row][0] = across.from[k];
    r[row][1] = across.to[k];
    r[row][2] = across.label[k];
    r[row][3] = across.distance_m[k] > registered->far_m ? kRegisteredFar : kRegisteredNear;
  }
  return rows;
}

RevisitPool PoolOf(const torch::Tensor& rows) {
  RevisitPool pool;
  const auto r = rows.accessor<std::int64_t, 2>();
  for (std::int64_t k = 0; k < rows.size(0); ++k) {
    pool.from.push_back(r[k][0]);
    pool.to.push_back(r[k][1]);
    pool.label.push_back(r[k][2]);
    pool.far.push_back(r[k][3] == kRevisitFar || r[k][3] == kRegisteredFar);
    (r[k][2] != ToInt(IkClass::kNotConnected) ? pool.connected : pool.not_connected).push_back(k);
  }
  return pool;
}

MinedCounts CountMined(const torch::Tensor& rows) {
  MinedCounts c;
  const auto r = rows.accessor<std::int64_t, 2>();
  for (std::int64_t k = 0; k < rows.size(0); ++k) {
    ++(r[k][2] != ToInt(IkClass::kNotConnected) ? c.connected : c.not_connected);
    c.far += r[k][3] == kRevisitFar || r[k][3] == kRegisteredFar;
    c.registered += r[k][3] == kRegisteredFar || r[k][3] == kRegisteredNear;
    c.registered_near += r[k][3] == kRegisteredNear;
  }
  return c;
}

}  // namespace o4a::learn
