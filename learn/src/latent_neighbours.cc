#include "latent_neighbours.h"

#include <nanoflann.hpp>
#include <utility>
#include <vector>

namespace o4a::learn {

namespace {

// nanoflann adaptor over a range of rows.
struct EmbeddingCloud {
  const Embeddings& e;
  std::int64_t begin, count;
  size_t kdtree_get_point_count() const { return static_cast<size_t>(count); }
  float kdtree_get_pt(size_t i, size_t d) const { return e.row(begin + static_cast<std::int64_t>(i))[d]; }
  template <class Box>
  bool kdtree_get_bbox(Box&) const {
    return false;
  }
};
using KdTree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<float, EmbeddingCloud>,
                                                   EmbeddingCloud, -1, std::uint32_t>;

}  // namespace

void ForEachPairWithin(const Embeddings& e, std::int64_t begin, std::int64_t end, double radius,
                       const std::function<void(std::int64_t, std::int64_t)>& visit,
                       const std::function<void(std::int64_t)>& after_row) {
  if (end <= begin) return;
  EmbeddingCloud cloud{e, begin, end - begin};
  KdTree tree(static_cast<int>(e.dim), cloud, nanoflann::KDTreeSingleIndexAdaptorParams(20));
  tree.buildIndex();
  std::vector<std::pair<std::uint32_t, float>> found;
  const float r2 = static_cast<float>(radius * radius);
  for (std::int64_t i = begin; i < end; ++i) {
    found.clear();
    tree.radiusSearch(e.row(i), r2, found, nanoflann::SearchParams(32, 0.0f, false));
    for (const auto& f : found) {
      const std::int64_t j = begin + f.first;
      if (j != i) visit(i, j);
    }
    if (after_row) after_row(i - begin + 1);
  }
}

}  // namespace o4a::learn
