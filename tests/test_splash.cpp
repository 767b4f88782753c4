// Splashes (MODEL.md §10): thresholds, the droplet count, the elliptic cylinder, the volume
// taken, no second splash, and nothing at all for a scene without `splash`.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>

#include "real_names.h"
#include "shizuku/scene.h"
#include "shizuku/world.h"

namespace shizuku {
namespace test_splash {
namespace {

alignas(16) unsigned char g_buffer[1 << 18];

const SceneDesc& Parse(const char* text) {
  static SceneDesc desc;
  SceneStatus status{};
  EXPECT_TRUE(Scene_Parse(text, strlen(text), "splash.scene", &desc, &status)) << status.message;
  return desc;
}

template <class R>
World<R>& Make(const char* text) {
  static World<R> w;
  EXPECT_EQ(w.Init(Parse(text), g_buffer, sizeof g_buffer), WorldError::kOk);
  return w;
}

template <class R>
void StepChecked(World<R>& w) {
  w.Step();
  ASSERT_EQ(w.Ledger().error_ul, 0) << "step " << w.steps();
}

template <class R>
class Splash : public ::testing::Test {};
using Reals = ::testing::Types<Fixed, float, double>;
TYPED_TEST_SUITE(Splash, Reals, RealNames);

// A tap over the table: `rate` mL/s for `open` seconds, `vx` cm/s sideways.
std::string TapScene(const char* rate, const char* open, const char* features = "splash",
                     const char* velocity = "0 0 0") {
  char text[400];
  snprintf(text, sizeof text,
           "[scene]\nfeatures = %s\n[source tap]\nposition = 0 20 0\nrate = %s\nopen = %s\n"
           "velocity = %s\n",
           features, rate, open, velocity);
  return text;
}

TYPED_TEST(Splash, OnlyTheFirstLandingOfASegmentSplashesBelowMBig) {
  using R = TypeParam;
  // 60 mL/s: every particle holds 3000 µL, between M_small (500) and M_big (4000): only the
  // segment's first landing splashes, into ceil(3000 / (10 * 50)) = 6 droplets.
  World<R>& w = Make<R>(TapScene("60", "0-1").c_str());
  for (int i = 0; i < 90; ++i) StepChecked(w);
  EXPECT_EQ(w.droplets_created(), 6);
}

TYPED_TEST(Splash, EveryParticleAboveMBigSplashes) {
  using R = TypeParam;
  // 200 mL/s: 10000 µL particles (created every 3rd step) all exceed M_big.
  World<R>& w = Make<R>(TapScene("200", "0-0.5").c_str());
  int64_t expected = 0;
  int64_t last_created = 0;
  int landings = 0;
  for (int i = 0; i < 120; ++i) {
    StepChecked(w);
    if (w.droplets_created() != last_created) {
      ++landings;
      last_created = w.droplets_created();
    }
  }
  // 30 steps of 3333.3 µL: particles of 10000 µL; each makes ceil(10000 / 500) = 20.
  expected = 20 * 10;
  EXPECT_EQ(w.droplets_created(), expected);
  EXPECT_EQ(landings, 10);
}

TYPED_TEST(Splash, DropletsTakeATenthOfTheLandingParticle) {
  using R = TypeParam;
  // One particle of exactly 1000 µL (60 mL/s for one step): 100 µL in ceil(1000/500) = 2
  // droplets of 50 µL.
  World<R>& w = Make<R>(TapScene("60", "0-0.016").c_str());
  int64_t droplets_ul = 0;
  for (int i = 0; i < 60 && w.droplets_created() == 0; ++i) StepChecked(w);
  ASSERT_EQ(w.droplets_created(), 2);
  int count = 0;
  for (uint16_t s = 1; s <= w.droplets().capacity(); ++s) {
    if (!w.droplets().AliveAt(s)) continue;
    ++count;
    EXPECT_EQ(w.droplets().At(s).volume_ul, 50);
    droplets_ul += w.droplets().At(s).volume_ul;
  }
  EXPECT_EQ(count, 2);
  EXPECT_EQ(droplets_ul, 100);
  EXPECT_EQ(w.Ledger().droplets_ul, 100);
  EXPECT_EQ(w.ground_ul() + w.Ledger().falling_ul, 900);
}

TYPED_TEST(Splash, DropletsNeverSplashAgainAndAllLand) {
  using R = TypeParam;
  World<R>& w = Make<R>(TapScene("300", "0-0.1").c_str());
  for (int i = 0; i < 60; ++i) StepChecked(w);
  const int64_t made = w.droplets_created();
  EXPECT_GT(made, 0);
  for (int i = 0; i < 600; ++i) StepChecked(w);
  EXPECT_EQ(w.droplets_created(), made);  // the droplets landed without splashing
  EXPECT_EQ(w.droplets().count(), 0);
  EXPECT_EQ(w.ground_ul(), 30000);
}

TYPED_TEST(Splash, DropletsLieInTheTurnedEllipticCylinder) {
  using R = TypeParam;
  // A stream thrown along (3, 0, 4): the cylinder's long axis lies along that direction.
  World<R>& w = Make<R>(TapScene("600", "0-0.05", "splash", "150 0 200").c_str());
  const ModelParams<R>& m = w.params();
  // Follow the front particle to its landing step, and predict its velocity there.
  double px = 0, py = 0, pz = 0, qx = 0, qy = 0, qz = 0;
  int32_t volume = 0;
  while (w.droplets_created() == 0 && w.steps() < 240) {
    for (uint16_t s = 1; s <= w.particles().capacity(); ++s) {
      if (!w.particles().AliveAt(s) || w.particles().At(s).older != 0) continue;
      const KeyParticle<R>& p = w.particles().At(s);
      px = ToDouble(p.position.x), py = ToDouble(p.position.y), pz = ToDouble(p.position.z);
      qx = ToDouble(p.previous.x), qy = ToDouble(p.previous.y), qz = ToDouble(p.previous.z);
      volume = p.volume_ul;
    }
    StepChecked(w);
  }
  ASSERT_GT(w.droplets_created(), 10);
  const double hz = 60, g = 980.665;
  // Verlet step: new = 2 p - q + g dt^2; u = (new - p) hz.
  const double ux = (px - qx) * hz, uz = (pz - qz) * hz;
  const double uy = (py - qy) * hz - g / hz;
  const double nx = 2 * px - qx, nz = 2 * pz - qz;
  const double j = ToDouble(m.splash_j) * std::cbrt(volume / 1000.0) *
                   ToDouble(m.splash_first_factor);  // first impact, on the ground
  const double speed = std::sqrt(ux * ux + uy * uy + uz * uz);
  const double big = std::max(j * std::max(std::fabs(ux), std::fabs(uz)), j * speed / 5);
  const double small = std::max(j * std::min(std::fabs(ux), std::fabs(uz)), j * speed / 5);
  const double height = std::max(j * std::fabs(uy), 0.2);
  const double hl = std::sqrt(ux * ux + uz * uz);
  const double e1x = ux / hl, e1z = uz / hl;
  int inside = 0, total = 0;
  double widest = 0;
  for (uint16_t s = 1; s <= w.droplets().capacity(); ++s) {
    if (!w.droplets().AliveAt(s)) continue;
    const KeyParticle<R>& d = w.droplets().At(s);
    // Droplets are placed in the landing step and have not moved yet.
    const double ox = ToDouble(d.position.x) - nx, oz = ToDouble(d.position.z) - nz;
    const double oy = ToDouble(d.position.y);  // impact at ground_y = 0
    const double a1 = ox * e1x + oz * e1z, a2 = -ox * e1z + oz * e1x;
    const double e = (a1 / big) * (a1 / big) + (a2 / small) * (a2 / small);
    ++total;
    if (e <= 1.0 + 1e-3 && oy >= -1e-3 && oy <= height + 1e-3) ++inside;
    widest = std::max(widest, std::fabs(a1) / big);
  }
  EXPECT_EQ(inside, total);
  EXPECT_GT(widest, 0.5);  // they fill the cylinder, along its long axis too
}

// A stream skimming the table at 80 m/s, its splash constant 60 times the default: the
// crown's radii would be about 130 m (j |u|), and their launch speeds (offset / tau, tau
// short for a flat impact) past Q16.16's range (fuzz_world found the wrap:
// tests/fuzz/regress/world/big-tank-splash-crown-past-the-range). A crown reaches 5 m at most
// now, and its droplets' speeds saturate: they lie within 5 m of each other's impact, and the
// liquid is all there.
TYPED_TEST(Splash, AHugeCrownStaysWithinFiveMetres) {
  using R = TypeParam;
  World<R>& w = Make<R>(
      "[scene]\nfeatures = splash\n[source tap]\nposition = 0 1 0\nrate = 600\n"
      "open = 0-0.05\nvelocity = 8000 0 0\n");
  ModelParams<R> m = w.params();
  m.splash_j = Lit<R>(0.5);
  w.SetParams(m);
  while (w.droplets_created() == 0 && w.steps() < 60) StepChecked(w);
  ASSERT_GT(w.droplets_created(), 0);
  double lo = 1e9, hi = -1e9, lo_z = 1e9, hi_z = -1e9;
  for (uint16_t s = 1; s <= w.droplets().capacity(); ++s) {
    if (!w.droplets().AliveAt(s)) continue;
    const KeyParticle<R>& d = w.droplets().At(s);
    lo = std::min(lo, ToDouble(d.position.x)), hi = std::max(hi, ToDouble(d.position.x));
    lo_z = std::min(lo_z, ToDouble(d.position.z)), hi_z = std::max(hi_z, ToDouble(d.position.z));
    EXPECT_GE(ToDouble(d.position.y), -1e-3);  // launched upwards from the table
  }
  EXPECT_LE(hi - lo, 2 * 500.0 + 1.0);
  EXPECT_LE(hi_z - lo_z, 2 * 500.0 + 1.0);
  EXPECT_GT(hi - lo, 100.0) << "the crown is wide: the cap is what holds it";
  for (int k = 0; k < 120; ++k) StepChecked(w);
}

TYPED_TEST(Splash, SceneWithoutSplashHasNoDropletPoolAndSpendsNothingOnIt) {
  using R = TypeParam;
  const std::string with = TapScene("60", "0-1", "splash");
  const std::string without = TapScene("60", "0-1", "none");
  const size_t bytes_with = World<R>::BufferBytes(Parse(with.c_str()));
  const size_t bytes_without = World<R>::BufferBytes(Parse(without.c_str()));
  EXPECT_GE(bytes_with - bytes_without, 256 * sizeof(KeyParticle<R>));
  World<R>& w = Make<R>(without.c_str());
  EXPECT_EQ(w.droplets().capacity(), 0);
  for (int i = 0; i < 120; ++i) StepChecked(w);
  EXPECT_EQ(w.droplets_created(), 0);
  EXPECT_EQ(w.ground_ul(), 60000);
}

TEST(SplashPool, FullDropletPoolKeepsTheVolumeInTheLandingParticle) {
  // 2000 mL/s: particles of 100 mL make 200 droplets each; the pool (256) fills at once.
  static World<Fixed> w;
  ASSERT_EQ(w.Init(Parse(TapScene("2000", "0-0.5").c_str()), g_buffer, sizeof g_buffer),
            WorldError::kOk);
  for (int i = 0; i < 600; ++i) {
    w.Step();
    ASSERT_EQ(w.Ledger().error_ul, 0);
  }
  EXPECT_GT(w.degrade().droplet_pool_full, 0u);
  EXPECT_EQ(w.droplets().peak(), w.droplets().capacity());
  EXPECT_EQ(w.ground_ul(), 1000000);
}

}  // namespace
}  // namespace test_splash
}  // namespace shizuku

namespace shizuku {
namespace test_splash {
namespace {

TEST(CornersAbsorbed, CountsTheBitsOfEveryMask) {
  for (uint32_t m = 0; m <= 0xffffu; ++m) {
    ASSERT_EQ(Corners_Absorbed(static_cast<uint16_t>(m)), __builtin_popcount(m)) << m;
  }
}

}  // namespace
}  // namespace test_splash
}  // namespace shizuku
