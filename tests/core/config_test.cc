#include "o4a/core/config.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "o4a/core/errors.h"
#include "test_util.h"

namespace o4a {
namespace {

TEST(Config, ReadsDottedKeysWithFallbacks) {
  const Config c = Config::FromString("sim:\n  image_width: 96\n  hfov_deg: 90.5\nname: x\n", "t");
  EXPECT_EQ(c.GetInt("sim.image_width", 0), 96);
  EXPECT_DOUBLE_EQ(c.GetDouble("sim.hfov_deg", 0), 90.5);
  EXPECT_EQ(c.GetString("name", ""), "x");
  EXPECT_EQ(c.GetInt("sim.missing", 7), 7);
  EXPECT_FALSE(c.Has("sim.missing"));
  EXPECT_TRUE(c.Has("sim.image_width"));
}

TEST(Config, KeysThatHoldDotsAreFound) {
  // tuned.yaml's shape: method → config key → value.
  const Config c =
      Config::FromString("o4a:\n  nav.stop_threshold: 5.7\n  nav.repulsor_radius: 2.4\n", "tuned");
  EXPECT_TRUE(c.Has("o4a.nav.stop_threshold"));
  EXPECT_DOUBLE_EQ(c.GetDouble("o4a.nav.stop_threshold", 0), 5.7);
  EXPECT_DOUBLE_EQ(c.GetDouble("o4a.nav.repulsor_radius", 0), 2.4);
  EXPECT_FALSE(c.Has("o4a.nav.missing"));
  EXPECT_FALSE(c.Has("o4a.nav"));  // a prefix of a dotted key is not a key
  EXPECT_FALSE(c.Has("sptm.nav.stop_threshold"));
}

TEST(Config, SetOverridesExistingKeysAndRejectsTypos) {
  Config c = Config::FromString("sim:\n  image_width: 64\n", "t");
  c.Set("sim.image_width=128");
  EXPECT_EQ(c.GetInt("sim.image_width", 0), 128);
  EXPECT_THROW(c.Set("sim.image_widht=3"), InputError);
  EXPECT_THROW(c.Set("no_equals_sign"), InputError);
  // A key the config leaves to its default but the schema lists can be set; a typo still cannot.
  const Config schema = Config::FromString("sim:\n  image_width: 64\n  actuation_noise_scale: 0\n", "schema");
  c.Set("sim.actuation_noise_scale=1", schema);
  EXPECT_DOUBLE_EQ(c.GetDouble("sim.actuation_noise_scale", 0), 1.0);
  EXPECT_THROW(c.Set("sim.actuation_noise_scael=1", schema), InputError);
  c.Override("brand.new", "2.5");
  EXPECT_DOUBLE_EQ(c.GetDouble("brand.new", 0), 2.5);
}

TEST(Config, AddMissingKeepsWhatIsSetAndAddsTheRest) {
  Config old = Config::FromString("train_ik:\n  steps: 5\nsim:\n  image_width: 32\n", "old");
  const Config defaults = Config::FromString(
      "train_ik:\n  steps: 1000\n  learning_rate: 2.0e-4\n  nested:\n    k: [1, 2]\nsim:\n  hfov_deg: 90\n",
      "d");
  old.AddMissing(defaults, "train_ik");
  EXPECT_EQ(old.GetInt("train_ik.steps", 0), 5);
  EXPECT_DOUBLE_EQ(old.GetDouble("train_ik.learning_rate", 0), 2e-4);
  EXPECT_EQ(old.GetDoubleList("train_ik.nested.k", {}).size(), 2u);
  EXPECT_FALSE(old.Has("sim.hfov_deg"));  // other sections untouched
  old.AddMissing(defaults, "no_such_section");
}

TEST(Config, CopySectionOverwritesOneSectionOnly) {
  Config bundle =
      Config::FromString("train_geodesic:\n  steps: 8000\n  sources: 64\nnav:\n  buffer_size: 500\n", "b");
  const Config used =
      Config::FromString("train_geodesic:\n  steps: 48000\n  new_key: 3\nnav:\n  buffer_size: 1000\n", "u");
  bundle.CopySection(used, "train_geodesic");
  EXPECT_EQ(bundle.GetInt("train_geodesic.steps", 0), 48000);
  EXPECT_EQ(bundle.GetInt("train_geodesic.new_key", 0), 3);
  EXPECT_EQ(bundle.GetInt("train_geodesic.sources", 0), 64);  // a key `used` lacks stays
  EXPECT_EQ(bundle.GetInt("nav.buffer_size", 0), 500);        // other sections untouched
}

TEST(Config, WrongTypeNamesTheKey) {
  const Config c = Config::FromString("sim:\n  image_width: wide\n", "cfg.yaml");
  try {
    c.GetInt("sim.image_width", 0);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), "cfg.yaml");
    EXPECT_EQ(e.field(), "sim.image_width");
  }
}

