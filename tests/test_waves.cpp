// Surface waves, sloshing and the vortex (waves.h) against closed-form physics.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "core/src/waves_substep.h"
#include "platform/bench/wave_experiments.h"
#include "real_names.h"

namespace shizuku {
namespace test_waves {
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
  std::printf("box L 20 h 5: %.4f Hz (analytic %.4f), growth %.3f\n", r.measured_hz, r.analytic_hz,
              r.growth);
  EXPECT_NEAR(r.measured_hz / r.analytic_hz, 1.0, 0.05);
  EXPECT_LT(r.growth, 1.0);
}

TYPED_TEST(WavesTest, ARippleInAShallowTrayTravelsAtSqrtGd) {
  // The ring's front (waves_lab::FrontTime) at the wall 15 cm away, within 5 % at 16 and 32
  // cells across the tray. Between two probes on the way (printed, not checked) the grid's
  // dispersion shows: the front slows by 3-10 % as the pulse spreads (docs/accuracy.md).
  for (int grid : {16, 32}) {
    WaveKnobs k;
    k.grid = grid;
    const auto r = waves_lab::Ripple_Speed<TypeParam>(30, 20, 1, k);
    std::printf("ripple d 1, %d cells: wall %.3f cm/s, probes %.3f (sqrt(g d) %.3f)\n", grid,
                r.measured_cm_s, r.probes_cm_s, r.analytic_cm_s);
    EXPECT_NEAR(r.measured_cm_s / r.analytic_cm_s, 1.0, 0.05) << grid;
  }
  WaveKnobs k;
  k.grid = 32;
  const auto deeper = waves_lab::Ripple_Speed<TypeParam>(40, 20, 2, k);  // another depth
  std::printf("ripple d 2, 32 cells: wall %.3f cm/s, probes %.3f (sqrt(g d) %.3f)\n",
              deeper.measured_cm_s, deeper.probes_cm_s, deeper.analytic_cm_s);
  EXPECT_NEAR(deeper.measured_cm_s / deeper.analytic_cm_s, 1.0, 0.05);
}

TYPED_TEST(WavesTest, AStirredGlassHasTheRankineDip) {
  const WaveKnobs k;
  const auto r = waves_lab::Vortex_Stir<TypeParam>(4, 8, 2, 2, 8, k);
  std::printf("vortex: omega %.3f core %.3f dip %.4f rankine %.4f surface %.4f after %.3f\n",
              r.omega, r.core, r.dip, r.rankine_dip, r.surface_dip, r.omega_after);
  EXPECT_GT(r.omega, 1.0);
  // The reported dip (the vortex's surface over the grid's wet cells) against the disc's
  // Rankine value; the drawn surface at the axis, waves and all, within 15 %.
  EXPECT_NEAR(r.dip / r.rankine_dip, 1.0, 0.05);
  EXPECT_NEAR(r.surface_dip / r.rankine_dip, 1.0, 0.15);
  EXPECT_LT(std::fabs(r.omega_after), std::fabs(r.omega));
  // Another glass, orbit and speed.
  const auto r2 = waves_lab::Vortex_Stir<TypeParam>(5, 6, 2.5, 3, 6, k);
  std::printf(
      "vortex r 5 d 6, 3 turns/s: omega %.3f core %.3f dip %.4f rankine %.4f surface %.4f\n",
      r2.omega, r2.core, r2.dip, r2.rankine_dip, r2.surface_dip);
  EXPECT_NEAR(r2.dip / r2.rankine_dip, 1.0, 0.05);
  EXPECT_NEAR(r2.surface_dip / r2.rankine_dip, 1.0, 0.15);
  EXPECT_LT(std::fabs(r2.omega_after), std::fabs(r2.omega));
}

}  // namespace
}  // namespace test_waves
}  // namespace shizuku

