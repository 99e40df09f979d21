#include "o4a/core/config.h"

#include <gtest/gtest.h>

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

TEST(Config, SetOverridesExistingKeysAndRejectsTypos) {
  Config c = Config::FromString("sim:\n  image_width: 64\n", "t");
  c.Set("sim.image_width=128");
  EXPECT_EQ(c.GetInt("sim.image_width", 0), 128);
  EXPECT_THROW(c.Set("sim.image_widht=3"), InputError);
  EXPECT_THROW(c.Set("no_equals_sign"), InputError);
  c.Override("brand.new", "2.5");
  EXPECT_DOUBLE_EQ(c.GetDouble("brand.new", 0), 2.5);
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

TEST(Config, ShippedConfigsLoad) {
  for (const char* name : {"demo", "paper"}) {
    const Config c = Config::Load(std::string(O4A_SOURCE_DIR) + "/configs/" + name + ".yaml");
    EXPECT_DOUBLE_EQ(c.GetDouble("sim.forward_step_m", 0), 0.25) << name;
    EXPECT_DOUBLE_EQ(c.GetDouble("sim.rotate_step_deg", 0), 15.0) << name;
  }
}

}  // namespace
}  // namespace o4a
