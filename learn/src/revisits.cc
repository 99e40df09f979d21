#include "revisits.h"

#include <cmath>

namespace o4a::learn {

LabelledPairs FindRevisits(const Chains& c, const Embeddings& e, const RevisitSearch& search,
                           const std::function<bool(std::int32_t)>& keep) {
  LabelledPairs out;
  const double r2 = search.radius * search.radius;
  for (std::int32_t t = 0; t < static_cast<std::int32_t>(c.traj_begin.size()); ++t) {
    if (!keep(t)) continue;
    for (std::int64_t i = c.traj_begin[t]; i < c.traj_end[t]; ++i)
      for (std::int64_t j = i + search.min_offset + 1; j < c.traj_end[t]; ++j) {
        const float *a = e.row(i), *b = e.row(j);
        double d2 = 0;
        for (std::int64_t k = 0; k < e.dim && d2 < r2; ++k) d2 += (a[k] - b[k]) * (a[k] - b[k]);
        if (d2 >= r2) continue;
        const Motion m = IntegrateActions(c.actions, i, j, search.steps);
        const float distance = static_cast<float>(std::hypot(m.x, m.y));
        out.Add(i, j, IkClassOf(m, search.steps, search.tolerance), distance);
        out.Add(j, i, IkClassOf(m.Inverse(), search.steps, search.tolerance), distance);
      }
  }
  return out;
}

}  // namespace o4a::learn