namespace shizuku {
namespace test_waves {
namespace {

// A nearly full glass shaken as hard as a track can (2 cm jumps every 50 ms, 30 degree
// tilts back and forth) for 5 s, then left alone: 10^5 steps at the finest grid.
constexpr const char* kHardShake = R"(
[scene]
features = waves
wave_grid = 32
[container glass]
shape = cylinder
radius = 4
height = 10
wall = 0.3
position = 0 5.3 0
volume = 477.5221
movable = yes
[track glass]
0     0 5.3 0    0 0 0
)";

template <class R>
struct Shaken {
  SceneDesc desc{};
  std::vector<unsigned char> buffer;
  World<R> world;
};

// How far the highest wet cell of c's surface f lies above the plane of c's rim, cm (at most
// 0 when none does), and which cell that is; only while the rim faces up (axis.y > 0.1).
template <class R>
double HighestAboveTheRim(const ContainerState<R>& c, const WaveField<R>& f, int* cell) {
  const Vec3<R> axis = c.rotation.c1;
  const Vec3<R> rim = c.pose.position + axis * c.half_height;
  double highest = -1e30;
  *cell = -1;
  for (int k = 0; k < f.n * f.n && ToDouble(axis.y) > 0.1; ++k) {
    if (!f.wet[k]) continue;
    const double x = ToDouble(f.centre.x) + (k % f.n + 0.5 - f.n / 2.0) * ToDouble(f.cell);
    const double z = ToDouble(f.centre.z) + (k / f.n + 0.5 - f.n / 2.0) * ToDouble(f.cell);
    const double y = ToDouble(f.centre.y) + f.u[k] / static_cast<double>(1 << kWaveUnitShift);
    const double above = ToDouble(axis.x) * (x - ToDouble(rim.x)) +
                         ToDouble(axis.y) * (y - ToDouble(rim.y)) +
                         ToDouble(axis.z) * (z - ToDouble(rim.z));
    if (above > highest) highest = above, *cell = k;
  }
  return highest;
}

template <class R>
void RunHardShake(int hz, int64_t steps) {
  static Shaken<R> s;
  std::string text = kHardShake;
  char line[96];
  for (int i = 1; i <= 100; ++i) {  // 5 s of jumps
    std::snprintf(line, sizeof line, "%.2f %d 5.3 %d %d %d 0\n", i * 0.05, (i % 2) ? 2 : -2,
                  (i % 3) - 1, (i % 2) ? 30 : -30, (i % 4 < 2) ? 15 : -15);
    text += line;
  }
  text += "5.1 0 5.3 0 0 0 0\n";
  SceneStatus st{};
  ASSERT_TRUE(Scene_Parse(text.c_str(), text.size(), "shake.scene", &s.desc, &st)) << st.message;
  s.desc.step_hz = hz;
  s.buffer.assign(World<R>::BufferBytes(s.desc) + 64, 0);
  World<R>& w = s.world;
  ASSERT_EQ(w.Init(s.desc, s.buffer.data(), s.buffer.size()), WorldError::kOk);
  const WaveField<R>& f = *w.surface(0);
  const int64_t shaking = 6 * hz;  // the track ends at 5.1 s
  double at_rest_start = -1, late_max = 0;
  for (int64_t step = 0; step < steps; ++step) {
    w.Step();
    ASSERT_EQ(w.Ledger().error_ul, 0) << "step " << step;
    // The mean displacement over the wet cells is exactly zero.
    int64_t sum = 0;
    for (int k = 0; k < f.n * f.n; ++k) sum += f.wet[k] ? f.u[k] : 0;
    ASSERT_EQ(sum, 0) << "step " << step;
    const ContainerState<R>& c = w.container(0);
    if (step < shaking || step % 97 == 0) {
      const WaveFigures<R> fig = WaveField_Figures(f);
      ASSERT_TRUE(std::isfinite(ToDouble(fig.rms)) && std::isfinite(ToDouble(c.level)))
          << "step " << step;
      // No cell shows liquid above the rim's plane.
      int cell = -1;
      ASSERT_LE(HighestAboveTheRim(c, f, &cell), 0.01) << "step " << step << " cell " << cell;
    }
    // At rest the waves' envelope only falls: the largest RMS from 40 s after the shaking on
    // is no more than the largest between 20 and 40 s (the RMS itself swings as energy moves
    // between the surface's height and its flow).
    const double rms = ToDouble(WaveField_Figures(f).rms);
    if (step >= shaking + 20 * hz && step < shaking + 40 * hz)
      at_rest_start = std::max(at_rest_start, rms);
    if (step >= shaking + 40 * hz) late_max = std::max(late_max, rms);
  }
  EXPECT_GT(f.spilled_ul, 0) << "a full glass shaken hard spills";
  EXPECT_GT(w.Ledger().ground_ul, 0);
  EXPECT_LE(late_max, at_rest_start + 1e-9) << "no growth at rest";
  EXPECT_TRUE(f.asleep) << "at rest in the end: no work";
  EXPECT_LT(ToDouble(WaveField_Figures(f).rms), 1e-3) << "at rest in the end (10 µm)";
  std::printf(
      "%d Hz: spilled %lld uL, largest rms 20-40 s after the shaking %.6f cm, %d sub-steps\n", hz,
      static_cast<long long>(f.spilled_ul), at_rest_start, f.substeps);
}

TYPED_TEST(WavesTest, HardShakingAtEveryStepRateStaysFiniteExactAndComesToRest) {
  for (int hz : {30, 60, 240}) RunHardShake<TypeParam>(hz, 100000);
}

// A world of scene text `text` in a buffer of its size (one a type, reused by each test).
template <class R>
World<R>& SceneWorld(const char* text, size_t size, const char* name) {
  static SceneDesc desc;
  static std::vector<unsigned char> buffer;
  static World<R> w;
  SceneStatus st{};
  EXPECT_TRUE(Scene_Parse(text, size, name, &desc, &st)) << st.message;
  buffer.assign(World<R>::BufferBytes(desc) + 64, 0);
  EXPECT_EQ(w.Init(desc, buffer.data(), buffer.size()), WorldError::kOk);
  return w;
}

// A beaker tipped slowly to its lip and past it, spilling: no wet cell may show liquid above
// the rim's plane. Between two rebuilds of the grid (half a degree apart) the rim came down
// past the edge cells' resting surface, 0.4 mm above it by the third step (fuzz_world found
// it: tests/fuzz/regress/world/tipping-beaker-rim-below-a-wet-cell); the grid is rebuilt
// when that happens now.
TYPED_TEST(WavesTest, ATippingBeakersSurfaceStaysBelowItsRim) {
  using R = TypeParam;
  static const char kScene[] =
      "[scene]\nfeatures = waves\n[container beaker]\nshape = cylinder\nradius = 7\n"
      "height = 10\nposition = 0 2 0\nvolume = 400\nmovable = yes\n"
      "[track beaker]\n0 0 2 0 0 0 0\n7 0 1 0 120 0 0\n";
  World<R>& w = SceneWorld<R>(kScene, sizeof kScene - 1, "tip.scene");
  ASSERT_GT(w.container_count(), 0);
  const WaveField<R>& f = *w.surface(0);
  const ContainerState<R>& c = w.container(0);
  int spilling = 0;
  for (int step = 0; step < 300; ++step) {
    const int64_t before = c.volume_ul;
    w.Step();
    ASSERT_EQ(w.Ledger().error_ul, 0) << "step " << step;
    if (c.volume_ul < before) ++spilling;
    int cell = -1;
    ASSERT_LE(HighestAboveTheRim(c, f, &cell), 0.01) << "step " << step << ", cell " << cell;
  }
  EXPECT_GT(spilling, 30) << "it must spill over the lip";
}

// A stream landing in a 1900 L tank with 25 cm cells: the column under a cell (cell^2 x
// depth, 42,000 mL) passes Q16.16's range. Impact's products wrapped there, which the
// sanitizer build's SHIZUKU_FIXED_TRAP stops at (fuzz_world found it:
// tests/fuzz/regress/world/big-tank-impact-column-past-32-litres); they saturate now.
TYPED_TEST(WavesTest, AStreamLandingOverADeepColumnStaysInRange) {
  using R = TypeParam;
  static const char kScene[] =
      "[scene]\nfeatures = waves\nwave_grid = 8\nduration = 2\n"
      "[container tank]\nshape = box\nsize = 200 70 140\nposition = 0 36 0\n"
      "volume = 1900000\n"
      "[source tap]\nposition = 0 120 0\nrate = 60\nopen = 0-1\n";
  World<R>& w = SceneWorld<R>(kScene, sizeof kScene - 1, "deep.scene");
  ASSERT_GT(w.container_count(), 0);
  const WaveField<R>& f = *w.surface(0);
  int32_t most = 0;
  for (int step = 0; step < 120; ++step) {
    w.Step();
    ASSERT_EQ(w.Ledger().error_ul, 0) << "step " << step;
    for (int k = 0; k < f.n * f.n; ++k) most = std::max(most, std::abs(f.u[k]));
    if (step == 0) {  // the grid is built in the first step
      const double cell = ToDouble(f.cell), depth = ToDouble(f.depth);
      EXPECT_GT(cell * cell * depth, 32768.0) << "the column must pass Q16.16's range";
    }
  }
  EXPECT_EQ(w.Ledger().containers_ul, 1900000000 + 60000);  // the whole stream landed
  EXPECT_GT(most, 0) << "the landing made waves";
}

// A displacement that meets the field's limit (+-2^29 units, 512 cm) is clamped; the clamp
// must not take volume from the surface. Found by fuzz_world (tests/fuzz/regress/world/
// big-box-flung-to-the-units-limit): an 1800 L box, 70 L in it, under 9 g, its track tilting
// it, then flung by an input pose 62 degrees about every axis: its slosh meets the limit 47
// steps later and the waves' sum drifted by 3.3 million units (3 cm of one cell).
TYPED_TEST(WavesTest, AClampAtTheUnitsLimitKeepsTheSurfacesZeroSum) {
  using R = TypeParam;
  static const char kScene[] =
      "[scene]\nfeatures = waves\nwave_grid = 32\ngravity = 0 -9000 0\n"
      "[container tank]\nshape = box\nsize = 150 100 120\nposition = 0 2 0\n"
      "volume = 70000\nmovable = yes\n"
      "[track tank]\n0.2 0 5 2 -10 5 0\n0.4 0 5 0 0 0 0\n";
  World<R>& w = SceneWorld<R>(kScene, sizeof kScene - 1, "flung.scene");
  ASSERT_GT(w.container_count(), 0);
  const WaveField<R>& f = *w.surface(0);
  int32_t most = 0;
  for (int step = 0; step < 81; ++step) {
    if (step == 21) {  // as fuzz_world's pose command: 6.2 cm and 62 degrees off each axis
      const Pose<R> now = w.container(0).pose;
      const R at[3] = {now.position.x, now.position.y, now.position.z};
      const Angle ang[3] = {now.theta, now.phi, now.psi};
      int64_t pos[3], deg[3];
      for (int k = 0; k < 3; ++k) {
        pos[k] = std::llround(ToDouble(at[k]) * 1e6) - 6200000;
        double d = Angle_ToDegrees(ang[k]);
        if (d > 180) d -= 360;
        deg[k] = std::llround(d * 1e6) - 62000000;
      }
      ASSERT_TRUE(w.SetContainerPose(0, {FromE6<R>(pos[0]), FromE6<R>(pos[1]), FromE6<R>(pos[2])},
                                     Angle_FromDegreesE6(deg[0]), Angle_FromDegreesE6(deg[1]),
                                     Angle_FromDegreesE6(deg[2])));
    }
    w.Step();
    ASSERT_EQ(w.Ledger().error_ul, 0) << "step " << step;
    int64_t sum = 0;
    for (int k = 0; k < f.n * f.n; ++k) {
      if (!f.wet[k]) continue;
      sum += f.u[k];
      most = std::max(most, std::abs(f.u[k]));
    }
    ASSERT_EQ(sum, 0) << "step " << step;
  }
  std::printf("largest |u| %d units (%.1f cm)\n", most, most / double(1 << kWaveUnitShift));
}

}  // namespace
}  // namespace test_waves
}  // namespace shizuku