TEST(Config, MalformedAndMissingFilesAreInputErrors) {
  const std::string dir = test::TempDir();
  std::ofstream(dir + "/bad.yaml") << "sim: [unclosed\n";
  EXPECT_THROW(Config::Load(dir + "/bad.yaml"), InputError);
  EXPECT_THROW(Config::Load(dir + "/absent.yaml"), InputError);
}

TEST(Config, BaseIsLoadedFirstAndOverwrittenKeyByKey) {
  const std::string dir = test::TempDir();
  std::ofstream(dir + "/root.yaml") << "a: {x: 1, y: 2}\nb: {z: [1, 2]}\n";
  std::ofstream(dir + "/mid.yaml") << "base: root.yaml\na: {y: 5}\n";
  std::ofstream(dir + "/top.yaml") << "base: mid.yaml\nb: {z: [3]}\n";
  const Config c = Config::Load(dir + "/top.yaml");
  EXPECT_EQ(c.GetInt("a.x", 0), 1);
  EXPECT_EQ(c.GetInt("a.y", 0), 5);
  EXPECT_EQ(c.GetDoubleList("b.z", {}), std::vector<double>{3});
  EXPECT_FALSE(c.Has("base"));
  EXPECT_EQ(c.source(), dir + "/top.yaml");

  std::ofstream(dir + "/typo.yaml") << "base: root.yaml\na: {yy: 5}\n";
  try {
    Config::Load(dir + "/typo.yaml");
    FAIL() << "a key the base lacks was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("a.yy"), std::string::npos) << e.what();
  }
  std::ofstream(dir + "/loop.yaml") << "base: loop.yaml\n";
  EXPECT_THROW(Config::Load(dir + "/loop.yaml"), InputError);
  std::ofstream(dir + "/absent_base.yaml") << "base: nowhere.yaml\n";
  EXPECT_THROW(Config::Load(dir + "/absent_base.yaml"), InputError);
}

TEST(Config, AConfigFileWithoutBaseMayHoldOnlyTheReferencesKeys) {
  const std::string dir = test::TempDir();
  std::ofstream(dir + "/reference.yaml")
      << "sim: {image_width: 64, image_height: 64}\ncollect: {steps: 10}\n";
  std::ofstream(dir + "/subset.yaml") << "sim: {image_width: 32}\n";
  std::ofstream(dir + "/typo.yaml") << "sim: {image_widht: 32}\ncollect: {steps: 3}\n";
  std::ofstream(dir + "/top_typo.yaml") << "colect: {steps: 3}\n";
  const Config reference = Config::Load(dir + "/reference.yaml");
  EXPECT_EQ(Config::Load(dir + "/subset.yaml", reference).GetInt("sim.image_width", 0), 32);
  try {
    Config::Load(dir + "/typo.yaml", reference);
    FAIL() << "a misspelled key was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), dir + "/typo.yaml");
    EXPECT_EQ(e.field(), "sim.image_widht");
  }
  try {
    Config::Load(dir + "/top_typo.yaml", reference);
    FAIL() << "a misspelled section was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "colect.steps");
  }
  // Without a reference (a bundle's own config) any key is kept.
  EXPECT_TRUE(Config::Load(dir + "/typo.yaml").Has("sim.image_widht"));
  // Every shipped config holds only keys of demo.yaml.
  const Config demo = Config::Load(std::string(O4A_SOURCE_DIR) + "/configs/demo.yaml");
  for (const char* name : {"paper", "long", "tiny", "realistic"})
    EXPECT_NO_THROW(Config::Load(std::string(O4A_SOURCE_DIR) + "/configs/" + name + ".yaml", demo)) << name;
}

