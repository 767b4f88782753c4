// The defects a hostile user found (issue "Hardening"), each a test that failed before its
// fix, with variants at other sizes, heights and places: the rule must hold in general, not
// for the example that found it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>

#include "real_names.h"
#include "shizuku/container.h"
#include "shizuku/envelope.h"
#include "shizuku/scene.h"
#include "shizuku/world.h"

namespace shizuku {
namespace test_defects {
namespace {

alignas(16) unsigned char g_buffer[1 << 20];

SceneDesc ParseOk(const std::string& text) {
  SceneDesc desc{};
  SceneStatus status{};
  EXPECT_TRUE(Scene_Parse(text.data(), text.size(), "defect.scene", &desc, &status))
      << status.message << "\n"
      << text;
  return desc;
}

template <class R>
World<R>& Make(const SceneDesc& desc) {
  static World<R> w;
  EXPECT_EQ(w.Init(desc, g_buffer, sizeof g_buffer), WorldError::kOk);
  return w;
}

// Steps `n` times, checking the ledger at every step.
template <class R>
void Run(World<R>& w, int n) {
  for (int i = 0; i < n; ++i) {
    w.Step();
    const VolumeLedger l = w.Ledger();
    ASSERT_EQ(l.error_ul, 0) << "step " << w.steps();
  }
}

template <class R>
class Defect : public ::testing::Test {};
using Reals = ::testing::Types<Fixed, float, double>;
TYPED_TEST_SUITE(Defect, Reals, RealNames);

std::string Fmt(const char* f, double a = 0, double b = 0, double c = 0, double d = 0,
                double e = 0) {
  char buf[512];
  std::snprintf(buf, sizeof buf, f, a, b, c, d, e);
  return buf;
}

// ---- A cup below a tank is not dipped into it ---------------------------------------------

// Before: the dipping test asked only whether the cup's sphere reached below the tank's
// surface (and whether the cup stood under the tank's opening), so a cup far below a tank
// scooped it empty through the tank's bottom, with nothing falling.
TYPED_TEST(Defect, CupBelowATankStaysEmpty) {
  using R = TypeParam;
  struct Case {
    double tank_y, cup_y, dx, tank_ml;
  } const cases[] = {
      {50, 3.2, 0, 3000},   // the example: a 30x10x30 tank at y = 50, a cup under it
      {20, 3.2, 4, 8000},   // closer, off-centre, fuller
      {12, 3.2, -6, 500},   // the tank's bottom 3.5 cm above the cup's rim
      {9.5, 3.2, 2, 9000},  // the tank's outer bottom just above the cup's rim
  };
  for (const Case& k : cases) {
    const SceneDesc d =
        ParseOk(Fmt("[scene]\nstep_hz = 60\n[container tank]\nshape = box\nsize = 30 10 30\n"
                    "wall = 0.5\nposition = 0 %g 0\nvolume = %g\n",
                    k.tank_y, k.tank_ml) +
                Fmt("[container cup]\nshape = cylinder\nradius = 3\nheight = 6\nwall = 0.2\n"
                    "position = %g %g 0\nmovable = yes\n",
                    k.dx, k.cup_y));
    World<R>& w = Make<R>(d);
    Run(w, 120);
    EXPECT_EQ(w.container(1).volume_ul, 0) << "tank at y = " << k.tank_y;
    EXPECT_EQ(w.container(1).dipped_into, kNotDipped) << "tank at y = " << k.tank_y;
    EXPECT_EQ(w.container(0).volume_ul, static_cast<int64_t>(k.tank_ml * 1000));
  }
}

// The same cup inside the tank still dips and scoops (the rule above must not stop that).
TYPED_TEST(Defect, CupInsideATankStillScoops) {
  using R = TypeParam;
  const SceneDesc d = ParseOk(
      "[scene]\nstep_hz = 60\n[container tank]\nshape = box\nsize = 30 10 30\nwall = 0.5\n"
      "position = 0 5.5 0\nvolume = 8000\n"
      "[container cup]\nshape = cylinder\nradius = 3\nheight = 6\nwall = 0.2\n"
      "position = 4 4.2 0\nmovable = yes\n");
  World<R>& w = Make<R>(d);
  Run(w, 240);
  EXPECT_EQ(w.container(1).dipped_into, 0);
  EXPECT_GT(w.container(1).volume_ul, 100000);  // its rim 1.4 cm under the surface
}

// ---- Scooping from deep under a surface ----------------------------------------------------

// Before: Torricelli's speed was sqrt(2 g h), and in Q16.16 the product 2 g h wraps from
// h = 16.7 cm: an empty cup 20 cm under the surface of a 20 L tank got 30 µL in fixed point
// and 170 mL in double. Fixed and double must scoop the same, within 1 %, at any depth.
template <class R>
int64_t ScoopedAfter(double rim_depth_cm, int steps) {
  // A 20 L tank (25 x 45 x 20, level at 40 cm above its inner bottom, y = 40.5) and an
  // empty cup (rim at C.y + 3) held with its rim `rim_depth_cm` under the surface.
  const double cup_y = 40.5 - rim_depth_cm - 3;
  const SceneDesc d = ParseOk(
      "[scene]\nstep_hz = 60\n[container tank]\nshape = box\nsize = 25 45 20\nwall = 0.5\n"
      "position = 0 23 0\nvolume = 20000\n" +
      Fmt("[container cup]\nshape = cylinder\nradius = 3\nheight = 6\nwall = 0.2\n"
          "position = 0 %g 0\nmovable = yes\n",
          cup_y));
  World<R>& w = Make<R>(d);
  Run(w, steps);
  return w.container(1).volume_ul;
}

TEST(DefectScoop, FixedAndDoubleScoopTheSameAtAnyDepth) {
  for (double depth : {0.5, 2.0, 10.0, 16.0, 17.5, 20.0, 25.0, 30.0, 34.0}) {
    // Two steps: the cup (170 mL) is still far from full at every depth.
    const double fixed = static_cast<double>(ScoopedAfter<Fixed>(depth, 2));
    const double dbl = static_cast<double>(ScoopedAfter<double>(depth, 2));
    ASSERT_GT(dbl, 1000) << "depth " << depth;
    ASSERT_LT(dbl, 150000) << "depth " << depth << ": full already, nothing compared";
    EXPECT_NEAR(fixed / dbl, 1.0, 0.01)
        << "depth " << depth << " cm: fixed " << fixed << " uL, double " << dbl << " uL";
  }
}

// ---- A fast stream does not pass through a shallow tray ----------------------------------

// Before: a corner was tested where it was at the end of a step (inside and below the
// surface), or for leaving through a wall; one that went from above the rim to below the
// bottom within one step was never tested, so a 50 mL/s tap 70 cm above a 60 x 3 x 60 tray
// put everything on the ground (from 30, 50, 100 or 150 cm it landed in the tray). The
// swept rule: a corner that crossed the rim's plane inside the opening went in.
TYPED_TEST(Defect, NoStreamFromAnyHeightPassesThroughATray) {
  using R = TypeParam;
  int cases = 0;
  for (int hz : {30, 60, 240}) {
    for (double depth : {1.0, 3.0, 6.0}) {
      for (double height : {12.0, 30.0, 70.0, 133.0, 300.0, 700.0, 1500.0}) {
        const SceneDesc d =
            ParseOk(Fmt("[scene]\nstep_hz = %g\nduration = 30\n[container tray]\nshape = box\n"
                        "size = 60 %g 60\nwall = 0.5\nposition = 7 %g -3\n",
                        hz, depth, depth / 2 + 0.5) +
                    Fmt("[source tap]\nposition = 0 %g 0\nrate = 50\nopen = 0-1\n", height));
        World<R>& w = Make<R>(d);
        // Long enough for the last of it to fall 1500 cm (1.75 s), at every rate.
        Run(w, hz * 4);
        const VolumeLedger l = w.Ledger();
        EXPECT_EQ(l.falling_ul, 0);
        // A splash may throw a few droplets over the rim of a shallow tray; the stream
        // itself must land in it.
        EXPECT_GE(w.container(0).volume_ul, 49000)
            << hz << " Hz, tray " << depth << " cm deep, tap " << height << " cm above";
        ++cases;
      }
    }
  }
  EXPECT_EQ(cases, 63);
}

// The same for other trays: a round dish, a tray tilted by 10 degrees, a wide shallow bowl.
TYPED_TEST(Defect, NoStreamPassesThroughADishATiltedTrayOrABowl) {
  using R = TypeParam;
  const char* trays[] = {
      "shape = cylinder\nradius = 25\nheight = 2\nwall = 0.4\nposition = 2 1.4 1\n",
      "shape = box\nsize = 60 3 60\nwall = 0.5\nposition = 0 6 0\ntilt = 10 0\n",
      ("shape = frustum\nradius_bottom = 10\nradius_top = 30\nheight = 4\nwall = 0.4\n"
       "position = -1 2.4 0\n"),
  };
  for (const char* tray : trays) {
    for (double height : {40.0, 90.0, 250.0, 1000.0}) {
      const SceneDesc d =
          ParseOk(std::string("[scene]\nstep_hz = 60\n[container tray]\n") + tray +
                  Fmt("[source tap]\nposition = 0 %g 0\nrate = 50\nopen = 0-1\n", height));
      World<R>& w = Make<R>(d);
      Run(w, 60 * 4);
      EXPECT_EQ(w.Ledger().falling_ul, 0);
      EXPECT_GE(w.container(0).volume_ul, 49000) << tray << "tap " << height << " cm above";
    }
  }
}

// ---- Runaway liquid is spilled, the same in every scalar type --------------------------

// Before: liquid that flew away from everything was never counted. In Q16.16 its position
// wrapped round the world (a stream shot towards +x arrived in a tank at -x); in float and
// double it stayed "falling" for ever. Now the world has bounds (the scene's box plus a
// margin), and liquid leaving them is spilled on the ground.
TYPED_TEST(Defect, RunawayLiquidIsSpilledInEveryScalarType) {
  using R = TypeParam;
  struct Case {
    const char* velocity;
    const char* gravity;
  } const cases[] = {
      {"9000 0 0", "0 0 0"},     // the example: shot towards +x, a tank waiting at -x
      {"-9000 0 0", "0 0 0"},    // towards -x, over the tank
      {"0 0 9000", "0 0 0"},     // towards +z
      {"0 0 -700", "0 0 0"},     // slowly towards -z
      {"0 9000 0", "0 -980 0"},  // straight up, faster than fixed point could hold its rise
      {"300 50 0", "0 980 0"},   // gravity upwards: it falls into the sky
      {"0 0 0", "5 0 -3"},       // a sideways gravity, from rest
  };
  for (const Case& k : cases) {
    const SceneDesc d = ParseOk(
        std::string("[scene]\nstep_hz = 60\ngravity = ") + k.gravity +
        "\nground_y = -1000\n"
        "[container tank]\nshape = box\nsize = 30 10 30\nwall = 0.5\nposition = -3000 5.5 0\n"
        "[source tap]\nposition = 0 20 0\nrate = 30\nopen = 0-1\nvelocity = " +
        k.velocity + "\n");
    World<R>& w = Make<R>(d);
    Run(w, 60 * 120);  // two minutes: at 7 m/s it is 840 m away
    const VolumeLedger l = w.Ledger();
    EXPECT_EQ(l.falling_ul, 0) << k.velocity << " / " << k.gravity;
    EXPECT_EQ(l.ground_ul, 30000) << k.velocity << " / " << k.gravity;
    EXPECT_EQ(w.container(0).volume_ul, 0) << k.velocity << " / " << k.gravity;
  }
}

// Bounds come from the scene, the same integers for every scalar type, and hold what the
// scene holds: liquid inside them is not spilled.
TYPED_TEST(Defect, BoundsHoldTheScene) {
  using R = TypeParam;
  const SceneDesc d = ParseOk(
      "[scene]\nstep_hz = 60\n[container far]\nshape = cylinder\nradius = 4\nheight = 10\n"
      "position = 9000 5 -9000\n[source tap]\nposition = -9000 8000 9000\nrate = 1\n");
  World<R>& w = Make<R>(d);
  const Vec3<R> lo = w.bounds_min(), hi = w.bounds_max();
  EXPECT_LE(ToDouble(lo.x), -9000.0);
  EXPECT_GE(ToDouble(hi.x), 9004.0);
  EXPECT_GE(ToDouble(hi.y), 8000.0);
  EXPECT_LE(ToDouble(lo.y), 0.0);
  EXPECT_LE(ToDouble(lo.z), -9004.0);
  EXPECT_GE(ToDouble(hi.z), 9000.0);
  // Fixed point must never wrap before a particle is found outside: within +-16000 cm.
  for (double v : {ToDouble(lo.x), ToDouble(lo.y), ToDouble(lo.z), ToDouble(hi.x), ToDouble(hi.y),
                   ToDouble(hi.z)}) {
    EXPECT_LE(std::fabs(v), 16000.0);
  }
}

// ---- Tube radii of very large particles -------------------------------------------------

// Before: in Q16.16, 3 V / pi wrapped for a particle over about 10.9 L, so the envelope of a
// large pour enclosed nothing. Now every scalar type gives the same radius at every volume,
// and the radius scales as it must: a piece s times as long holding s^3 times the volume is
// s times as wide.
TEST(DefectTubeRadius, LargeParticlesInEveryScalarType) {
  const double one_litre_r[2] = {Envelope_TubeRadius<double>(1000000, 0.0, 2, 0.0, 0.02),
                                 Envelope_TubeRadius<double>(1000000, 3.0, 1, 0.0, 0.02)};
  for (int32_t litres : {1, 3, 5, 10, 11, 20, 32, 100, 1000, 2000}) {
    const int32_t ul = litres * 1000000;
    const double s = std::cbrt(static_cast<double>(litres));
    for (int shape = 0; shape < 2; ++shape) {
      const double length = shape == 0 ? 0.0 : 3.0 * s;
      const int caps = shape == 0 ? 2 : 1;
      const double d = Envelope_TubeRadius<double>(ul, length, caps, 0.0, 0.02);
      const double f = ToDouble(
          Envelope_TubeRadius<Fixed>(ul, Lit<Fixed>(length), caps, Fixed(), Lit<Fixed>(0.02)));
      const double fl =
          Envelope_TubeRadius<float>(ul, static_cast<float>(length), caps, 0.0f, 0.02f);
      EXPECT_NEAR(d / s, one_litre_r[shape], 1e-3 * one_litre_r[shape])
          << litres << " L, shape " << shape;
      EXPECT_NEAR(f / d, 1.0, 0.005) << litres << " L, shape " << shape;
      EXPECT_NEAR(fl / d, 1.0, 1e-5) << litres << " L, shape " << shape;
    }
  }
}

// ---- Very fast container motion ---------------------------------------------------------

// Before: a partly filled container moved 168 cm in 1/240 s while tilting wrapped the rim
// velocity in Q16.16 (40320 cm/s and more). Speeds are now limited to kMaxSpeedCmS in
// every scalar type, so the liquid it throws goes the same way in all three.
template <class R>
void FastTrack(int64_t out[3], double max_speed[1]) {
  const SceneDesc d = ParseOk(
      "[scene]\nstep_hz = 240\n[container cup]\nshape = cylinder\nradius = 4\nheight = 10\n"
      "wall = 0.3\nposition = 0 20 0\nvolume = 300\nmovable = yes\n"
      "[track cup]\n0 0 20 0 0 0 0\n0.004166 168 20 0 60 0 0\n0.008333 336 20 0 120 0 0\n"
      "0.1 336 20 0 0 0 0\n"
      "[container catch]\nshape = box\nsize = 100 5 50\nwall = 0.5\nposition = 320 3 0\n");
  World<R>& w = Make<R>(d);
  max_speed[0] = 0;
  for (int step = 0; step < 240 * 10; ++step) {
    Run(w, 1);
    for (uint16_t s = 1; s <= w.particles().capacity(); ++s) {
      if (!w.particles().AliveAt(s)) continue;
      const KeyParticle<R>& p = w.particles().At(s);
      for (R c : {p.position.x - p.previous.x, p.position.y - p.previous.y,
                  p.position.z - p.previous.z}) {
        max_speed[0] = std::fmax(max_speed[0], std::fabs(ToDouble(c)) * 240);
      }
    }
  }
  EXPECT_EQ(w.Ledger().falling_ul, 0);
  out[0] = w.container(0).volume_ul;
  out[1] = w.container(1).volume_ul;
  out[2] = w.Ledger().ground_ul;
}

TEST(DefectFastTrack, LiquidThrownTheSameWayInFixedAndDouble) {
  int64_t f[3], d[3];
  double fs[1], ds[1];
  FastTrack<Fixed>(f, fs);
  FastTrack<double>(d, ds);
  // The speed limit holds (a step's gravity on top of it at most).
  EXPECT_LE(fs[0], kMaxSpeedCmS + 10);
  EXPECT_LE(ds[0], kMaxSpeedCmS + 10);
  EXPECT_GT(d[1], 10000) << "what pours once it stops lands in the catch";
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(static_cast<double>(f[k]), static_cast<double>(d[k]), 3000.0)
        << "place " << k << ": fixed " << f[k] << " uL, double " << d[k] << " uL";
  }
}

// ---- Containers up to 2000 L ------------------------------------------------------------

// Before: a container over 30 L was refused (Q16.16 kept its volumes in mL, below 32768), so
// a 40 x 30 x 30 cm lab tank (36 L) could not be had. Now a container above 30 L measures
// itself in a coarser unit (2^scale cm), and a bath or a water tank works in every type.
ContainerDesc BigDesc(Shape shape, double a, double b, double c) {
  const std::string dims =
      shape == Shape::kBox        ? Fmt("shape = box\nsize = %g %g %g\n", a, b, c)
      : shape == Shape::kCylinder ? Fmt("shape = cylinder\nradius = %g\nheight = %g\n", a, b)
      : shape == Shape::kFrustum
          ? Fmt("shape = frustum\nradius_bottom = %g\nradius_top = %g\nheight = %g\n", a, b, c)
          : Fmt("shape = profile\nprofile = 0 %g, %g %g, %g %g\n", a, b / 2, a * 1.2, b, a * 0.8);
  const SceneDesc d = ParseOk("[container big]\n" + dims + "wall = 1\nposition = 0 60 0\n");
  return d.containers[0];
}

template <class R>
class BigContainer : public ::testing::Test {};
TYPED_TEST_SUITE(BigContainer, Reals, RealNames);

TYPED_TEST(BigContainer, UprightLevelIsExact) {
  using R = TypeParam;
  struct Case {
    Shape shape;
    double a, b, c, area;  // cm; the cross-section's area, cm^2
  } const cases[] = {
      {Shape::kBox, 100, 90, 100, 100.0 * 100.0},                 // 900 L
      {Shape::kBox, 40, 30, 30, 40.0 * 30.0},                     // the 36 L lab tank
      {Shape::kBox, 200, 50, 199, 200.0 * 199.0},                 // 1990 L, a flat tank
      {Shape::kCylinder, 55, 95, 0, 3.14159265358979 * 55 * 55},  // 903 L
      {Shape::kCylinder, 20, 60, 0, 3.14159265358979 * 20 * 20},  // 75 L
  };
  for (const Case& k : cases) {
    const ContainerShape<R> g = ContainerShape_FromDesc<R>(BigDesc(k.shape, k.a, k.b, k.c));
    const double height = k.shape == Shape::kBox ? k.b : k.b;
    const double capacity_ul = k.area * height * 1000.0;
    EXPECT_GT(g.scale, 0) << "a container over 30 L has a coarser unit";
    const Vec3<R> up{R(), FromInt<R>(1), R()};
    for (double f : {0.001, 0.1, 0.25, 0.5, 0.77, 0.999}) {
      const int64_t ul = static_cast<int64_t>(capacity_ul * f);
      const double want = static_cast<double>(ul) / 1000.0 / k.area - height / 2;  // cm above C
      const double got =
          ToDouble(Container_ToCm(g, Container_Level(g, up, Container_FromMicrolitres(g, ul))));
      // Q16.16 resolves a 4 cm unit to 0.6 um; its level tolerance is 4 LSB of the unit.
      EXPECT_NEAR(got, want, 2e-3)
          << "shape " << static_cast<int>(k.shape) << " " << k.a << " fill " << f;
    }
    const int64_t full = Container_ToMicrolitres(g, Container_MaxVolume(g, up));
    EXPECT_NEAR(static_cast<double>(full), capacity_ul, capacity_ul * 1e-5);
  }
}

TYPED_TEST(BigContainer, TiltedLevelMatchesDouble) {
  using R = TypeParam;
  for (Shape shape : {Shape::kBox, Shape::kCylinder, Shape::kFrustum, Shape::kProfile}) {
    const ContainerDesc desc = BigDesc(shape, 60, 80, 70);
    const ContainerShape<R> g = ContainerShape_FromDesc<R>(desc);
    const ContainerShape<double> gd = ContainerShape_FromDesc<double>(desc);
    for (int deg : {5, 30, 60, 89, 120}) {
      const Angle t = Angle_FromDegreesE6(int64_t{deg} * 1000000);
      const Vec3<R> u = Container_Up(Mat3_FromTilt<R>(t, Angle{0x12345678u}, Angle{0}));
      const Vec3<double> ud = Container_Up(Mat3_FromTilt<double>(t, Angle{0x12345678u}, Angle{0}));
      const int64_t vm = Container_ToMicrolitres(gd, Container_MaxVolume(gd, ud));
      for (double f : {0.05, 0.5, 0.95}) {
        const int64_t ul = static_cast<int64_t>(static_cast<double>(vm) * f);
        const double want =
            Container_ToCm(gd, Container_Level(gd, ud, Container_FromMicrolitres(gd, ul)));
        const double got =
            ToDouble(Container_ToCm(g, Container_Level(g, u, Container_FromMicrolitres(g, ul))));
        EXPECT_NEAR(got, want, 0.01)
            << "shape " << static_cast<int>(shape) << " tilt " << deg << " fill " << f;
      }
    }
  }
}

// A 900 L tank in a world: filled from a tap, a cup dipped into it scoops, the ledger holds,
// and the report's level is the exact one.
TYPED_TEST(BigContainer, NineHundredLitreTankInAWorld) {
  using R = TypeParam;
  const SceneDesc d = ParseOk(
      "[scene]\nstep_hz = 60\n[container tank]\nshape = box\nsize = 100 90 100\nwall = 1\n"
      "position = 0 46 0\nvolume = 450000\n"
      "[container cup]\nshape = cylinder\nradius = 4\nheight = 10\nwall = 0.3\n"
      "position = 20 40 0\nmovable = yes\n"
      "[source tap]\nposition = -20 150 0\nrate = 500\nopen = 0-2\n");
  World<R>& w = Make<R>(d);
  // Upright, 450 L in 100 x 100 cm: 45 cm above the inner bottom, C at 45: level 0, plus
  // what the cup standing in it displaces.
  const double displaced = static_cast<double>(w.container(0).displaced_ul);
  EXPECT_GT(displaced, 500000);  // the cup's outer volume, about 600 mL
  EXPECT_NEAR(ToDouble(w.container(0).level), displaced / 1000.0 / 10000.0, 2e-3);
  EXPECT_EQ(w.container(0).max_volume_ul, 900000000);
  Run(w, 60 * 6);
  const VolumeLedger l = w.Ledger();
  EXPECT_EQ(l.falling_ul, 0);
  EXPECT_EQ(l.ground_ul, 0);
  EXPECT_EQ(w.container(1).dipped_into, 0);
  EXPECT_GT(w.container(1).volume_ul, 400000) << "the cup, 5 cm under the surface, scoops";
  const double in_tank =
      static_cast<double>(w.container(0).volume_ul + w.container(0).displaced_ul);
  EXPECT_NEAR(ToDouble(w.container(0).level), in_tank / 1000.0 / 10000.0 - 45.0, 2e-3);
}

// ---- No container is over-full when a step ends -----------------------------------------

// Before: a container that started over-full (tilted or upside down at t = 0) was reported
// full at step 0, its excess still inside; and a stream landing in a full container left it
// over its V_m until the next step poured the excess. Now Init pours a start's excess, and
// the overflow phase runs after conversion, so no step ends with V + U > V_m (while the
// pools have room).
TYPED_TEST(Defect, OverfullAtTheStartIsSettledBeforeTheFirstReport) {
  using R = TypeParam;
  for (double theta : {60.0, 90.0, 135.0, 180.0}) {
    for (const char* shape :
         {"shape = cylinder\nradius = 4\nheight = 10\n", "shape = box\nsize = 8 10 6\n",
          "shape = profile\nprofile = 0 1, 5 6, 10 1\n"}) {
      const SceneDesc d =
          ParseOk(std::string("[scene]\nstep_hz = 60\n[container c]\n") + shape +
                  Fmt("wall = 0.3\nposition = 0 30 0\nvolume = 300\ntilt = %g 0\n", theta));
      World<R>& w = Make<R>(d);
      const ContainerState<R>& c = w.container(0);
      EXPECT_LE(c.volume_ul + c.displaced_ul, c.max_volume_ul) << shape << theta;
      EXPECT_EQ(w.Ledger().error_ul, 0);
      EXPECT_EQ(c.volume_ul + w.Ledger().falling_ul, 300000) << shape << theta;
      if (c.max_volume_ul < 300000) {
        EXPECT_GT(w.Ledger().falling_ul, 0) << "the excess is falling at step 0";
      }
    }
  }
}

TYPED_TEST(Defect, NoStepEndsWithAContainerOverfull) {
  using R = TypeParam;
  for (double rate : {5.0, 60.0, 400.0}) {
    const SceneDesc d = ParseOk(
        Fmt("[scene]\nstep_hz = 60\n[container cup]\nshape = cylinder\nradius = 3\nheight = 6\n"
            "wall = 0.2\nposition = 0 6.2 0\nvolume = 160\n[container tilted]\nshape = box\n"
            "size = 10 6 10\nwall = 0.5\nposition = 30 8 0\nvolume = 300\ntilt = 20 0\n"
            "[source a]\nposition = 0 30 0\nrate = %g\nopen = 0-4\n"
            "[source b]\nposition = 30 40 0\nrate = %g\nopen = 0-4\n",
            rate, rate));
    World<R>& w = Make<R>(d);
    for (int step = 0; step < 300; ++step) {
      Run(w, 1);
      for (int i = 0; i < w.container_count(); ++i) {
        const ContainerState<R>& c = w.container(i);
        ASSERT_LE(c.volume_ul + c.displaced_ul, c.max_volume_ul)
            << c.name << " at step " << w.steps() << ", tap at " << rate << " mL/s";
      }
    }
    EXPECT_EQ(w.degrade().particle_pool_full + w.degrade().segment_pool_full, 0u);
  }
}

// ---- Found in review: input, strong gravity, huge outflow, very long pieces -------------

// The bounds hold anywhere input can carry a movable container: a cup and a glass carried
// together 15 m away still pour into each other (before: the bounds came from the scene
// file only, and all of it counted as spilled past 10 m).
TYPED_TEST(Defect, BoundsFollowWhereInputCanCarryAContainer) {
  using R = TypeParam;
  const SceneDesc d = ParseOk(
      "[scene]\n[container cup]\nshape = cylinder\nradius = 4\nheight = 10\nwall = 0.3\n"
      "position = 0 10 0\nvolume = 400\nmovable = yes\n"
      "[container glass]\nshape = cylinder\nradius = 6\nheight = 12\nwall = 0.3\n"
      "position = 0 6.3 0\nmovable = yes\n");
  for (double x : {0.0, 1500.0, -9000.0}) {
    World<R>& w = Make<R>(d);
    for (int s = 0; s < 180; ++s) {
      if (s == 0) {
        w.SetContainerPose(1, Vec3<R>{Lit<R>(x), FromInt<R>(7), R()}, Angle{0}, Angle{0}, Angle{0});
      }
      const int64_t deg = s < 5 ? 0 : std::min<int64_t>((s - 5) * 3000000, 100000000);
      w.SetContainerPose(0, Vec3<R>{Lit<R>(x + 8), FromInt<R>(24), R()}, Angle_FromDegreesE6(deg),
                         Angle{0}, Angle{0});
      Run(w, 1);
    }
    EXPECT_EQ(w.Ledger().ground_ul, 0) << "x = " << x;
    EXPECT_EQ(w.container(1).volume_ul, 400000) << "x = " << x;
  }
}

// Strong gravity: 2 g does not fit Q16.16 above 16384 cm/s^2. Torricelli's speed and the
// splashes now use sqrt(2 g) computed once from the scene's number, so fixed and double
// scoop the same under any gravity the reader takes.
TEST(DefectScoop, StrongGravityScoopsTheSameInFixedAndDouble) {
  for (int g : {980, 5000, 16384, 20000, 60000, 100000}) {
    const std::string text =
        Fmt("[scene]\ngravity = 0 %g 0\n[container tank]\nshape = box\nsize = 25 45 20\n"
            "wall = 0.5\nposition = 0 23 0\nvolume = 20000\n[container cup]\nshape = cylinder\n"
            "radius = 3\nheight = 6\nwall = 0.2\nposition = 0 27.5 0\nmovable = yes\n",
            -g);
    const SceneDesc d = ParseOk(text);
    // One world at a time: they share the test's buffer.
    World<Fixed>& f = Make<Fixed>(d);
    test_defects::Run(f, 1);
    const double fv = static_cast<double>(f.container(1).volume_ul);
    World<double>& e = Make<double>(d);
    test_defects::Run(e, 1);
    const double dv = static_cast<double>(e.container(1).volume_ul);
    ASSERT_GT(dv, 1000) << g;
    EXPECT_NEAR(fv / dv, 1.0, 0.01) << "gravity " << g << ": fixed " << fv << " double " << dv;
  }
}

// Liquid in flight is held to the speed limit too (its terminal velocity), so a sideways
// gravity of 60000 cm/s^2 cannot make a landing speed Q16.16 cannot hold.
TYPED_TEST(Defect, LiquidInFlightKeepsTheSpeedLimit) {
  using R = TypeParam;
  const SceneDesc d = ParseOk(
      "[scene]\ngravity = 60000 -980 0\nfeatures = splash\n[container tray]\nshape = box\n"
      "size = 40 5 40\nwall = 0.5\nposition = 2000 3 0\n[source tap]\n"
      "position = -10000 200 0\nrate = 200\nopen = 0-0.2\n");
  World<R>& w = Make<R>(d);
  for (int step = 0; step < 240; ++step) {
    Run(w, 1);
    for (const Pool<KeyParticle<R>>* pool : {&w.particles(), &w.droplets()}) {
      for (uint16_t s = 1; s <= pool->capacity(); ++s) {
        if (!pool->AliveAt(s)) continue;
        const KeyParticle<R>& p = pool->At(s);
        for (R c : {p.position.x - p.previous.x, p.position.y - p.previous.y,
                    p.position.z - p.previous.z}) {
          ASSERT_LE(std::fabs(ToDouble(c)) * w.step_hz(), kMaxSpeedCmS * 1.001);
        }
      }
    }
  }
  EXPECT_EQ(w.Ledger().falling_ul, 0);
}

// No key particle holds more than kMaxParticleUl (its int32 volume): a 2000 L tank turned
// upside down at the start pours in pieces of at most 1000 L.
TYPED_TEST(Defect, NoParticleHoldsMoreThanItsLimit) {
  using R = TypeParam;
  const SceneDesc d = ParseOk(
      "[scene]\n[container bath]\nshape = box\nsize = 200 50 200\nwall = 1\n"
      "position = 0 200 0\nvolume = 2000000\ntilt = 180 0\n");
  World<R>& w = Make<R>(d);
  for (int step = 0; step < 300; ++step) {
    for (uint16_t s = 1; s <= w.particles().capacity(); ++s) {
      if (w.particles().AliveAt(s)) {
        ASSERT_LE(w.particles().At(s).volume_ul, kMaxParticleUl);
      }
    }
    Run(w, 1);
  }
  EXPECT_EQ(w.Ledger().falling_ul, 0);
  EXPECT_EQ(w.Ledger().ground_ul, INT64_C(2000000000));
}

// A piece of stream over 100 m long: in Q16.16, pi x length wrapped past 10430 cm.
TEST(DefectTubeRadius, VeryLongPiecesDoNotWrap) {
  for (double length : {100.0, 10000.0, 20000.0, 32000.0}) {
    const double d = Envelope_TubeRadius<double>(2000, length, 0, 0.0, 0.02);
    const double f = ToDouble(
        Envelope_TubeRadius<Fixed>(2000, Lit<Fixed>(length), 0, Fixed(), Lit<Fixed>(0.02)));
    EXPECT_NEAR(f, d, 1e-3 + 0.01 * d) << length;
    EXPECT_GE(f, 0.02);
  }
}

}  // namespace
}  // namespace test_defects
}  // namespace shizuku