namespace shizuku {
namespace test_waves {
namespace {

TYPED_TEST(WavesTest, ASceneWithoutWavesPaysNothingAndWithThemPaysTheGrid) {
  using R = TypeParam;
  static SceneDesc desc;
  SceneStatus st{};
  // tap-cup lists neither waves nor vortex: its bytes do not depend on the wave grid.
  ASSERT_TRUE(Scene_LoadBuiltin("tap-cup", &desc, &st));
  const size_t plain = World<R>::BufferBytes(desc);
  desc.wave_grid = kWaveGridMax;
  EXPECT_EQ(World<R>::BufferBytes(desc), plain);
  // lab lists waves: each of its containers pays its grid, 21 bytes a cell in every type
  // (a displacement, two fluxes and two Courant numbers, all int32, and a wet flag).
  ASSERT_TRUE(Scene_LoadBuiltin("lab", &desc, &st));
  const size_t with = World<R>::BufferBytes(desc);
  desc.features &= ~static_cast<uint32_t>(kFeatureWaves | kFeatureVortex);
  const size_t without = World<R>::BufferBytes(desc);
  const size_t cells = static_cast<size_t>(desc.wave_grid * desc.wave_grid);
  const size_t per = (with - without) / static_cast<size_t>(desc.container_count);
  std::printf("lab: %zu bytes with waves, %zu without; %zu per container (%d x %d cells)\n", with,
              without, per, desc.wave_grid, desc.wave_grid);
  EXPECT_GE(per, cells * (5 * 4 + 1));
  EXPECT_LE(per, cells * (5 * 4 + 1) + sizeof(WaveField<R>) + 64);
  EXPECT_LE(with, 64u * 1024u) << "lab with waves within 64 KiB";
}

}  // namespace
}  // namespace test_waves
}  // namespace shizuku