TEST(Config, ShippedConfigsLoad) {
  for (const char* name : {"demo", "paper", "long"}) {
    const Config c = Config::Load(std::string(O4A_SOURCE_DIR) + "/configs/" + name + ".yaml");
    EXPECT_DOUBLE_EQ(c.GetDouble("sim.forward_step_m", 0), 0.25) << name;
    EXPECT_DOUBLE_EQ(c.GetDouble("sim.rotate_step_deg", 0), 15.0) << name;
    EXPECT_FALSE(c.Has("base")) << name;
  }
  const Config long_recipe = Config::Load(std::string(O4A_SOURCE_DIR) + "/configs/long.yaml");
  EXPECT_EQ(long_recipe.GetInt("train_local.steps", 0), 32000);
  EXPECT_EQ(long_recipe.GetInt("collect.trajectories", 0), 80);
  EXPECT_EQ(long_recipe.GetInt("nav.stop_descent_steps", -1), 4);
  EXPECT_DOUBLE_EQ(long_recipe.GetDouble("nav.repulsor_weight", 0), 2.0);
  EXPECT_TRUE(long_recipe.GetBool("graph.cycle_check", false));
  EXPECT_FALSE(
      long_recipe.GetBool("graph.keep_unregistered", true));  // demo.yaml's: the check drops their closures
  EXPECT_EQ(long_recipe.GetInt("nav.buffer_size", 0), 500);   // nav keys it lacks: demo.yaml's
  EXPECT_EQ(long_recipe.GetInt("train_ik.steps", 0), 1000);   // from demo.yaml
  // realistic.yaml: the recipe with every noise source on.
  const Config realistic = Config::Load(std::string(O4A_SOURCE_DIR) + "/configs/realistic.yaml");
  EXPECT_EQ(realistic.GetInt("train_local.steps", 0), 32000);
  EXPECT_DOUBLE_EQ(realistic.GetDouble("sim.actuation_noise_scale", 0), 1.0);
  EXPECT_LT(realistic.GetDouble("sim.navigation_light_gain", 1), 1.0);
  EXPECT_GT(realistic.GetDouble("sim.scan_dropout_prob", 0), 0.0);
  EXPECT_EQ(realistic.GetInt("train.dead_reckoning_span", 0), 16);
  EXPECT_TRUE(realistic.GetBool("train.refine_placement", false));  // with long.yaml's cycle check
  EXPECT_TRUE(realistic.GetBool("graph.cycle_check", false));
  EXPECT_TRUE(realistic.GetBool("train.join_pieces", false));
  EXPECT_DOUBLE_EQ(realistic.GetDouble("nav.stop_threshold", 0), 2.5);
  EXPECT_EQ(realistic.GetInt("nav.stop_descent_steps", 0), 4);  // long.yaml's, kept beside it
}

// yaml-cpp's LoadFile on a folder let a std::ios_failure escape (found by tests/fuzz/config_fuzz).
TEST(Config, AFolderIsAnInputErrorAsFileOrAsBase) {
  const std::string dir = test::TempDir();
  std::filesystem::create_directories(dir + "/folder.yaml");
  EXPECT_THROW(Config::Load(dir + "/folder.yaml"), InputError);
  std::ofstream(dir + "/c.yaml") << "base: .\n";
  try {
    Config::Load(dir + "/c.yaml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("not a regular file"), std::string::npos) << e.what();
  }
}

// A sequence or a mapping as a key let YAML's bad conversion escape from Load (found reviewing
// config.cc for tests/fuzz/config_fuzz, which then reproduced it).
TEST(Config, AKeyThatIsNotANameIsAnInputError) {
  const std::string dir = test::TempDir();
  std::ofstream(dir + "/top.yaml") << "? [a, b]\n: 1\n";
  std::ofstream(dir + "/nested.yaml") << "sim:\n  ? {x: 1}\n  : 2\n";
  EXPECT_THROW(Config::Load(dir + "/top.yaml"), InputError);
  EXPECT_THROW(Config::Load(dir + "/nested.yaml"), InputError);
  EXPECT_THROW(Config::FromString("sim: {[1]: 2}\n", "bundle.yaml"), InputError);
  // An empty name (config_fuzz: `"": 1` over a base reached an empty key's last part).
  std::ofstream(dir + "/base.yaml") << "sim:\n  image_width: 64\n";
  for (const char* text : {"base: base.yaml\n\"\": 1\n", "base: base.yaml\nsim:\n  \"\": 1\n",
                           "base: base.yaml\n\"sim.\": 1\n", "base: base.yaml\n\"sim..image_width\": 1\n"}) {
    std::ofstream(dir + "/empty.yaml") << text;
    EXPECT_THROW(Config::Load(dir + "/empty.yaml"), InputError) << text;
  }
  Config c = Config::Load(dir + "/base.yaml");
  EXPECT_THROW(c.Set("=1"), InputError);
  EXPECT_THROW(c.Set(".=1"), InputError);
  EXPECT_THROW(c.Override("sim..image_width", "1"), InputError);
  EXPECT_FALSE(c.Has(""));
}

TEST(Config, ASectionGivenAValueIsAnInputErrorNotTheDefaults) {
  // `sim: 3` would replace the whole section, and every sim.* key would read its default.
  const std::string dir = test::TempDir();
  std::ofstream(dir + "/base.yaml") << "sim:\n  image_width: 64\n";
  std::ofstream(dir + "/over.yaml") << "base: base.yaml\nsim: 3\n";
  std::ofstream(dir + "/plain.yaml") << "sim: 3\n";
  EXPECT_THROW(Config::Load(dir + "/over.yaml"), InputError);
  EXPECT_THROW(Config::Load(dir + "/plain.yaml", Config::Load(dir + "/base.yaml")), InputError);
  Config c = Config::Load(dir + "/base.yaml");
  EXPECT_THROW(c.Set("sim=3"), InputError);
  EXPECT_THROW(c.Set("sim=3", c), InputError);
  c.Set("sim.image_width=32");
  EXPECT_EQ(c.GetInt("sim.image_width", 0), 32);
}

}  // namespace
}  // namespace o4a
