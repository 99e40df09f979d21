// Cross-checks against the Python peers on the shared benchmark point sets (the floor with
// two holes): our Isomap against scikit-learn's, our alpha persistence against GUDHI's.
// ./run installs the peers (python3-sklearn, python3-gudhi), so these never skip.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "floorplan_points.h"
#include "o4a/analysis/alpha_persistence.h"
#include "o4a/analysis/embedding_quality.h"
#include "o4a/analysis/isomap.h"
#include "test_util.h"

namespace o4a::analysis {
namespace {

const std::string kPython = "/usr/bin/python3";

std::string Script(const std::string& name) {
  return std::string(O4A_SOURCE_DIR) + "/tests/analysis/" + name;
}

TEST(PeerCrossCheck, IsomapMatchesOrBeatsScikitLearnAtN2000) {
  const std::string dir = test::TempDir();
  const PointTable truth = test::FloorPlanPoints(2000);
  const PointTable lifted = test::LiftFloorPlan(truth);
  WritePointTableNpy(truth, dir + "/truth.npy");
  WritePointTableNpy(lifted, dir + "/points.npy");
  const std::string cmd = kPython + " " + Script("sklearn_isomap_peer.py") + " " + dir + "/points.npy " +
                          dir + "/truth.npy 10 " + dir + "/peer.json > /dev/null";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  std::ifstream in(dir + "/peer.json");
  const nlohmann::json peer = nlohmann::json::parse(in);

  IsomapOptions options;
  options.k = 10;
  const IsomapResult ours = IsomapFromPoints(lifted, options);
  ASSERT_EQ(ours.embedding.rows, 2000);
  const double disparity = ProcrustesDisparity(truth, ours.embedding);
  const double trust = Trustworthiness(lifted, ours.embedding, 10);
  RecordProperty("ours_disparity", std::to_string(disparity));
  RecordProperty("sklearn_disparity", peer["disparity"].dump());
  EXPECT_LE(disparity, peer["disparity"].get<double>() + 1e-4);
  EXPECT_GE(trust, peer["trustworthiness"].get<double>() - 1e-4);
  EXPECT_LT(disparity, 0.05);  // and it is a good embedding in absolute terms
}

struct Bar {
  int dim;
  double birth, death;
};

std::vector<Bar> ReadBars(const std::string& path) {
  std::vector<Bar> bars;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    std::stringstream s(line);
    std::string a, b, c;
    std::getline(s, a, ',');
    std::getline(s, b, ',');
    std::getline(s, c, ',');
    bars.push_back(
        {std::stoi(a), std::stod(b), c == "inf" ? std::numeric_limits<double>::infinity() : std::stod(c)});
  }
  return bars;
}

std::vector<Bar> Above(const std::vector<Bar>& bars, int dim, double min_persistence) {
  std::vector<Bar> out;
  for (const auto& b : bars)
    if (b.dim == dim && b.death - b.birth > min_persistence) out.push_back(b);
  std::sort(out.begin(), out.end(),
            [](const Bar& a, const Bar& b) { return a.death - a.birth > b.death - b.birth; });
  return out;
}

TEST(PeerCrossCheck, AlphaPersistenceEqualsGudhiAboveAThreshold) {
  const std::string dir = test::TempDir();
  const PointTable floor = test::FloorPlanPoints(5000);
  WritePointTableNpy(floor, dir + "/floor.npy");
  const std::string cmd = kPython + " " + Script("gudhi_alpha_peer.py") + " " + dir + "/floor.npy " + dir +
                          "/gudhi.csv > /dev/null";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  const std::vector<Bar> gudhi = ReadBars(dir + "/gudhi.csv");
  const PersistenceDiagram ours_diagram = AlphaPersistence2D(floor);
  std::vector<Bar> ours;
  for (const auto& b : ours_diagram.bars) ours.push_back({b.dim, b.birth, b.death});
  for (int dim : {0, 1})
    for (double threshold : {0.02, 0.1, 0.5}) {
      const auto a = Above(ours, dim, threshold), b = Above(gudhi, dim, threshold);
      ASSERT_EQ(a.size(), b.size()) << "dim " << dim << " threshold " << threshold;
      for (std::size_t i = 0; i < a.size(); ++i) {
        EXPECT_NEAR(a[i].birth, b[i].birth, 1e-9);
        if (std::isinf(b[i].death))
          EXPECT_TRUE(std::isinf(a[i].death));
        else
          EXPECT_NEAR(a[i].death, b[i].death, 1e-9);
      }
    }
  EXPECT_EQ(Above(ours, 1, 0.5).size(), 2u);  // the floor's two holes
}

}  // namespace
}  // namespace o4a::analysis
