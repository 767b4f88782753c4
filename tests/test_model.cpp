// The liquid model's rules, each with numbers (MODEL.md §4, §6-8; docs/model.md): sources,
// ballistics, key-particle creation, segments, splitting, conversion, spilling, dipping,
// scooping, the envelope mesh, and volume conservation at every step.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "real_names.h"
#include "shizuku/envelope.h"
#include "shizuku/scene.h"
#include "shizuku/world.h"

namespace shizuku {
namespace test_model {
namespace {

alignas(16) unsigned char g_buffer[1 << 18];

const SceneDesc& Parse(const char* text) {
  static SceneDesc desc;
  SceneStatus status{};
  EXPECT_TRUE(Scene_Parse(text, strlen(text), "model.scene", &desc, &status)) << status.message;
  return desc;
}

const SceneDesc& Builtin(const char* name) {
  static SceneDesc desc;
  SceneStatus status{};
  EXPECT_TRUE(Scene_LoadBuiltin(name, &desc, &status)) << status.message;
  return desc;
}

template <class R>
World<R>& Make(const SceneDesc& desc) {
  static World<R> w;
  EXPECT_EQ(w.Init(desc, g_buffer, sizeof g_buffer), WorldError::kOk);
  return w;
}

// Steps once and checks the ledger (every test steps through this).
template <class R>
void StepChecked(World<R>& w) {
  w.Step();
  const VolumeLedger l = w.Ledger();
  ASSERT_EQ(l.error_ul, 0) << "step " << w.steps();
  ASSERT_GE(l.falling_ul, 0);
}

template <class R>
class Model : public ::testing::Test {};
using Reals = ::testing::Types<Fixed, float, double>;
TYPED_TEST_SUITE(Model, Reals, RealNames);

// ---- sources and ballistics --------------------------------------------------------------

TYPED_TEST(Model, TapEmitsExactlyRateTimesOpenTime) {
  using R = TypeParam;
  // 7 mL/s at 60 Hz is 116.67 µL a step: the remainder is carried, nothing is rounded away.
  const SceneDesc& d = Parse(
      "[scene]\nstep_hz = 60\n[source tap]\nposition = 0 10 0\nrate = 7\nopen = 0-1.5 2-2.25\n");
  World<R>& w = Make<R>(d);
  for (int i = 0; i < 240; ++i) StepChecked(w);
  EXPECT_EQ(w.emitted_ul(), 7000 * 175 / 100);  // 1.75 s open
  EXPECT_EQ(w.ground_ul() + w.Ledger().falling_ul, w.emitted_ul());
}

TYPED_TEST(Model, FirstLiquidLandsAfterTheFreeFallTime) {
  using R = TypeParam;
  for (int hz : {30, 60, 240}) {
    for (int h : {5, 20, 80}) {
      char text[256];
      snprintf(text, sizeof text,
               "[scene]\nstep_hz = %d\n[source tap]\nposition = 0 %d 0\nrate = 50\nopen = 0-0.5\n",
               hz, h);
      World<R>& w = Make<R>(Parse(text));
      int landed_step = 0;
      for (int i = 0; i < 4 * hz && landed_step == 0; ++i) {
        StepChecked(w);
        if (w.ground_ul() > 0) landed_step = static_cast<int>(w.steps());
      }
      // The first particle leaves F at the end of step 1 at rest; Verlet is exact for
      // constant gravity, so it is below the table for the first time at the first step
      // n with (n - 1) dt >= sqrt(2 h / g).
      const double fall = std::sqrt(2.0 * h / 980.665);
      const int expected = static_cast<int>(std::ceil(fall * hz - 1e-9)) + 1;
      EXPECT_EQ(landed_step, expected) << "h " << h << " hz " << hz;
    }
  }
}

TYPED_TEST(Model, HorizontalStreamLandsWhereBallisticsSays) {
  using R = TypeParam;
  // Out of a spout at 20 cm moving at 50 cm/s along +x: lands at x = 50 sqrt(2 h / g).
  const SceneDesc& d = Parse(
      "[scene]\nstep_hz = 240\n[source tap]\nposition = 0 20 0\nrate = 10\nvelocity = 50 0 0\n"
      "open = 0-0.01\n");
  World<R>& w = Make<R>(d);
  double last_x = 0;
  for (int i = 0; i < 240 && w.ground_ul() == 0; ++i) {
    for (uint16_t s = 1; s <= w.particles().capacity(); ++s) {
      if (w.particles().AliveAt(s)) last_x = ToDouble(w.particles().At(s).position.x);
    }
    StepChecked(w);
  }
  const double x = 50.0 * std::sqrt(2.0 * 20 / 980.665);
  EXPECT_NEAR(last_x, x, 50.0 / 240 + 0.01);  // within one step's travel
}

// ---- creation, segments, splitting -------------------------------------------------------

TYPED_TEST(Model, NewestParticleTakesOutflowWithinDistanceD) {
  using R = TypeParam;
  // 60 mL/s at 60 Hz: 1000 µL a step. From rest a particle is 0.136 n^2 cm below F after n
  // steps, so it passes D = 1 cm at its 3rd step: particles are made at steps 1, 4, 7, 10.
  World<R>& w = Make<R>(Parse("[source tap]\nposition = 0 50 0\nrate = 60\nopen = 0-10\n"));
  for (int i = 0; i < 10; ++i) StepChecked(w);
  EXPECT_EQ(w.particles().count(), 4);
  EXPECT_EQ(w.segments().count(), 1);
  int32_t volumes[4] = {};
  int n = 0;
  const Segment<R>& seg = w.segments().At(1);
  for (uint16_t s = seg.front; s != 0 && n < 4; s = w.particles().At(s).newer) {
    volumes[n++] = w.particles().At(s).volume_ul;
  }
  EXPECT_EQ(n, 4);
  EXPECT_EQ(volumes[0], 3000);
  EXPECT_EQ(volumes[1], 3000);
  EXPECT_EQ(volumes[2], 3000);
  EXPECT_EQ(volumes[3], 1000);
  // Neighbours are at least D apart.
  for (uint16_t s = seg.front; w.particles().At(s).newer != 0; s = w.particles().At(s).newer) {
    const double gap = ToDouble(Length(w.particles().At(w.particles().At(s).newer).position -
                                       w.particles().At(s).position));
    EXPECT_GE(gap, 1.0 - 1e-4);
  }
}

TYPED_TEST(Model, PausingTheTapStartsANewSegment) {
  using R = TypeParam;
  World<R>& w =
      Make<R>(Parse("[source tap]\nposition = 0 80 0\nrate = 500\nopen = 0-0.2 0.3-0.5\n"));
  for (int i = 0; i < 30; ++i) StepChecked(w);  // 0.5 s: both pieces are in the air
  EXPECT_EQ(w.segments().count(), 2);
  EXPECT_EQ(w.segments().peak(), 2);
}

TYPED_TEST(Model, ThinTrickleBreaksUpSoonerThanAThickStream) {
  using R = TypeParam;
  // Each stream alone, 50 cm of fall: count the pieces while it runs.
  auto pieces = [](const char* rate) {
    char text[200];
    snprintf(text, sizeof text, "[source tap]\nposition = 0 50 0\nrate = %s\nopen = 0-3\n", rate);
    World<R>& w = Make<R>(Parse(text));
    int most = 0;
    for (int i = 0; i < 150; ++i) {
      StepChecked(w);
      if (w.segments().count() > most) most = w.segments().count();
    }
    return most;
  };
  const int thin = pieces("2"), medium = pieces("30"), thick = pieces("500");
  EXPECT_GE(thin, 3);
  EXPECT_EQ(thick, 1);  // a thick stream stays whole over 50 cm
  EXPECT_GE(thin, medium);
  EXPECT_GE(medium, thick);
}

TYPED_TEST(Model, ContainerMovedIntoARunningStreamCutsItInTwo) {
  using R = TypeParam;
  // The lab's catch: peak segments reach 2 when the beaker enters the stream.
  World<R>& w = Make<R>(Builtin("lab"));
  int most = 0;
  for (int i = 0; i < 150; ++i) {
    StepChecked(w);
    if (w.segments().count() > most) most = w.segments().count();
  }
  EXPECT_GE(most, 2);
}

// ---- conversion -------------------------------------------------------------------------

TYPED_TEST(Model, ParticleOnAContainersEdgeGivesItAOfACorners) {
  using R = TypeParam;
  // A stream falling exactly on the inner wall plane x = 5 of a box: corners at angles
  // 90..270 degrees (5 of 8, the wall plane counts as inside) land in the box, 3 beside it.
  const SceneDesc& d = Parse(
      "[container box]\nshape = box\nsize = 10 4 10\nwall = 0.5\nposition = 0 2.5 0\n"
      "[source tap]\nposition = 5 20 0\nrate = 60\nopen = 0-1\n");
  World<R>& w = Make<R>(d);
  for (int i = 0; i < 120; ++i) StepChecked(w);
  const int64_t in_box = w.container(0).volume_ul, beside = w.ground_ul();
  ASSERT_EQ(in_box + beside, 60000);
  EXPECT_NEAR(static_cast<double>(in_box) / 60000.0, 5.0 / 8.0, 0.001);
}

TYPED_TEST(Model, EveryMicrolitreOfAStreamEndsInTheCup) {
  using R = TypeParam;
  World<R>& w = Make<R>(Builtin("tap-cup"));
  for (int i = 0; i < 480; ++i) StepChecked(w);
  EXPECT_EQ(w.container(0).volume_ul, 150000);
  EXPECT_EQ(w.ground_ul(), 0);
  EXPECT_EQ(w.particles().count(), 0);
}

// ---- containers: outflow point, spilling, dipping, scooping ------------------------------

TYPED_TEST(Model, OutflowPointIsTheLowestRimPointInTheWorld) {
  using R = TypeParam;
  // Upright cylinder r 4, h 10 at C = (1, 6, 2) tipped 30 degrees towards -x: the rim's
  // lowest point is on the -x side.
  World<R>& w = Make<R>(Parse(
      "[container b]\nshape = cylinder\nradius = 4\nheight = 10\nposition = 1 6 2\ntilt = 30 0\n"));
  const double t = 30.0 * M_PI / 180.0;
  const double fx = 1 - 4 * std::cos(t) - 5 * std::sin(t),
               fy = 6 + 5 * std::cos(t) - 4 * std::sin(t);
  EXPECT_NEAR(ToDouble(w.container(0).outflow_world.x), fx, 2e-4);
  EXPECT_NEAR(ToDouble(w.container(0).outflow_world.y), fy, 2e-4);
  EXPECT_NEAR(ToDouble(w.container(0).outflow_world.z), 2.0, 2e-4);
}

TYPED_TEST(Model, TiltedContainerSpillsDownToItsMaximumVolume) {
  using R = TypeParam;
  World<R>& w = Make<R>(Builtin("spill-tilt"));
  bool spilled = false;
  for (int i = 0; i < 480; ++i) {
    StepChecked(w);
    const ContainerState<R>& c = w.container(0);
    ASSERT_LE(c.volume_ul, c.max_volume_ul) << "step " << i;
    if (c.volume_ul < 400000) {
      spilled = true;
      // Once spilling, what stays is exactly V_m at the present tilt.
      ASSERT_EQ(c.volume_ul, c.max_volume_ul) << "step " << i;
    }
  }
  EXPECT_TRUE(spilled);
  EXPECT_EQ(w.container(0).volume_ul, 0);  // 120 degrees: V_m = 0
  EXPECT_EQ(w.ground_ul(), 400000);
}

TYPED_TEST(Model, DippedContainerRaisesTheLevelByItsDisplacement) {
  using R = TypeParam;
  // A 30 x 20 box tank holding 6 L (surface 10 cm above its inner bottom at y = 0.5) and an
  // empty upright cup (outer radius 3.2, outer bottom 2 cm above the tank's bottom) whose
  // rim stays above water: the surface s solves A (s - 0.5) = V + pi R^2 (s - 2.5).
  const SceneDesc& d = Parse(
      "[container tank]\nshape = box\nsize = 30 15 20\nwall = 0.5\nposition = 0 8 0\n"
      "volume = 6000\n"
      "[container cup]\nshape = cylinder\nradius = 3\nheight = 12\nwall = 0.2\n"
      "position = 0 8.7 0\nmovable = yes\n"
      "[track cup]\n0 0 8.7 0 0 0 0\n");
  World<R>& w = Make<R>(d);
  StepChecked(w);
  const double area = 600, ring = M_PI * 3.2 * 3.2;
  const double s = (6000 + area * 0.5 - ring * 2.5) / (area - ring);
  const ContainerState<R>& tank = w.container(0);
  EXPECT_NEAR(ToDouble(tank.pose.position.y + tank.level), s, 0.01);
  EXPECT_NEAR(static_cast<double>(tank.displaced_ul), ring * (s - 2.5) * 1000, 200);
  EXPECT_EQ(w.container(1).volume_ul, 0);  // its rim (14.7) is above the water
  EXPECT_EQ(w.container(1).dipped_into, 0);
}

TYPED_TEST(Model, DisplacementCanMakeTheOtherContainerOverflow) {
  using R = TypeParam;
  // A brim-full small tank; lowering a closed-bottom cup into it pushes water over the rim.
  const SceneDesc& d = Parse(
      "[container tank]\nshape = box\nsize = 10 10 10\nwall = 0.5\nposition = 0 5.5 0\n"
      "volume = 999\n"
      "[container cup]\nshape = cylinder\nradius = 2\nheight = 14\nwall = 0.2\n"
      "position = 0 20 0\nmovable = yes\n"
      "[track cup]\n0 0 20 0 0 0 0\n1 0 9 0 0 0 0\n3 0 9 0 0 0 0\n");
  World<R>& w = Make<R>(d);
  for (int i = 0; i < 180; ++i) StepChecked(w);
  EXPECT_LT(w.container(0).volume_ul, 999000);
  EXPECT_EQ(w.container(1).volume_ul, 0);
  EXPECT_GT(w.ground_ul(), 0);
}

TYPED_TEST(Model, DunkedCupFillsToItsBrimAndCarriesItAway) {
  using R = TypeParam;
  World<R>& w = Make<R>(Builtin("dunk-scoop"));
  int64_t at_4s = 0;
  for (int i = 0; i < 480; ++i) {
    StepChecked(w);
    if (i == 240) at_4s = w.container(1).volume_ul;
  }
  const ContainerState<R>& cup = w.container(1);
  EXPECT_EQ(cup.volume_ul, cup.max_volume_ul);  // lifted out full to the brim
  EXPECT_NEAR(static_cast<double>(cup.volume_ul), M_PI * 9 * 6 * 1000, 1000);
  EXPECT_EQ(at_4s, cup.max_volume_ul);  // a fraction of a second after going under
  EXPECT_EQ(w.container(0).volume_ul + cup.volume_ul, 6000000);
  EXPECT_EQ(cup.dipped_into, kNotDipped);
}

// ---- envelope -----------------------------------------------------------------------------

TYPED_TEST(Model, EnvelopeMeshIsClosedAndHoldsAboutTheManagedVolume) {
  using R = TypeParam;
  World<R>& w = Make<R>(Parse("[source tap]\nposition = 0 60 0\nrate = 60\nopen = 0-5\n"));
  for (int i = 0; i < 12; ++i) StepChecked(w);  // a stream of several particles in the air
  ASSERT_GE(w.particles().count(), 3);
  static MeshVertex vertices[4096];
  static uint16_t indices[16384];
  MeshBuffer mesh{vertices, indices, 4096, 16384, 0, 0, 0, 0, 0};
  Envelope_BuildMesh(w, &mesh, false);  // the tube alone, not joined to a surface
  EXPECT_EQ(mesh.segments_drawn, 1u);
  EXPECT_EQ(mesh.segments_dropped, 0u);
  EXPECT_EQ(mesh.vertex_count, Envelope_SegmentVertices(w.particles().count(), 8));
  // Closed: every edge is used exactly twice, once in each direction.
  int unmatched = 0;
  for (uint32_t i = 0; i < mesh.index_count; i += 3) {
    for (int e = 0; e < 3; ++e) {
      const uint16_t a = indices[i + e], b = indices[i + (e + 1) % 3];
      int reverse = 0;
      for (uint32_t j = 0; j < mesh.index_count; j += 3) {
        for (int f = 0; f < 3; ++f) {
          if (indices[j + f] == b && indices[j + (f + 1) % 3] == a) ++reverse;
        }
      }
      if (reverse != 1) ++unmatched;
    }
  }
  EXPECT_EQ(unmatched, 0);
  const double managed = static_cast<double>(w.Ledger().falling_ul) / 1000.0;
  const double ratio = Mesh_EnclosedVolume(mesh) / managed;
  EXPECT_GT(ratio, 0.95) << "mesh " << Mesh_EnclosedVolume(mesh) << " managed " << managed;
  EXPECT_LT(ratio, 1.05);
}

TYPED_TEST(Model, EnvelopeRingsDoNotTwist) {
  using R = TypeParam;
  // A stream thrown sideways curves; consecutive rings' reference directions stay aligned.
  World<R>& w = Make<R>(
      Parse("[source tap]\nposition = 0 60 0\nrate = 200\nvelocity = 120 0 40\nopen = 0-5\n"));
  for (int i = 0; i < 20; ++i) StepChecked(w);
  int rings = 0;
  double worst = 1;
  for (uint16_t ss = 1; ss <= w.segments().capacity(); ++ss) {
    if (!w.segments().AliveAt(ss)) continue;
    Vec3<R> prev{};
    bool have = false;
    Envelope_ForEachRing(w, w.segments().At(ss), [&](const EnvelopeRing<R>& r) {
      EXPECT_NEAR(ToDouble(Dot(r.ref, r.normal)), 0.0, 1e-3);
      if (have) worst = std::min(worst, ToDouble(Dot(prev, r.ref)));
      prev = r.ref;
      have = true;
      ++rings;
    });
  }
  EXPECT_GE(rings, 4);
  EXPECT_GT(worst, 0.9);  // no ring turned by more than about 25 degrees against the last
}

// ---- conservation over long runs ------------------------------------------------------------

// SHIZUKU_LONG_RUN_SECONDS: an hour natively, 10 minutes under qemu and the sanitizers
// (tests/CMakeLists.txt).
TEST(ModelLong, LabOnLoopForTheLongRunKeepsEveryMicrolitre) {
  static World<Fixed> w;
  const SceneDesc& d = Builtin("lab");
  ASSERT_EQ(w.Init(d, g_buffer, sizeof g_buffer), WorldError::kOk);
  w.SetLoop(d.duration.e6);
  constexpr int64_t kSeconds = SHIZUKU_LONG_RUN_SECONDS;
  static_assert(kSeconds % 12 == 0, "whole loops of lab's 12 s");
  const int64_t steps = kSeconds * d.step_hz;
  for (int64_t i = 0; i < steps; ++i) {
    w.Step();
    const VolumeLedger l = w.Ledger();
    if (l.error_ul != 0) {
      FAIL() << "error " << l.error_ul << " at step " << i;
    }
  }
  const VolumeLedger l = w.Ledger();
  EXPECT_EQ(l.emitted_ul, 300000LL * (kSeconds / 12));  // loops of 300 mL
  EXPECT_EQ(l.error_ul, 0);
  EXPECT_GT(w.container(1).volume_ul, 0);  // the glass
  EXPECT_EQ(w.degrade().particle_pool_full, 0u);
}

}  // namespace
}  // namespace test_model
}  // namespace shizuku
