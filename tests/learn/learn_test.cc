// The learning pipeline on a tiny dataset (32×32 views, a few hundred frames): losses
// fall, f† beats chance, the graph finds true loop closures, resume is exact, bundles
// round-trip, and bad bundles are rejected.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <numeric>

#include "../../learn/src/closure_verification.h"  // internal: f†'s closures checked against the actions
#include "../../learn/src/dead_reckoning.h"        // internal: the labels f† is refined on
#include "../../learn/src/dead_reckoning_agreement.h"  // internal: how far the actions hold
#include "../../learn/src/heading_labels.h"            // internal: p+'s heading-aware labels
#include "../../learn/src/registration.h"              // internal: trajectories registered through closures
#include "../../learn/src/revisits.h"                  // internal: the revisits h and f† learn from
#include "o4a/core/config.h"
#include "o4a/core/errors.h"
#include "o4a/learn/bundle.h"
#include "o4a/learn/graph_builder.h"
#include "o4a/learn/models.h"
#include "o4a/learn/torch_runtime.h"
#include "o4a/learn/train_heads.h"
#include "o4a/learn/train_local.h"
#include "o4a/sim/explorer.h"
#include "o4a/sim/map_loader.h"

namespace o4a::learn {
namespace {

namespace fs = std::filesystem;

const std::string& Root() {
  static const std::string root = [] {
    const char* base = std::getenv("O4A_TEST_TMP");
    // One folder per process: ctest runs each test in its own process, in parallel.
    const std::string dir =
        std::string(base ? base : "/tmp/o4a_test") + "/learn_fixture_" + std::to_string(getpid());
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
  }();
  return root;
}

ModelOptions TinyModel() {
  ModelOptions m;
  m.image_width = m.image_height = 32;
  m.embedding_dim = 16;
  m.feature_dim = 32;
  m.encoder_width = 8;
  m.ik_hidden = m.fk_hidden = m.geo_hidden = 64;
  m.geo_code_dim = 8;
  return m;
}

LocalTrainOptions TinyLocal(int steps) {
  LocalTrainOptions o;
  o.steps = steps;
  o.batch_size = 32;
  o.checkpoint_every = 10;
  o.log_every = 5;
  o.validation_fraction = 0.2;
  o.learning_rate = 2e-3;  // a tiny model learns faster than the paper's rate allows in seconds
  o.threads = 2;
  return o;
}

// A tiny dataset on the default map (which has loops), collected once.
const std::string& DataPath() {
  static const std::string path = [] {
    sim::SimulatorOptions so;
    so.camera.width = so.camera.height = 32;
    const sim::World world(sim::LoadMapServerYaml(std::string(O4A_SOURCE_DIR) + "/maps/apartment.yaml"), so,
                           "apartment");
    const std::string p = Root() + "/data.h5";
    DatasetWriter w(p, "");
    w.BeginEnvironment(sim::MakeEnvironmentInfo("apartment", "apartment", so, 1));
    sim::CollectOptions c;
    c.trajectories = 10;
    c.explorer.steps = 120;
    sim::CollectEnvironment(world, c, 1, &w, nullptr);
    w.EndEnvironment();
    w.Finish();
    return p;
  }();
  return path;
}

// One trained bundle shared by the tests that only read it.
const std::string& TrainedBundle() {
  static const std::string dir = [] {
    const std::string d = Root() + "/bundle";
    const auto data = DatasetReader::Open(DataPath());
    TrainLocal(data, TinyModel(), TinyLocal(800), d, "", false, nullptr);
    return d;
  }();
  return dir;
}

TEST(LearnOptions, DefaultsAreValid) {
  std::string why;
  EXPECT_TRUE(ModelOptions{}.IsValid(&why)) << why;
  EXPECT_TRUE(LocalTrainOptions{}.IsValid(&why)) << why;
  EXPECT_TRUE(FkTrainOptions{}.IsValid(&why)) << why;
  EXPECT_TRUE(GeodesicTrainOptions{}.IsValid(&why)) << why;
  EXPECT_TRUE(GraphBuildOptions{}.IsValid(&why)) << why;
  EXPECT_TRUE(IkRefineOptions{}.IsValid(&why)) << why;
  IkRefineOptions too_much;
  too_much.near_fraction = 0.9;
  EXPECT_FALSE(too_much.IsValid(&why));
  LocalTrainOptions uneven;
  uneven.snippet_length = 6;  // 128 pairs do not split into runs of 5
  EXPECT_FALSE(uneven.IsValid(&why));
  EXPECT_NE(why.find("snippet_length"), std::string::npos);
  const auto paper = Config::Load(std::string(O4A_SOURCE_DIR) + "/configs/paper.yaml");
  EXPECT_DOUBLE_EQ(LocalTrainOptions::FromConfig(paper).learning_rate, 5e-4);
  EXPECT_EQ(LocalTrainOptions::FromConfig(paper).lr_schedule, LrSchedule::kConstant);
  EXPECT_EQ(IkRefineOptions::FromConfig(paper).steps, 0);  // the paper's f† only
  const auto demo = Config::Load(std::string(O4A_SOURCE_DIR) + "/configs/demo.yaml");
  EXPECT_DOUBLE_EQ(LocalTrainOptions::FromConfig(demo).margin_neg, 10.0);
  EXPECT_DOUBLE_EQ(GraphBuildOptions::FromConfig(demo).radius, 6.0);
  EXPECT_DOUBLE_EQ(IkRefineOptions::FromConfig(demo).revisit_radius,
                   3.25);  // not the graph's candidate radius
  EXPECT_DOUBLE_EQ(LocalTrainOptions::FromConfig(demo).revisit_radius, 3.25);    // 0 in demo.yaml: train_ik's
  EXPECT_DOUBLE_EQ(LocalTrainOptions::FromConfig(paper).revisit_fraction, 0.0);  // no mining in the paper
  EXPECT_DOUBLE_EQ(GraphBuildOptions::FromConfig(paper).odometry_check_m, 0.0);  // every closure, the paper
  EXPECT_DOUBLE_EQ(GraphBuildOptions::FromConfig(demo).odometry_check_m,
                   IkRefineOptions::FromConfig(demo).registered_far_m);  // what f† was taught to reject
  Config checked = demo;  // train_local's registrations follow train_ik's key
  checked.Set("train_ik.registration_cycle_check=true");
  EXPECT_FALSE(IkRefineOptions::FromConfig(demo).registration_cycle_check);
  EXPECT_TRUE(IkRefineOptions::FromConfig(checked).registration_cycle_check);
  EXPECT_TRUE(LocalTrainOptions::FromConfig(checked).registration_cycle_check);
  EXPECT_FALSE(GeodesicTrainOptions::FromConfig(paper).relative_error);  // Eq. 3's squared error
  checked.Set("train_geodesic.relative_error=true");
  EXPECT_TRUE(GeodesicTrainOptions::FromConfig(checked).relative_error);
  GraphBuildOptions bad;
  bad.odometry_check_m = -1;
  EXPECT_FALSE(bad.IsValid(&why));
  EXPECT_NE(why.find("graph.odometry_check_m"), std::string::npos);
}

TEST(TrainLocal, LossFallsAndInverseKinematicsBeatsChance) {
  const auto data = DatasetReader::Open(DataPath());
  const std::string dir = Root() + "/local_quality";
  const auto s = TrainLocal(data, TinyModel(), TinyLocal(800), dir, "", false, nullptr);
  EXPECT_LT(s.final_loss, 0.7 * s.first_loss);
  EXPECT_GT(s.val_pairs, 100);
  // Five classes (chance 0.2); the most frequent action alone would score about 0.45.
  EXPECT_GT(s.val_action_accuracy, 0.5) << s.BriefReport();
  EXPECT_GT(s.val_connected_recall, 0.6) << s.BriefReport();
  EXPECT_GT(s.val_negative_accuracy, 0.9) << s.BriefReport();
  EXPECT_TRUE(fs::exists(dir + "/logs/local.csv"));
}

// Consecutive pairs from runs of 9 frames, the hard pairs inside the runs: 40 frames a step
// through h instead of 84 for the same 32 pairs, and it still learns.
TEST(TrainLocal, SnippetsOfConsecutiveFramesTrain) {
  const auto data = DatasetReader::Open(DataPath());
  LocalTrainOptions o = TinyLocal(800);
  o.snippet_length = 9;
  const auto s = TrainLocal(data, TinyModel(), o, Root() + "/local_snippets", "", false, nullptr);
  EXPECT_LT(s.final_loss, 0.7 * s.first_loss);
  EXPECT_GT(s.val_action_accuracy, 0.5) << s.BriefReport();
  EXPECT_GT(s.val_connected_recall, 0.6) << s.BriefReport();
  EXPECT_GT(s.val_negative_accuracy, 0.9) << s.BriefReport();
}

// The ranking term orders d_h within runs of frames as dead reckoning does, on held-out
// trajectories, more often than contrastive training alone. At this scale the gain is small
// against the training noise: with TinyLocal's seed set to 0–3, at 800 steps it held for 0, 2
// and 3 and not for 1 (equal); at 300 steps it failed on two of the four.
TEST(TrainLocal, RankingWithinSnippetsOrdersLatentDistancesByTheMotion) {
  const auto data = DatasetReader::Open(DataPath());
  LocalTrainOptions o = TinyLocal(800);
  o.snippet_length = 9;
  const auto plain = TrainLocal(data, TinyModel(), o, Root() + "/local_rank0", "", false, nullptr);
  o.rank_weight = 10.0;
  o.rank_margin = 1.0;
  const auto ranked = TrainLocal(data, TinyModel(), o, Root() + "/local_rank10", "", false, nullptr);
  ASSERT_GT(ranked.val_rank_triples, 1000);
  EXPECT_EQ(ranked.val_rank_triples, plain.val_rank_triples);
  EXPECT_GT(ranked.val_rank_agreement, plain.val_rank_agreement + 0.01) << ranked.BriefReport() << "\n"
                                                                        << plain.BriefReport();
  EXPECT_GT(ranked.val_action_accuracy, 0.4) << ranked.BriefReport();
  LocalTrainOptions pairs;
  pairs.rank_weight = 1.0;  // independent pairs have no runs to rank within
  std::string why;
  EXPECT_FALSE(pairs.IsValid(&why));
  EXPECT_NE(why.find("rank_weight"), std::string::npos);
}

std::string ReadFile(const std::string& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// h and f† under bfloat16 autocast (where the CPU has AVX512-BF16) learn as in float32.
TEST(TrainLocal, BFloat16TrainsAsFloat32Does) {
  const auto data = DatasetReader::Open(DataPath());
  LocalTrainOptions o = TinyLocal(800);
  o.precision = Precision::kAuto;
  const auto s = TrainLocal(data, TinyModel(), o, Root() + "/local_auto", "", false, nullptr);
  EXPECT_LT(s.final_loss, 0.7 * s.first_loss);
  EXPECT_GT(s.val_action_accuracy, 0.5) << s.BriefReport();
  EXPECT_GT(s.val_connected_recall, 0.6) << s.BriefReport();
  EXPECT_GT(s.val_negative_accuracy, 0.9) << s.BriefReport();
}

// Interrupted and resumed, in float32 and in the precision `auto` picks here: the same model.
TEST(TrainLocal, ResumeAfterAnInterruptionGivesTheSameModel) {
  const auto data = DatasetReader::Open(DataPath());
  for (const Precision precision : {Precision::kFloat32, Precision::kAuto}) {
    SCOPED_TRACE(Name(precision));
    LocalTrainOptions o = TinyLocal(40);
    o.precision = precision;
    const std::string a = Root() + "/resume_a_" + Name(precision),
                      b = Root() + "/resume_b_" + Name(precision);
    TrainLocal(data, TinyModel(), o, a, "", false, nullptr);
    // Interrupt run b at step 23 (the progress callback cancels it); the last checkpoint is at 20.
    EXPECT_THROW(TrainLocal(data, TinyModel(), o, b, "", false,
                            [](std::int64_t done, std::int64_t, const std::string&) { return done < 23; }),
                 InputError);
    const auto resumed = TrainLocal(data, TinyModel(), o, b, "", true, nullptr);
    EXPECT_EQ(resumed.resumed_at, 20);
    EXPECT_EQ(ReadFile(a + "/logs/local.csv"), ReadFile(b + "/logs/local.csv"));
    const auto ma = Models::Load(a), mb = Models::Load(b);
    const Image f = data.ReadImage(0, 5, false), k = data.ReadImage(0, 5, true);
    EXPECT_EQ(ma->Embed(f, k), mb->Embed(f, k));
  }
  const std::string b = Root() + "/resume_b_float32";
  // Resuming the finished run leaves the bundle as later stages left it.
  auto info = ReadBundleInfo(b);
  info.ik_refined = true;
  info.step_distance = 1.5;
  WriteBundleInfo(b, info);
  const std::string ik_before = ReadFile(b + "/ik.pt");
  const auto again = TrainLocal(data, TinyModel(), TinyLocal(40), b, "", true, nullptr);
  EXPECT_TRUE(again.already_finished);
  EXPECT_NE(again.BriefReport().find("left as it was"), std::string::npos);
  EXPECT_EQ(again.BriefReport().find("loss"), std::string::npos);  // no losses were logged by this call
  EXPECT_TRUE(ReadBundleInfo(b).ik_refined);
  EXPECT_DOUBLE_EQ(ReadBundleInfo(b).step_distance, 1.5);
  EXPECT_EQ(ReadFile(b + "/ik.pt"), ik_before);
}

TEST(Pipeline, GraphFindsTrueLoopClosuresAndHeadsTrain) {
  const std::string dir = TrainedBundle();
  const auto data = DatasetReader::Open(DataPath());
  const auto models = Models::Load(dir);
  const Embeddings e = EmbedDataset(*models, data, nullptr);
  ASSERT_EQ(e.num, data.TotalFrames());
  GraphBuildSummary radius_summary, exhaustive_summary;
  // A radius of m- (rather than the default m+ + (m- - m+)/4, which suits a fully trained
  // model): the k-d tree path must then agree with the exhaustive one.
  GraphBuildOptions go;
  go.radius = 10.0;
  const auto g = BuildGraph(*models, e, data, go, 1.0, 10.0, nullptr, &radius_summary);
  go.candidates = GraphCandidates::kExhaustive;
  const auto gx = BuildGraph(*models, e, data, go, 1.0, 10.0, nullptr, &exhaustive_summary);
  EXPECT_EQ(radius_summary.chain_edges, data.TotalFrames() - 10);
  EXPECT_GT(exhaustive_summary.pairs_scored, radius_summary.pairs_scored);
  // Radius candidates find (almost) every edge the exhaustive search finds.
  std::int64_t common = 0;
  const auto ex_edges = gx.Edges();
  for (const auto& ed : g.Edges())
    for (std::int64_t k = gx.offsets()[ed.source]; k < gx.offsets()[ed.source + 1]; ++k)
      common += gx.targets()[k] == ed.target;
  EXPECT_GE(common, static_cast<std::int64_t>(0.95 * ex_edges.size()));
  // bfloat16 scoring (near ties again in float32) builds float32's graph, edge for edge; a CPU
  // without AVX512-BF16 refuses it by name and "auto" falls back to float32 there.
  go.scoring = Precision::kFloat32;
  GraphBuildSummary float_summary;
  const auto gf = BuildGraph(*models, e, data, go, 1.0, 10.0, nullptr, &float_summary);
  EXPECT_FALSE(float_summary.bfloat16);
  if (UseBFloat16(Precision::kAuto, "graph.scoring")) {
    EXPECT_TRUE(exhaustive_summary.bfloat16);
    EXPECT_GT(exhaustive_summary.pairs_rescored, 0);
    EXPECT_LT(exhaustive_summary.pairs_rescored, exhaustive_summary.pairs_scored / 4);
    const auto a = gf.Edges(), b = gx.Edges();
    ASSERT_EQ(a.size(), b.size());
    for (size_t k = 0; k < a.size(); ++k) {
      EXPECT_EQ(a[k].source, b[k].source);
      EXPECT_EQ(a[k].target, b[k].target);
      EXPECT_EQ(a[k].action, b[k].action);
    }
  } else {
    go.scoring = Precision::kBFloat16;
    EXPECT_THROW(BuildGraph(*models, e, data, go, 1.0, 10.0, nullptr, nullptr), InputError);
  }
  // Some loop closures join frames that are truly one action apart (test-side ground truth).
  const auto poses = data.GroundTruthPoses(0);
  int true_closures = 0;
  for (const auto& ed : g.Edges()) {
    if (ed.chain) continue;
    const auto &p = poses[ed.source], &q = poses[ed.target];
    if (std::abs(ed.source - ed.target) > 3 && Distance(p.position(), q.position()) < 0.3 &&
        std::abs(WrapAngle(p.theta - q.theta)) < DegToRad(17))
      ++true_closures;
  }
  EXPECT_GT(true_closures, 0);
  // Checked against the odometry: what is left out is reported, and no closure within one
  // trajectory joins frames that dead reckoning (exact in the simulator) puts further apart.
  GraphBuildOptions checked_options;
  checked_options.radius = 10.0;
  checked_options.odometry_check_m = 0.75;
  checked_options.registration_support = 3;
  GraphBuildSummary checked_summary;
  const auto checked = BuildGraph(*models, e, data, checked_options, 1.0, 10.0, nullptr, &checked_summary);
  EXPECT_GT(checked_summary.inconsistent_closures, 0);
  EXPECT_EQ(checked_summary.unregistered_left_out, 0);  // keep_unregistered: true by default
  EXPECT_EQ(checked_summary.closure_edges + checked_summary.inconsistent_closures,
            radius_summary.closure_edges);
  const auto traj = data.Trajectories(0);
  const auto trajectory_of = [&](std::int32_t f) {
    int t = 0;
    while (f >= traj[t].begin + traj[t].length) ++t;
    return t;
  };
  int far_within_one = 0, far_before = 0, far_after = 0;
  for (const auto& ed : g.Edges())
    if (!ed.chain) far_before += Distance(poses[ed.source].position(), poses[ed.target].position()) > 1.0;
  for (const auto& ed : checked.Edges()) {
    if (ed.chain) continue;
    const double d = Distance(poses[ed.source].position(), poses[ed.target].position());
    far_after += d > 1.0;
    if (trajectory_of(ed.source) == trajectory_of(ed.target)) far_within_one += d > 0.75 + 1e-6;
  }
  EXPECT_EQ(far_within_one, 0);
  EXPECT_LT(far_after, far_before);
  // The same check on the unchecked graph's closures, without scoring again: the same graph.
  GraphBuildSummary recheck_summary;
  const auto rechecked = RecheckGraph(g, "g.h5", e, data, checked_options, &recheck_summary);
  EXPECT_EQ(rechecked.Edges().size(), checked.Edges().size());
  EXPECT_EQ(rechecked.targets(), checked.targets());
  EXPECT_EQ(rechecked.actions(), checked.actions());
  EXPECT_EQ(recheck_summary.inconsistent_closures, checked_summary.inconsistent_closures);
  std::vector<GraphEdge> shorter_chain;
  for (const auto& ed : g.Edges())
    if (ed.chain && ed.source > 0) shorter_chain.push_back(ed);
  EXPECT_THROW(RecheckGraph(ConnectivityGraph(g.num_nodes(), shorter_chain), "other.h5", e, data,
                            checked_options, nullptr),
               InputError);
  EXPECT_THROW(
      RecheckGraph(ConnectivityGraph(g.num_nodes() - 1, {}), "other.h5", e, data, checked_options, nullptr),
      InputError);
  checked_options.keep_unregistered = false;
  GraphBuildSummary strict_summary;
  BuildGraph(*models, e, data, checked_options, 1.0, 10.0, nullptr, &strict_summary);
  EXPECT_EQ(strict_summary.unregistered_left_out, checked_summary.unregistered_kept);
  EXPECT_EQ(strict_summary.closure_edges, checked_summary.closure_edges - checked_summary.unregistered_kept);
  // Metric weights: a step forward weighs one action's median d_h, a turn nothing, a closure
  // within one trajectory its dead-reckoned (here: true) displacement in steps.
  checked_options.weights = EdgeWeights::kMetric;
  const auto metric = BuildGraph(*models, e, data, checked_options, 1.0, 10.0, nullptr, nullptr);
  const double step = MedianStepDistance(e, data);
  int checked_weights = 0;
  for (const auto& ed : metric.Edges()) {
    if (ed.chain) {
      EXPECT_FLOAT_EQ(ed.weight, ed.action == static_cast<std::int8_t>(Action::kForward) ? step : 0.0);
    } else if (trajectory_of(ed.source) == trajectory_of(ed.target)) {
      EXPECT_NEAR(ed.weight, step * Distance(poses[ed.source].position(), poses[ed.target].position()) / 0.25,
                  1e-3);
      ++checked_weights;
    }
  }
  EXPECT_GT(checked_weights, 0);

  FkTrainOptions fo;
  fo.steps = 60;
  fo.batch_size = 64;
  fo.log_every = 10;
  const auto fs_ = TrainForwardKinematics(dir, e, g, fo, false, nullptr);
  EXPECT_LT(fs_.final_loss, fs_.first_loss);
  EXPECT_GT(fs_.samples, radius_summary.chain_edges);  // f† names the closures' actions too
  // train_fk.edges = chain: the chain edges with their recorded actions, nothing else.
  fo.edges = FkEdges::kChain;
  const auto chain_only = TrainForwardKinematics(dir, e, g, fo, false, nullptr);
  EXPECT_EQ(chain_only.samples, radius_summary.chain_edges);
  EXPECT_LT(chain_only.final_loss, chain_only.first_loss);
  try {
    FkTrainOptions::FromConfig(Config::FromString("train_fk:\n  edges: closures\n", "c.yaml"));
    ADD_FAILURE() << "train_fk.edges: closures was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("train_fk.edges"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("graph | chain"), std::string::npos) << e.what();
  }
  fo.edges = FkEdges::kGraph;
  GeodesicTrainOptions gopt;
  gopt.steps = 150;
  gopt.batch_size = 64;
  gopt.sources = 8;
  gopt.resample_every = 50;
  // p+ with bfloat16 matrix products trains as well, and does compute in bfloat16 (its
  // predictions differ from float32's); a CPU without AVX512-BF16 refuses it by name.
  std::vector<float> p_bf16(32), p_f32(32);
  if (UseBFloat16(Precision::kAuto, "test")) {
    gopt.precision = Precision::kBFloat16;
    const auto gb = TrainGeodesic(dir, e, g, gopt, false, nullptr);
    EXPECT_LT(gb[0].final_loss, 0.5 * gb[0].first_loss);
    Models::Load(dir)->Geodesic(0, e.row(0), e.row(32), 32, p_bf16.data());
  } else {
    gopt.precision = Precision::kBFloat16;
    EXPECT_THROW(TrainGeodesic(dir, e, g, gopt, false, nullptr), InputError);
  }
  gopt.precision = Precision::kFloat32;
  const auto gs = TrainGeodesic(dir, e, g, gopt, false, nullptr);
  ASSERT_EQ(gs.size(), 1u);
  EXPECT_LT(gs[0].final_loss, 0.5 * gs[0].first_loss);
  if (UseBFloat16(Precision::kAuto, "test")) {
    Models::Load(dir)->Geodesic(0, e.row(0), e.row(32), 32, p_f32.data());
    float largest = 0;
    for (int k = 0; k < 32; ++k) largest = std::max(largest, std::abs(p_bf16[k] - p_f32[k]));
    EXPECT_GT(largest, 1e-3f);
  }
  // Labels on the graph with its motion closures weighed (train_geodesic.motion_closure_factor):
  // the detours the factor forces lengthen d_G, and p+ follows.
  const auto mean_prediction = [&] {
    const auto p = Models::Load(dir);
    std::vector<float> out(e.num / 2);
    p->Geodesic(0, e.row(0), e.row(e.num / 2), static_cast<int>(out.size()), out.data());
    return std::accumulate(out.begin(), out.end(), 0.0) / out.size();
  };
  const auto mean_distance = [&](const ConnectivityGraph& graph) {
    const auto d = graph.Dijkstra(0);
    double sum = 0;
    int count = 0;
    for (float v : d)
      if (std::isfinite(v)) sum += v, ++count;
    return sum / count;
  };
  const double plain_mean = mean_prediction();
  const ConnectivityGraph weighed = g.WithMotionClosuresWeighed(8.0);
  ASSERT_GT(mean_distance(weighed), 1.1 * mean_distance(g));
  gopt.motion_closure_factor = 8.0;
  TrainGeodesic(dir, e, g, gopt, false, nullptr);
  EXPECT_GT(mean_prediction(), 1.1 * plain_mean);
  gopt.motion_closure_factor = 0.5;
  std::string why;
  EXPECT_FALSE(gopt.IsValid(&why));
  EXPECT_NE(why.find("motion_closure_factor"), std::string::npos);
  gopt.motion_closure_factor = 1.0;
  // train_geodesic.relative_error: the near pairs weigh as much as the far ones, and p+'s relative
  // error on them falls.
  const auto near_relative_error = [&] {
    const auto d = g.Reversed().Dijkstra(0);  // every node's d_G to node 0
    std::vector<float> near;
    for (float v : d)
      if (std::isfinite(v) && v > 0) near.push_back(v);
    std::nth_element(near.begin(), near.begin() + near.size() / 4, near.end());
    const float quartile = near[near.size() / 4];
    const auto p = Models::Load(dir);
    double sum = 0;
    int count = 0;
    for (std::int32_t i = 0; i < e.num; ++i) {
      if (!(d[i] > 0 && d[i] <= quartile)) continue;
      float predicted = 0;
      p->Geodesic(0, e.row(i), e.row(0), 1, &predicted);
      sum += std::abs(predicted - d[i]) / d[i];
      ++count;
    }
    return sum / count;
  };
  TrainGeodesic(dir, e, g, gopt, false, nullptr);
  const double squared_error_near = near_relative_error();
  gopt.relative_error = true;
  TrainGeodesic(dir, e, g, gopt, false, nullptr);
  EXPECT_LT(near_relative_error(), 0.8 * squared_error_near);
  gopt.relative_error = false;

  // The bundle now holds every module; Eigen and libtorch heads agree.
  const auto full = Models::Load(dir);
  ASSERT_TRUE(full->has_fk());
  ASSERT_EQ(full->GeodesicIndex("apartment"), 0);
  const int n = 64;
  std::vector<std::int8_t> actions(n);
  for (int k = 0; k < n; ++k) actions[k] = static_cast<std::int8_t>(k % 4);
  std::vector<float> a(n * e.dim), b(a.size()), pe(n), pt(n);
  full->ForwardKinematics(e.row(0), actions.data(), n, a.data());
  full->ForwardKinematicsTorch(e.row(0), actions.data(), n, b.data());
  for (size_t k = 0; k < a.size(); ++k) ASSERT_NEAR(a[k], b[k], 1e-4);
  full->Geodesic(0, e.row(0), e.row(n), n, pe.data());
  full->GeodesicTorch(0, e.row(0), e.row(n), n, pt.data());
  for (int k = 0; k < n; ++k) {
    ASSERT_NEAR(pe[k], pt[k], 1e-4);
    EXPECT_GE(pe[k], 0.0f);  // p+ is non-negative by construction
  }
}

TEST(DeadReckoning, LabelsFollowTheActionsAndTheirInverse) {
  const StepSizes steps;
  // Actions: 1 FORWARD, 2 LEFT, 3 RIGHT.
  const std::vector<std::int8_t> a{2, 3, 1, 2, 1, 3, 3};
  EXPECT_EQ(IkClassOf(IntegrateActions(a, 0, 1, steps), steps), 3);            // LEFT
  EXPECT_EQ(IkClassOf(IntegrateActions(a, 0, 1, steps).Inverse(), steps), 4);  // undone by RIGHT
  EXPECT_EQ(IkClassOf(IntegrateActions(a, 0, 2, steps), steps), 1);            // LEFT, RIGHT: STOP
  EXPECT_EQ(IkClassOf(IntegrateActions(a, 0, 3, steps), steps), 2);            // ... FORWARD
  // No backward action: the inverse of a step forward is not one action.
  EXPECT_EQ(IkClassOf(IntegrateActions(a, 2, 3, steps).Inverse(), steps), 0);
  EXPECT_EQ(IkClassOf(IntegrateActions(a, 2, 5, steps), steps), 0);  // two steps forward
  // Left, forward, right, right: the pose is off to the side; its inverse composes back to zero.
  const Motion m = IntegrateActions(a, 3, 7, steps), back = m.Inverse();
  const double c = std::cos(m.theta), s = std::sin(m.theta);
  EXPECT_NEAR(m.x + c * back.x - s * back.y, 0.0, 1e-12);
  EXPECT_NEAR(m.y + s * back.x + c * back.y, 0.0, 1e-12);
  EXPECT_NEAR(m.theta + back.theta, 0.0, 1e-12);
  EXPECT_NEAR(m.y, 0.25 * std::sin(steps.rotate_rad), 1e-12);
}

TEST(HeadingLabels, TurnsThatFaceThePathAreAddedFromTheEdgeActions) {
  // 0 -F-> 1 -F-> 2 -F-> 3, and two frames beside 0 turned either way: 4 -LEFT-> 0, 5 -RIGHT-> 0.
  const std::int8_t f = 1, left = 2, right = 3;
  const ConnectivityGraph g(6, {{0, 1, 1.0f, f, true},
                                {1, 2, 1.0f, f, true},
                                {2, 3, 1.0f, f, true},
                                {4, 0, 1.0f, left, false},
                                {5, 0, 1.0f, right, false}});
  const ConnectivityGraph reversed = g.Reversed();
  HeadingLabelOptions o;
  o.turn_cost = 2.0;  // per 15° turn; the path's point 0.5 m (two steps) on
  // Towards goal 3: 0 and 1 face their paths; 2 is one step away (no point 0.5 m on: no turn);
  // 4 and 5 are one turn away from facing theirs (the path bears ±15° from them).
  auto to_goal = reversed.Dijkstra(3);
  AddTurnsTowardsGoal(g, o, &to_goal);
  const std::vector<float> expected_to_goal{3, 2, 1, 0, 4 + 2, 4 + 2};
  for (int u = 0; u < 6; ++u) EXPECT_NEAR(to_goal[u], expected_to_goal[u], 1e-5) << "node " << u;
  // From source 4: the turn is the source's, to face the first node of the path 0.5 m away
  // (node 2); nodes nearer than that (0, 1) get none; 5 is unreachable and stays so.
  auto from4 = g.Dijkstra(4);
  AddTurnsFromSource(reversed, 4, o, &from4);
  const std::vector<float> expected_from4{1, 2, 3 + 2, 4 + 2, 0};
  for (int t = 0; t < 5; ++t) EXPECT_NEAR(from4[t], expected_from4[t], 1e-5) << "node " << t;
  EXPECT_FALSE(std::isfinite(from4[5]));
  // Off (the paper's labels): d_G unchanged.
  o.turn_cost = 0;
  auto plain = reversed.Dijkstra(3);
  AddTurnsTowardsGoal(g, o, &plain);
  EXPECT_FLOAT_EQ(plain[4], 4.0f);
}

TEST(Revisits, PairsOfOneLoopAreLabelledByDeadReckoning) {
  // One trajectory around a 1 m square: 4 steps forward, 6 left turns (90°), four times, so
  // frame 40 is frame 0's pose again. Every embedding equal: every pair is within the radius.
  Chains c;
  for (int side = 0; side < 4; ++side) {
    for (int k = 0; k < 4; ++k) c.actions.push_back(1);
    for (int k = 0; k < 6; ++k) c.actions.push_back(2);
  }
  c.actions.push_back(kNoAction);
  const std::int32_t n = static_cast<std::int32_t>(c.actions.size());
  c.trajectory.assign(n, 0);
  c.traj_begin = {0};
  c.traj_end = {n};
  Embeddings e;
  e.num = n;
  e.dim = 2;
  e.values.assign(static_cast<size_t>(2 * n), 0.0f);
  RevisitSearch search;
  search.min_offset = 8;
  search.radius = 1.0;
  const LabelledPairs pairs = FindRevisits(c, e, search, [](std::int32_t) { return true; });
  // Ordered pairs more than 8 apart among 41 frames, both directions: 2 · (32 + 31 + ... + 1).
  EXPECT_EQ(pairs.size(), static_cast<size_t>(32 * 33));
  auto find = [&](std::int64_t a, std::int64_t b) {
    for (size_t k = 0; k < pairs.size(); ++k)
      if (pairs.from[k] == a && pairs.to[k] == b) return static_cast<std::int64_t>(k);
    return std::int64_t{-1};
  };
  const auto loop = find(0, 40), back = find(40, 0);
  ASSERT_GE(loop, 0);
  ASSERT_GE(back, 0);
  EXPECT_EQ(pairs.label[loop], 1);  // the same pose: STOP
  EXPECT_EQ(pairs.label[back], 1);
  EXPECT_NEAR(pairs.distance_m[loop], 0.0, 1e-9);
  // Frame 10 is the first corner (1 m ahead, turned left): not one action, 1 m away.
  const auto corner = find(0, 10);
  ASSERT_GE(corner, 0);
  EXPECT_EQ(pairs.label[corner], 0);
  EXPECT_NEAR(pairs.distance_m[corner], 1.0, 1e-6);
  // Frame 39 is frame 0 turned right by 15°: frame 39 → 0 is one LEFT, frame 0 → 39 one RIGHT.
  EXPECT_EQ(pairs.label[find(39, 0)], 3);
  EXPECT_EQ(pairs.label[find(0, 39)], 4);
  // Embeddings apart by more than the radius: no pair.
  for (std::int32_t i = 0; i < n; ++i) e.values[2 * i] = static_cast<float>(2 * i);
  EXPECT_EQ(FindRevisits(c, e, search, [](std::int32_t) { return true; }).size(), 0u);
}

// Trajectory A: 20 steps forward from the world origin (frames 0..20). Trajectory B (from frame
// 21): starts at A's frame 4 (1 m ahead), turns left twice (30°) and back, then drives on along
// A's line. B's start in A's frame is (1 m, 0, 0), which only closures can tell.
constexpr std::int32_t kSecondStart = 21;
Chains TwoTrajectoriesOnALine() {
  Chains c;
  for (int k = 0; k < 20; ++k) c.actions.push_back(1);
  c.actions.push_back(kNoAction);
  c.actions.insert(c.actions.end(), {2, 2, 3, 3});
  for (int k = 0; k < 12; ++k) c.actions.push_back(1);
  c.actions.push_back(kNoAction);
  const std::int32_t n = static_cast<std::int32_t>(c.actions.size());
  c.trajectory.assign(n, 0);
  std::fill(c.trajectory.begin() + kSecondStart, c.trajectory.end(), 1);
  c.traj_begin = {0, kSecondStart};
  c.traj_end = {kSecondStart, n};
  c.env.assign(n, 0);
  c.env_offsets = {0, n};
  return c;
}

TEST(DeadReckoningAgreement, LevelInAnExactWorldFallingWhereTheActionsDrift) {
  // One trajectory around a 1 m square, 60 times: every 40 actions the same pose again.
  Chains c;
  for (int lap = 0; lap < 60; ++lap)
    for (int side = 0; side < 4; ++side) {
      for (int k = 0; k < 4; ++k) c.actions.push_back(1);
      for (int k = 0; k < 6; ++k) c.actions.push_back(2);
    }
  c.actions.push_back(kNoAction);
  const auto n = static_cast<std::int32_t>(c.actions.size());
  c.trajectory.assign(n, 0);
  c.traj_begin = {0};
  c.traj_end = {n};
  // f† says STOP for frames whole laps apart: where the robot truly was again when the actions
  // executed exactly.
  std::vector<std::int64_t> from, to;
  std::vector<int> cls;
  for (std::int64_t i = 0; i + 40 < n; i += 3)
    for (std::int64_t j = i + 40; j < n && j - i <= 400; j += 40) {
      from.push_back(i);
      to.push_back(j);
      cls.push_back(1);
    }
  const StepSizes steps;
  const DeadReckoningAgreement exact = MeasureDeadReckoningAgreement(c, steps, from, to, cls);
  ASSERT_EQ(exact.bins.size(), 6u);  // 8-16 … 256-512 actions
  EXPECT_EQ(exact.bins[1].min_actions, 16);
  EXPECT_EQ(exact.bins[0].closures + exact.bins[1].closures, 0);  // no lap is 8-32 actions long
  EXPECT_GT(exact.bins[2].closures, 500);                         // one lap: 40 actions
  EXPECT_DOUBLE_EQ(exact.bins[5].share(), 1.0);
  EXPECT_EQ(exact.holding_span, 0) << exact.BriefReport();
  // Where the actions drift, the true revisits of long spans are a few actions off the laps: dead
  // reckoning no longer agrees with f† beyond 64 actions.
  for (size_t k = 0; k < to.size(); ++k)
    if (to[k] - from[k] > 64 && k % 4 != 0 && to[k] + 2 < n) to[k] += 2;
  const DeadReckoningAgreement drifting = MeasureDeadReckoningAgreement(c, steps, from, to, cls);
  EXPECT_EQ(drifting.holding_span, 64) << drifting.BriefReport();
  EXPECT_NEAR(drifting.bins[3].share(), 0.25, 0.02);
}

TEST(Chains, CutForDeadReckoningKeepsEachPieceWithinItsSpanAndItsHeldOutStatus) {
  const Chains c = TwoTrajectoriesOnALine();                      // 21 and 17 frames
  EXPECT_EQ(CutForDeadReckoning(c, 0).traj_begin, c.traj_begin);  // 0: as recorded
  const Chains p = CutForDeadReckoning(c, 8);                     // pieces of 9 frames
  EXPECT_EQ(p.traj_begin, (std::vector<std::int32_t>{0, 9, 18, 21, 30}));
  EXPECT_EQ(p.traj_end, (std::vector<std::int32_t>{9, 18, 21, 30, 38}));
  EXPECT_EQ(p.recorded, (std::vector<std::int32_t>{0, 0, 0, 1, 1}));
  for (size_t t = 0; t < p.traj_begin.size(); ++t) {
    EXPECT_EQ(p.actions[p.traj_end[t] - 1], kNoAction);  // nothing integrated across a cut
    // … but the action across it is kept for joining the pieces, none after a trajectory's last.
    const bool last = p.traj_end[t] == 21 || p.traj_end[t] == 38;
    EXPECT_EQ(p.cut_action[t], last ? kNoAction : c.actions[p.traj_end[t] - 1]) << t;
    for (std::int32_t f = p.traj_begin[t]; f + 1 < p.traj_end[t]; ++f) EXPECT_EQ(p.actions[f], c.actions[f]);
    for (std::int32_t f = p.traj_begin[t]; f < p.traj_end[t]; ++f) EXPECT_EQ(p.trajectory[f], t);
    // Every second recorded trajectory held out: the pieces of trajectory 1, not the third piece of 0.
    EXPECT_EQ(p.HeldOut(static_cast<std::int32_t>(t), 0.5), c.HeldOut(p.recorded[t], 0.5)) << t;
  }
  EXPECT_TRUE(p.HeldOut(3, 0.5));
  EXPECT_FALSE(p.HeldOut(1, 0.5));
  EXPECT_EQ(CutForDeadReckoning(p, 4).cut_action[1], c.actions[8]);  // cut twice, still joined across
  // Revisits are more than 8 actions apart: pieces of 8 hold none.
  Embeddings e;
  e.num = c.size();
  e.dim = 1;
  e.values.assign(static_cast<size_t>(e.num), 0.0f);
  RevisitSearch search;
  search.min_offset = 8;
  EXPECT_GT(FindRevisits(c, e, search, [](std::int32_t) { return true; }).size(), 0u);
  EXPECT_EQ(FindRevisits(p, e, search, [](std::int32_t) { return true; }).size(), 0u);
}

TEST(Registration, AgreeingClosuresRegisterTwoTrajectoriesAndTellFarPairs) {
  const Chains c = TwoTrajectoriesOnALine();
  const std::int32_t b0 = kSecondStart;
  const StepSizes steps;
  // True closures: B's frame b0 + 4 + k is A's frame 4 + k (STOP), one FORWARD ahead of A's
  // 3 + k; and a few look-alike pairs that agree with nothing.
  std::vector<Closure> closures;
  for (int k = 0; k <= 12; ++k) {
    closures.push_back({4 + k, b0 + 4 + k, 1});
    closures.push_back({3 + k, b0 + 4 + k, 2});
  }
  for (int k = 0; k < 5; ++k) closures.push_back({k, b0 + 16 - k, 1});
  RegistrationOptions o;
  o.min_support = 10;
  const TrajectoryRegistration reg(c, steps, closures, o);
  EXPECT_EQ(reg.registered_pairs(), 1);
  // B's first frame is A's frame 4: the same pose.
  const auto same = reg.Relative(4, b0);
  ASSERT_TRUE(same.has_value());
  EXPECT_NEAR(std::hypot(same->x, same->y), 0.0, 1e-9);
  EXPECT_NEAR(same->theta, 0.0, 1e-9);
  // B's frame b0 + 1 is turned 15° left at A's frame 4: one LEFT from it, a RIGHT back.
  const auto left = reg.Relative(4, b0 + 1);
  ASSERT_TRUE(left.has_value());
  EXPECT_EQ(IkClassOf(*left, steps), 3);
  EXPECT_EQ(IkClassOf(*reg.Relative(b0 + 1, 4), steps), 4);
  // A look-alike pair among the outliers: A's frame 0 and B's frame b0 + 16 (A's 16), 4 m apart.
  const auto far = reg.Relative(0, b0 + 16);
  ASSERT_TRUE(far.has_value());
  EXPECT_NEAR(far->x, 4.0, 1e-9);
  EXPECT_NEAR(far->y, 0.0, 1e-9);
  // One trajectory: plain dead reckoning.
  EXPECT_NEAR(reg.Relative(2, 7)->x, 1.25, 1e-9);

  // Too few agreeing closures: not registered, nothing said across the two.
  o.min_support = 40;
  const TrajectoryRegistration weak(c, steps, closures, o);
  EXPECT_EQ(weak.registered_pairs(), 0);
  EXPECT_FALSE(weak.Relative(4, b0).has_value());
  // More outliers than before, scattered: the mode still follows the agreeing ones.
  std::vector<Closure> noisy = closures;
  for (int k = 0; k < 8; ++k) noisy.push_back({19 - k, b0 + 5 + (2 * k) % 7, 1 + k % 4});
  o.min_support = 10;
  const TrajectoryRegistration robust(c, steps, noisy, o);
  const auto start = robust.Relative(4, b0);
  ASSERT_TRUE(start.has_value());
  EXPECT_NEAR(std::hypot(start->x, start->y), 0.0, 1e-9);
}

// n frames at one embedding: every pair is a candidate of every search.
Embeddings AllAtOnePoint(std::int32_t n) {
  Embeddings e;
  e.num = n;
  e.dim = 1;
  e.values.assign(static_cast<size_t>(n), 0.0f);
  return e;
}

// Four trajectories of 24 steps forward along one line, trajectory t starting t metres along
// it (4 steps): frame k of t and frame k - 4 (u - t) of u are the same pose.
constexpr int kLineSteps = 24;
Chains FourTrajectoriesOnALine() {
  Chains c;
  for (int t = 0; t < 4; ++t) {
    c.traj_begin.push_back(static_cast<std::int32_t>(c.actions.size()));
    for (int k = 0; k < kLineSteps; ++k) c.actions.push_back(1);
    c.actions.push_back(kNoAction);
    c.traj_end.push_back(static_cast<std::int32_t>(c.actions.size()));
    c.trajectory.resize(c.actions.size(), t);
  }
  const std::int32_t n = static_cast<std::int32_t>(c.actions.size());
  c.env.assign(n, 0);
  c.env_offsets = {0, n};
  return c;
}

TEST(Registration, CycleCheckDropsARegistrationTheOthersContradict) {
  const Chains c = FourTrajectoriesOnALine();
  const auto frame = [&](int t, int k) { return static_cast<std::int64_t>(c.traj_begin[t] + k); };
  // Every pair closes where it truly overlaps (STOP), except trajectories 0 and 3, whose closures
  // all join places 2 m apart (a look-alike stretch), consistently enough to register them.
  std::vector<Closure> closures;
  for (int t = 0; t < 4; ++t)
    for (int u = t + 1; u < 4; ++u) {
      const int shift = 4 * (u - t) - (t == 0 && u == 3 ? 8 : 0);
      for (int k = shift; k <= kLineSteps; ++k) closures.push_back({frame(t, k), frame(u, k - shift), 1});
    }
  RegistrationOptions o;
  o.min_support = 10;
  const TrajectoryRegistration plain(c, StepSizes{}, closures, o);
  EXPECT_EQ(plain.registered_pairs(), 6);
  EXPECT_NEAR(plain.Relative(frame(0, 12), frame(3, 0))->x, -2.0, 1e-9);  // the same pose, put 2 m behind
  o.cycle_check = true;
  const TrajectoryRegistration checked(c, StepSizes{}, closures, o);
  EXPECT_EQ(checked.registered_pairs(), 5);
  EXPECT_EQ(checked.cycle_inconsistent_pairs(), 1);
  EXPECT_FALSE(checked.Relative(frame(0, 12), frame(3, 0)).has_value());
  // The pairs that only one contradicting cycle (through 3) touches stay.
  EXPECT_NEAR(checked.Relative(frame(0, 4), frame(1, 0))->x, 0.0, 1e-9);
  EXPECT_NEAR(checked.Relative(frame(1, 8), frame(3, 0))->x, 0.0, 1e-9);
}

TEST(Registration, CycleCheckKeepsAWrongRegistrationsLabelsOutOfTheFarPairs) {
  // The four trajectories above, every frame a candidate of every other, and an f† that says
  // STOP where two frames are the same pose, except between 0 and 3, where it closes places 2 m
  // apart. That registration labels the true revisits of 0 and 3 NOT_CONNECTED, 2 m apart.
  const Chains c = FourTrajectoriesOnALine();
  const std::int32_t n = static_cast<std::int32_t>(c.size());
  const auto along = [&](std::int64_t f) {  // metres along the line
    const int t = c.trajectory[f];
    return t + 0.25 * static_cast<double>(f - c.traj_begin[t]);
  };
  const Embeddings e = AllAtOnePoint(n);
  const auto classify = [&](const std::vector<std::int64_t>& from, const std::vector<std::int64_t>& to) {
    std::vector<int> classes(from.size(), 0);
    for (size_t k = 0; k < from.size(); ++k) {
      const bool look_alike = c.trajectory[from[k]] == 0 && c.trajectory[to[k]] == 3;
      classes[k] = std::abs(along(to[k]) - along(from[k]) - (look_alike ? 2.0 : 0.0)) < 1e-9 ? 1 : 0;
    }
    return classes;
  };
  RegisteredSearch search;
  search.radius = 1.0;
  search.far_m = 0.75;
  search.registration.min_support = 10;
  const auto no_held_out = [](std::int32_t) { return false; };
  const auto wrong_labels = [&](const RegisteredPairs& pairs) {  // far pairs that are not far
    int wrong = 0;
    for (size_t k = 0; k < pairs.train.size(); ++k)
      wrong += std::abs(std::abs(along(pairs.train.from[k]) - along(pairs.train.to[k])) -
                        pairs.train.distance_m[k]) > 1e-4;
    return wrong;
  };
  const auto plain = FindRegisteredPairs(c, e, StepSizes{}, search, classify, no_held_out);
  EXPECT_EQ(plain.trajectory_pairs, 6);
  EXPECT_GT(wrong_labels(plain), 0);
  search.registration.cycle_check = true;
  const auto checked = FindRegisteredPairs(c, e, StepSizes{}, search, classify, no_held_out);
  EXPECT_EQ(checked.trajectory_pairs, 5);
  EXPECT_EQ(checked.cycle_inconsistent_pairs, 1);
  EXPECT_EQ(plain.cycle_inconsistent_pairs, 0);
  EXPECT_EQ(wrong_labels(checked), 0);
  EXPECT_GT(checked.train.size(), 0u);
}

// Closures as graph edges (action = IK class - 1).
std::vector<GraphEdge> AsEdges(const std::vector<Closure>& closures) {
  std::vector<GraphEdge> edges;
  for (const auto& c : closures)
    edges.push_back({static_cast<std::int32_t>(c.from), static_cast<std::int32_t>(c.to), 1.0f,
                     static_cast<std::int8_t>(c.ik_class - 1), false});
  return edges;
}

bool Keeps(const std::vector<GraphEdge>& edges, std::int32_t from, std::int32_t to) {
  return std::any_of(edges.begin(), edges.end(),
                     [&](const GraphEdge& e) { return e.source == from && e.target == to; });
}

TEST(ClosureVerification, OdometryDropsClosuresTheRegistrationPutsFarApart) {
  const Chains c = TwoTrajectoriesOnALine();
  const std::int32_t b0 = kSecondStart;
  std::vector<Closure> closures;
  for (int k = 0; k <= 12; ++k) closures.push_back({4 + k, b0 + 4 + k, 1});  // true: the same pose
  closures.push_back({0, b0 + 16, 1});                                       // look-alike 4 m apart
  closures.push_back({2, 7, 2});                                             // one trajectory, 1.25 m apart
  closures.push_back({6, 7, 2});                                             // one trajectory, one step: true
  OdometryCheck check{0.5, DegToRad(30), 10};
  const auto out = KeepOdometryConsistentClosures(AsEdges(closures), c, StepSizes{}, check);
  EXPECT_EQ(out.registered_pairs, 1);
  EXPECT_EQ(out.unregistered, 0);
  EXPECT_EQ(out.inconsistent, 2);
  EXPECT_EQ(out.kept.size(), 14u);
  EXPECT_TRUE(Keeps(out.kept, 4, b0 + 4));
  EXPECT_TRUE(Keeps(out.kept, 6, 7));
  EXPECT_FALSE(Keeps(out.kept, 0, b0 + 16));
  EXPECT_FALSE(Keeps(out.kept, 2, 7));
  // The same closures without enough support to register: across the two trajectories they
  // cannot be checked, kept or left out as asked; within one they still are.
  check.registration_support = 40;
  const auto unregistered = KeepOdometryConsistentClosures(AsEdges(closures), c, StepSizes{}, check);
  EXPECT_EQ(unregistered.unregistered, 14);
  EXPECT_EQ(unregistered.inconsistent, 1);  // (2, 7), by dead reckoning
  EXPECT_EQ(unregistered.kept.size(), 15u);
  check.keep_unregistered = false;
  const auto strict = KeepOdometryConsistentClosures(AsEdges(closures), c, StepSizes{}, check);
  ASSERT_EQ(strict.kept.size(), 1u);
  EXPECT_TRUE(Keeps(strict.kept, 6, 7));
}

TEST(Registration, FarPairsAcrossTrajectoriesComeFromTheClassifiersClosures) {
  // The two trajectories above, every frame at the same embedding (every pair is a candidate),
  // and an f† that is right: STOP for one pose, FORWARD one step ahead.
  const Chains c = TwoTrajectoriesOnALine();
  const std::int32_t n = static_cast<std::int32_t>(c.size()), b0 = kSecondStart;
  // World poses: A's frame f at x = 0.25 f; B turns on the spot at x = 1, then drives on.
  std::vector<double> x(n), theta(n, 0.0);
  for (int f = 0; f < b0; ++f) x[f] = 0.25 * f;
  const double turns[5] = {0, 15, 30, 15, 0};
  for (int k = 0; k < 5; ++k) {
    x[b0 + k] = 1.0;
    theta[b0 + k] = DegToRad(turns[k]);
  }
  for (int k = 1; k <= 12; ++k) x[b0 + 4 + k] = 1.0 + 0.25 * k;
  const Embeddings e = AllAtOnePoint(n);
  const auto classify = [&](const std::vector<std::int64_t>& from, const std::vector<std::int64_t>& to) {
    std::vector<int> classes(from.size(), 0);
    for (size_t k = 0; k < from.size(); ++k) {
      const double dx = x[to[k]] - x[from[k]];
      const bool same_heading = std::abs(theta[to[k]] - theta[from[k]]) < 1e-9 && theta[from[k]] == 0.0;
      if (same_heading && std::abs(dx) < 1e-9) classes[k] = 1;
      if (same_heading && std::abs(dx - 0.25) < 1e-9) classes[k] = 2;
    }
    return classes;
  };
  RegisteredSearch search;
  search.radius = 1.0;
  search.far_m = 0.75;
  search.registration.min_support = 10;
  const auto pairs =
      FindRegisteredPairs(c, e, StepSizes{}, search, classify, [](std::int32_t) { return false; });
  EXPECT_EQ(pairs.trajectory_pairs, 1);
  EXPECT_TRUE(pairs.validation.from.empty());
  // Exactly the ordered cross pairs more than 0.75 m apart, with their distances.
  size_t expected = 0;
  for (std::int32_t i = 0; i < n; ++i)
    for (std::int32_t j = 0; j < n; ++j)
      if (c.trajectory[i] != c.trajectory[j] && std::abs(x[i] - x[j]) > 0.75 + 1e-9) ++expected;
  ASSERT_EQ(pairs.train.size(), expected);
  for (size_t k = 0; k < pairs.train.size(); ++k) {
    EXPECT_EQ(pairs.train.label[k], 0);
    EXPECT_NEAR(pairs.train.distance_m[k], std::abs(x[pairs.train.from[k]] - x[pairs.train.to[k]]), 1e-5);
  }
  // With B held out, its pairs are validation pairs.
  const auto held =
      FindRegisteredPairs(c, e, StepSizes{}, search, classify, [](std::int32_t t) { return t == 1; });
  EXPECT_TRUE(held.train.from.empty());
  EXPECT_EQ(held.validation.size(), expected);

  // label_near: the nearer pairs too, each labelled with the class of its true motion (the
  // registration is exact here), so A's and B's frames at one pose are STOP both ways.
  search.label_near = true;
  search.near_tolerance = {0.01, DegToRad(1)};
  const auto all =
      FindRegisteredPairs(c, e, StepSizes{}, search, classify, [](std::int32_t) { return false; });
  size_t cross = 0, stops = 0;
  for (std::int32_t i = 0; i < n; ++i)
    for (std::int32_t j = 0; j < n; ++j) cross += c.trajectory[i] != c.trajectory[j];
  ASSERT_EQ(all.train.size(), cross);
  for (size_t k = 0; k < all.train.size(); ++k) {
    const std::int64_t i = all.train.from[k], j = all.train.to[k];
    const Motion truth = Motion{x[i], 0, theta[i]}.Inverse().Then(Motion{x[j], 0, theta[j]});
    EXPECT_EQ(all.train.label[k], IkClassOf(truth, StepSizes{}, search.near_tolerance)) << i << " " << j;
    stops += all.train.label[k] == 1;
  }
  EXPECT_GT(stops, 0u);
}

TEST(TrainLocal, MinedRevisitsTrainAndResumeExactly) {
  const auto data = DatasetReader::Open(DataPath());
  const std::string a = Root() + "/mined_a", b = Root() + "/mined_b";
  LocalTrainOptions o = TinyLocal(40);
  o.revisit_fraction = 0.25;
  o.mine_every = 15;        // mined before steps 16 and 31
  o.revisit_radius = 20.0;  // an h of 15 steps is far from converged: a wide radius
  // Ten trajectories of 120 steps seldom come back to within 0.1 m and 5° of a pose.
  o.label_tolerance_m = 0.2;
  o.label_tolerance_deg = 10.0;
  const auto s = TrainLocal(data, TinyModel(), o, a, "", false, nullptr);
  EXPECT_GT(s.mined_connected, 10) << s.BriefReport();
  EXPECT_GT(s.mined_not_connected, s.mined_connected) << s.BriefReport();
  EXPECT_GT(s.mined_far, 0) << s.BriefReport();
  EXPECT_LE(s.mined_far, s.mined_not_connected);
  // Interrupted at step 23: the checkpoint of step 20 must carry the pairs mined at step 16.
  EXPECT_THROW(TrainLocal(data, TinyModel(), o, b, "", false,
                          [](std::int64_t done, std::int64_t, const std::string&) { return done < 23; }),
               InputError);
  const auto resumed = TrainLocal(data, TinyModel(), o, b, "", true, nullptr);
  EXPECT_EQ(resumed.resumed_at, 20);
  EXPECT_EQ(resumed.mined_connected, s.mined_connected);
  const auto ma = Models::Load(a), mb = Models::Load(b);
  const Image f = data.ReadImage(0, 5, false), k = data.ReadImage(0, 5, true);
  EXPECT_EQ(ma->Embed(f, k), mb->Embed(f, k));
}

// No learning stage reads a pose: on a copy of the dataset whose ground-truth poses are all NaN (which
// GroundTruthPoses refuses), h and f† with mined revisits, the embeddings, f†'s refinement with revisits
// and registered pairs, the graph with the odometry and cycle checks, f and p+ all train, and to the
// same models and graph as on the original.
TEST(Pipeline, NoLearningStageReadsAPose) {
  const auto data = DatasetReader::Open(DataPath());
  const std::string blind_path = Root() + "/no_poses.h5";
  {
    DatasetWriter w(blind_path, "");
    for (int env = 0; env < static_cast<int>(data.environments().size()); ++env) {
      w.BeginEnvironment(data.environments()[env]);
      const auto actions = data.Actions(env);
      for (const auto& span : data.Trajectories(env)) {
        TrajectoryRecord t;
        for (std::int64_t f = span.begin; f < span.begin + span.length; ++f) {
          t.front.push_back(data.ReadImage(env, f, false));
          t.back.push_back(data.ReadImage(env, f, true));
          t.actions.push_back(actions[f]);
          const double nan = std::numeric_limits<double>::quiet_NaN();
          t.poses.push_back({nan, nan, nan});
        }
        w.Append(t);
      }
      w.EndEnvironment();
    }
    w.Finish();
  }
  const auto blind = DatasetReader::Open(blind_path);
  ASSERT_THROW(blind.GroundTruthPoses(0), InputError);

  LocalTrainOptions lo = TinyLocal(300);  // enough for f† to name some closures
  lo.revisit_fraction = 0.25;
  lo.mine_every = 100;
  lo.revisit_radius = 20.0;
  lo.mine_registered = true;
  lo.registration_support = 2;
  IkRefineOptions io;
  io.steps = 40;
  io.batch_size = 128;
  io.validation_fraction = 0.2;
  io.revisit_fraction = 0.1;
  io.registered_fraction = 0.1;
  io.registration_support = 2;
  io.revisit_radius = 10.0;
  io.threads = 2;
  GraphBuildOptions go;
  go.radius = 20.0;  // an h of 300 steps is far from converged: a wide radius
  go.odometry_check_m = 0.5;
  go.registration_support = 2;
  go.cycle_check = true;
  FkTrainOptions fo;
  fo.steps = 20;
  fo.threads = 2;
  GeodesicTrainOptions po;
  po.steps = 20;
  po.threads = 2;
  struct Run {
    Embeddings e;
    std::vector<GraphEdge> edges;
    std::vector<float> geodesic;
  };
  const auto run = [&](const DatasetReader& d, const std::string& dir) {
    TrainLocal(d, TinyModel(), lo, dir, "", false, nullptr);
    Run r;
    r.e = EmbedDataset(*Models::Load(dir), d, nullptr);
    RefineInverseKinematics(dir, r.e, d, io, false, nullptr);
    const ConnectivityGraph g = BuildGraph(*Models::Load(dir), r.e, d, go, 1.0, 10.0, nullptr, nullptr);
    r.edges = g.Edges();
    TrainForwardKinematics(dir, r.e, g, fo, false, nullptr);
    TrainGeodesic(dir, r.e, g, po, false, nullptr);
    r.geodesic.resize(1);
    Models::Load(dir)->Geodesic(0, r.e.row(0), r.e.row(7), 1, r.geodesic.data());
    return r;
  };
  const Run seen = run(data, Root() + "/poses_seen"), blind_run = run(blind, Root() + "/poses_unseen");
  EXPECT_EQ(seen.e.values, blind_run.e.values);
  ASSERT_EQ(seen.edges.size(), blind_run.edges.size());
  EXPECT_GT(seen.edges.size(), static_cast<size_t>(data.TotalFrames()));  // loop closures, not only the chain
  for (size_t k = 0; k < seen.edges.size(); ++k) {
    EXPECT_EQ(seen.edges[k].source, blind_run.edges[k].source);
    EXPECT_EQ(seen.edges[k].target, blind_run.edges[k].target);
  }
  EXPECT_EQ(seen.geodesic, blind_run.geodesic);
}

TEST(RefineInverseKinematics, RejectsMoreNearPairsAndResumesExactly) {
  const auto data = DatasetReader::Open(DataPath());
  const auto trained = Models::Load(TrainedBundle());
  const Embeddings e = EmbedDataset(*trained, data, nullptr);
  const std::string a = Root() + "/refine_a", b = Root() + "/refine_b";
  for (const auto& d : {a, b}) fs::copy(TrainedBundle(), d, fs::copy_options::recursive);
  IkRefineOptions o;
  o.steps = 300;
  o.batch_size = 256;
  o.learning_rate = 1e-3;
  o.checkpoint_every = 100;
  o.validation_fraction = 0.2;
  o.revisit_fraction = 0.2;
  o.revisit_radius = 10.0;  // the tiny h is far from converged: take revisits from a wide radius
  o.threads = 2;
  const auto s = RefineInverseKinematics(a, e, data, o, false, nullptr);
  EXPECT_GT(s.val_pairs, 100);
  EXPECT_LT(s.final_loss, s.first_loss);
  EXPECT_GT(s.near_rejection_after, s.near_rejection_before) << s.BriefReport();
  EXPECT_GT(s.revisit_pairs, 100) << s.BriefReport();  // ten trajectories of 120 frames wander over one flat
  // 1,000 training frames are few for the refinement (on the demo's 20,000 it also raises the
  // action accuracy, BENCHMARKS.md); here it may lower it (0.534 -> 0.420 with train.seed 0) but
  // must keep f† well above chance (0.2).
  EXPECT_GT(s.action_accuracy_after, 0.35) << s.BriefReport();
  EXPECT_TRUE(ReadBundleInfo(a).ik_refined);
  EXPECT_FALSE(ReadBundleInfo(b).ik_refined);
  // Interrupted at step 230, resumed from the checkpoint of step 200: the same f†.
  EXPECT_THROW(
      RefineInverseKinematics(b, e, data, o, false,
                              [](std::int64_t done, std::int64_t, const std::string&) { return done < 230; }),
      InputError);
  EXPECT_EQ(RefineInverseKinematics(b, e, data, o, true, nullptr).resumed_at, 200);
  std::vector<float> la(5), lb(5);
  const int i = 3, j = 4;
  Models::Load(a)->InverseKinematicsLogits(e.row(i), e.row(j), 1, la.data());
  Models::Load(b)->InverseKinematicsLogits(e.row(i), e.row(j), 1, lb.data());
  EXPECT_EQ(la, lb);
  // Embeddings of another dataset size are rejected, naming the dataset.
  Embeddings fewer = e;
  fewer.num -= 1;
  fewer.values.resize(static_cast<size_t>(fewer.num * fewer.dim));
  EXPECT_THROW(RefineInverseKinematics(a, fewer, data, o, false, nullptr), InputError);
}

TEST(Bundle, BadBundlesAreRejectedClearly) {
  const std::string good = TrainedBundle();
  const std::string dir = Root() + "/bad_bundle";
  EXPECT_THROW(Models::Load(dir), InputError);  // no bundle.yaml
  fs::create_directories(dir);
  fs::copy(good, dir, fs::copy_options::recursive | fs::copy_options::overwrite_existing);
  // A truncated module file.
  fs::resize_file(BackbonePath(dir), 100);
  EXPECT_THROW(Models::Load(dir), InputError);
  fs::copy_file(BackbonePath(good), BackbonePath(dir), fs::copy_options::overwrite_existing);
  // Shapes that do not match the weights.
  BundleInfo info = ReadBundleInfo(dir);
  info.model.embedding_dim = 24;
  WriteBundleInfo(dir, info);
  try {
    Models::Load(dir);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("backbone.pt"), std::string::npos) << e.what();
  }
  // Another version.
  std::ofstream(dir + "/bundle.yaml") << "format: o4a.bundle\nformat_version: 9\n";
  EXPECT_THROW(ReadBundleInfo(dir), InputError);
}

TEST(Bundle, TheManifestCatchesAFlippedByteInAModule) {
  const std::string good = TrainedBundle();
  const std::string dir = Root() + "/flipped_bundle";
  fs::remove_all(dir);
  fs::copy(good, dir, fs::copy_options::recursive);
  EXPECT_NO_THROW(ReadBundleInfo(dir));
  // One byte in the middle of f†'s weights: torch might well load it; the manifest does not.
  const std::string ik = InverseKinematicsPath(dir);
  std::string bytes = ReadFile(ik);
  bytes[bytes.size() / 2] ^= 0x10;
  std::ofstream(ik, std::ios::binary) << bytes;
  try {
    ReadBundleInfo(dir);
    FAIL() << "a corrupted ik.pt passed";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("ik.pt [SHA-256]"), std::string::npos) << e.what();
  }
  EXPECT_THROW(Models::Load(dir), InputError);
  // The trainers read without the check (they rewrite the module, then the manifest).
  BundleInfo info = ReadBundleInfo(dir, BundleCheck::kTrustFiles);
  WriteBundleInfo(dir, info);
  EXPECT_NO_THROW(ReadBundleInfo(dir));
}

TEST(TrainLocal, ResNet18EncoderTrainsAndLoads) {
  auto model = TinyModel();
  model.encoder = Encoder::kResNet18;
  auto o = TinyLocal(3);
  o.batch_size = 4;
  const auto data = DatasetReader::Open(DataPath());
  const std::string dir = Root() + "/resnet";
  const auto s = TrainLocal(data, model, o, dir, "", false, nullptr);
  EXPECT_TRUE(std::isfinite(s.final_loss));
  const auto m = Models::Load(dir);
  EXPECT_EQ(m->info().model.encoder, Encoder::kResNet18);
  const auto x = m->Embed(data.ReadImage(0, 0, false), data.ReadImage(0, 0, true));
  EXPECT_EQ(x.size(), 16u);
}

TEST(TrainLocal, DatasetOfTheWrongImageSizeIsRejected) {
  auto model = TinyModel();
  model.image_width = model.image_height = 48;
  const auto data = DatasetReader::Open(DataPath());
  EXPECT_THROW(TrainLocal(data, model, TinyLocal(5), Root() + "/wrong_size", "", false, nullptr), InputError);
}

}  // namespace
}  // namespace o4a::learn