namespace shizuku {
namespace test_waves {
namespace {

// Runs `text` for `seconds` and returns the largest wave RMS of container 0 (cm), checking
// the ledger and the zero mean at every step.
template <class R>
double LargestRms(const char* text, double seconds) {
  static SceneDesc desc;
  SceneStatus st{};
  EXPECT_TRUE(Scene_Parse(text, std::strlen(text), "t.scene", &desc, &st)) << st.message;
  std::vector<unsigned char> buffer(World<R>::BufferBytes(desc) + 64);
  static World<R> w;
  EXPECT_EQ(w.Init(desc, buffer.data(), buffer.size()), WorldError::kOk);
  double largest = 0;
  for (int s = 0; s < static_cast<int>(seconds * desc.step_hz); ++s) {
    w.Step();
    EXPECT_EQ(w.Ledger().error_ul, 0);
    const WaveField<R>& f = *w.surface(0);
    int64_t sum = 0;
    for (int k = 0; k < f.n * f.n; ++k) sum += f.wet[k] ? f.u[k] : 0;
    EXPECT_EQ(sum, 0);
    largest = std::max(largest, ToDouble(WaveField_Figures(f).rms));
  }
  return largest;
}

TYPED_TEST(WavesTest, FastTiltingAndALandingStreamMakeWavesWithoutVolume) {
  // A glass tipped 20 degrees in 0.1 s and held.
  const double tilt = LargestRms<TypeParam>(R"(
[scene]
features = waves
[container glass]
shape = cylinder
radius = 4
height = 12
position = 0 6.2 0
volume = 300
movable = yes
[track glass]
0    0 6.2 0  0 0 0
0.5  0 6.2 0  0 0 0
0.6  0 6.2 0 20 0 0
)",
                                            2.0);
  // The same glass upright under a tap: the stream's landing makes ripples.
  const double tap = LargestRms<TypeParam>(R"(
[scene]
features = waves
[container glass]
shape = cylinder
radius = 4
height = 12
position = 0 6.2 0
volume = 300
[source tap]
position = 1 25 0
rate = 40
open = 0-1.5
)",
                                           2.0);
  // Held still, nothing moves.
  const double still = LargestRms<TypeParam>(R"(
[scene]
features = waves
[container glass]
shape = cylinder
radius = 4
height = 12
position = 0 6.2 0
volume = 300
)",
                                             1.0);
  std::printf("largest rms: fast tilt %.4f cm, tap %.4f cm, still %.4f cm\n", tilt, tap, still);
  EXPECT_GT(tilt, 0.01);
  EXPECT_GT(tap, 0.005);
  EXPECT_EQ(still, 0.0);
}

