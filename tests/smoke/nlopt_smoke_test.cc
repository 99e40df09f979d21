// NLopt's C++ API is found and linked: bounded derivative-free minimisation (BOBYQA).
#include <gtest/gtest.h>

#include <nlopt.hpp>

namespace {
TEST(NloptSmoke, BobyqaFindsTheBoundedMinimum) {
  nlopt::opt opt(nlopt::LN_BOBYQA, 2);
  opt.set_lower_bounds({-1.0, -1.0});
  opt.set_upper_bounds({1.0, 0.5});
  opt.set_min_objective([](const std::vector<double>& x, std::vector<double>&,
                           void*) { return (x[0] - 0.3) * (x[0] - 0.3) + (x[1] - 0.9) * (x[1] - 0.9); },
                        nullptr);
  opt.set_xtol_rel(1e-8);
  std::vector<double> x{0.0, 0.0};
  double f = 0.0;
  opt.optimize(x, f);
  EXPECT_NEAR(x[0], 0.3, 1e-5);
  EXPECT_NEAR(x[1], 0.5, 1e-6);  // the bound is active
  EXPECT_NEAR(f, 0.16, 1e-6);
}
}  // namespace
