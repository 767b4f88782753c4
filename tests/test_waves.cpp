// Surface waves, sloshing and the vortex (waves.h) against closed-form physics.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "platform/bench/wave_experiments.h"
#include "real_names.h"

namespace shizuku {
namespace {

using waves_lab::WaveKnobs;

template <class R>
class WavesTest : public ::testing::Test {};
using Reals = ::testing::Types<Fixed, float, double>;
TYPED_TEST_SUITE(WavesTest, Reals, RealNames);

TYPED_TEST(WavesTest, ACylinderSloshesAtItsFirstMode) {
  const WaveKnobs k;
  const auto r = waves_lab::Slosh_Cylinder<TypeParam>(4, 8, k);
  std::printf("cylinder a 4 h 8: %.4f Hz (analytic %.4f), growth %.3f\n", r.measured_hz,
              r.analytic_hz, r.growth);
  EXPECT_NEAR(r.measured_hz / r.analytic_hz, 1.0, 0.05);
  EXPECT_LT(r.growth, 1.0);
  EXPECT_EQ(r.ledger_error_ul, 0);
  EXPECT_TRUE(r.finite);
}

TYPED_TEST(WavesTest, ABoxSloshesAtItsFirstMode) {
  const WaveKnobs k;
  const auto r = waves_lab::Slosh_Box<TypeParam>(20, 10, 5, k);
  std::printf("box L 20 h 5: %.4f Hz (analytic %.4f), growth %.3f\n", r.measured_hz,
              r.analytic_hz, r.growth);
  EXPECT_NEAR(r.measured_hz / r.analytic_hz, 1.0, 0.05);
  EXPECT_LT(r.growth, 1.0);
}

TYPED_TEST(WavesTest, ARippleInAShallowTrayTravelsAtSqrtGd) {
  const WaveKnobs k;
  const auto r = waves_lab::Ripple_Speed<TypeParam>(30, 20, 1, k);
  std::printf("ripple d 1: %.3f cm/s (sqrt(g d) %.3f)\n", r.measured_cm_s, r.analytic_cm_s);
  EXPECT_NEAR(r.measured_cm_s / r.analytic_cm_s, 1.0, 0.05);
}

TYPED_TEST(WavesTest, AStirredGlassHasTheRankineDip) {
  const WaveKnobs k;
  const auto r = waves_lab::Vortex_Stir<TypeParam>(4, 8, 2, 2, 8, k);
  std::printf("vortex: omega %.3f core %.3f dip %.4f rankine %.4f after %.3f\n", r.omega, r.core,
              r.dip, r.rankine_dip, r.omega_after);
  EXPECT_GT(r.omega, 1.0);
  EXPECT_NEAR(r.dip / r.rankine_dip, 1.0, 0.05);
  EXPECT_LT(std::fabs(r.omega_after), std::fabs(r.omega));
}

}  // namespace
}  // namespace shizuku