// The kernel's 32-bit flux (waves_substep.h) is the 64-bit formula it stands for: the
// products split into 16-bit halves lose nothing, over the whole range its bounds allow.
TEST(WavesKernel, TheThirtyTwoBitFluxIsTheSixtyFourBitFormula) {
  using waves_detail::Flux;
  using waves_detail::kMostLost;
  using waves_detail::kSlopeLimit;
  using waves_detail::kUnitLimit;
  auto round_shift = [](int64_t v, int s) {  // half away from zero
    return v >= 0 ? (v + (int64_t{1} << (s - 1))) >> s : -((-v + (int64_t{1} << (s - 1))) >> s);
  };
  auto reference = [&](int32_t q, int32_t slope, int32_t k, int32_t lost) {
    const int64_t s = std::min<int64_t>(kSlopeLimit, std::max<int64_t>(-kSlopeLimit, slope));
    const int64_t v = q - round_shift(int64_t{q} * lost, 16) +
                      round_shift(s * k, 16 - waves_detail::kFluxFineBits);
    return static_cast<int32_t>(std::min<int64_t>(kUnitLimit, std::max<int64_t>(-kUnitLimit, v)));
  };
  uint64_t x = 0x9e3779b97f4a7c15ULL;
  auto next = [&x]() {
    x ^= x << 13, x ^= x >> 7, x ^= x << 17;
    return x;
  };
  const int32_t kMostK = 27689;  // 0.65^2 in Q16: the Courant bound's largest k
  const int32_t edges_q[] = {
      0, 1, -1, 15, -16, 65535, -65536, int32_t{1} << 29, -(int32_t{1} << 29)};
  const int32_t edges_s[] = {
      0, 1, -1, 2047, -2048, kSlopeLimit, -kSlopeLimit, int32_t{1} << 30, -(int32_t{1} << 30)};
  int checked = 0;
  for (int32_t q : edges_q) {
    for (int32_t s : edges_s) {
      for (int32_t k : {0, 1, 4096, kMostK}) {
        for (int32_t lost : {0, 1, 364, kMostLost}) {
          ASSERT_EQ(Flux(q, s, k, lost), reference(q, s, k, lost)) << q << " " << s << " " << k;
          ++checked;
        }
      }
    }
  }
  for (int i = 0; i < 1000000; ++i) {
    const int32_t q = static_cast<int32_t>(next() % (2 * (uint64_t{1} << 29) + 1)) - (1 << 29);
    const int32_t s = static_cast<int32_t>(next() % (uint64_t{1} << 31)) - (1 << 30);
    const int32_t k = static_cast<int32_t>(next() % (kMostK + 1));
    const int32_t lost = static_cast<int32_t>(next() % (kMostLost + 1));
    ASSERT_EQ(Flux(q, s, k, lost), reference(q, s, k, lost)) << q << " " << s << " " << k;
    ++checked;
  }
  EXPECT_GT(checked, 1000000);
}

// The tanh table the wave speeds come from: within 1.2e-4 of tanh over 0..8 (and 0 below).
TEST(WavesKernel, TheTanhTableIsWithinItsStatedError) {
  double worst = 0;
  for (int i = -100; i <= 8 * 4096; ++i) {
    const double xv = i / 4096.0;
    const int64_t raw = std::lround(xv * 65536);
    const int32_t t = waves_detail::TanhQ16(raw);
    const double want = raw <= 0 ? 0 : std::tanh(static_cast<double>(raw) / 65536.0);
    worst = std::max(worst, std::fabs(t / 65536.0 - want));
  }
  std::printf("tanh table: largest error %.2e\n", worst);
  EXPECT_LT(worst, 1.2e-4);
  EXPECT_EQ(ToDouble(waves_detail::Tanh(Fixed::FromRaw(65536 * 7))), 1.0);
  EXPECT_NEAR(waves_detail::Tanh(0.5), std::tanh(0.5), 1.2e-4);
  EXPECT_NEAR(waves_detail::Tanh(2.0f), std::tanh(2.0), 1.2e-4);
}

}  // namespace
}  // namespace test_waves
}  // namespace shizuku
