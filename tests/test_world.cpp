// The world: set-up from scenes, track motion, source schedules, accounting, state hash.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>

#include "real_names.h"
#include "shizuku/scene.h"
#include "shizuku/world.h"
#include "tests/test_files.h"

namespace shizuku {
namespace test_world {
namespace {

alignas(16) unsigned char g_buffer[1 << 18];

SceneDesc Parse(const char* text) {
  static SceneDesc desc;
  SceneStatus status{};
  EXPECT_TRUE(Scene_Parse(text, strlen(text), "test.scene", &desc, &status)) << status.message;
  return desc;
}

template <class R>
class WorldTest : public ::testing::Test {};
using Reals = ::testing::Types<Fixed, float, double>;
TYPED_TEST_SUITE(WorldTest, Reals, RealNames);

constexpr const char* kTrackScene = R"(
[scene]
step_hz = 60
[container cup]
shape = cylinder
radius = 3
height = 6
position = 0 3.2 0
movable = yes
[track cup]
0   0 5 0    0 0 0
2  20 5 -4  90 0 0
5  20 5 -4 360 30 0
[source tap]
position = 0 30 0
rate = 10
open = 0.5-1 2-2.5
)";

TYPED_TEST(WorldTest, TrackIsInterpolatedExactlyWithVelocityFromTheTrack) {
  using R = TypeParam;
  const SceneDesc desc = Parse(kTrackScene);
  static World<R> w;
  ASSERT_EQ(w.Init(desc, g_buffer, sizeof g_buffer), WorldError::kOk);
  const ContainerState<R>* c = &w.container(0);
  EXPECT_DOUBLE_EQ(ToDouble(c->pose.position.x), 0.0);
  for (int i = 0; i < 60; ++i) w.Step();  // t = 1 s: halfway through the first leg
  c = &w.container(0);
  EXPECT_NEAR(ToDouble(c->pose.position.x), 10.0, 1e-6);
  EXPECT_NEAR(ToDouble(c->pose.position.z), -2.0, 1e-6);
  EXPECT_NEAR(Angle_ToDegrees(c->pose.theta), 45.0, 1e-6);
  EXPECT_NEAR(ToDouble(c->velocity.x), 10.0, 1e-4);  // 20 cm in 2 s
  EXPECT_NEAR(ToDouble(c->velocity.z), -2.0, 1e-4);
  for (int i = 0; i < 90; ++i) w.Step();  // t = 2.5 s: theta 90 + 270 * 0.5/3 = 135 degrees
  c = &w.container(0);
  EXPECT_NEAR(Angle_ToDegrees(c->pose.theta), 135.0, 1e-6);  // the long way round, as written
  EXPECT_NEAR(Angle_ToDegrees(c->pose.phi), 5.0, 1e-6);
  EXPECT_NEAR(ToDouble(c->velocity.x), 0.0, 1e-6);
  // theta = 135 degrees tips the top towards -x: the axis image is Rz(theta) Rx(phi) (0,1,0)
  // = (-sin(theta) cos(phi), cos(theta) cos(phi), sin(phi)).
  EXPECT_NEAR(ToDouble(c->rotation.c1.x), -0.70710678 * 0.99619470, 2e-4);
  EXPECT_NEAR(ToDouble(c->rotation.c1.y), -0.70710678 * 0.99619470, 2e-4);
  EXPECT_NEAR(ToDouble(c->rotation.c1.z), 0.08715574, 2e-4);
  for (int i = 0; i < 600; ++i) w.Step();  // past the last key: holds the last pose
  c = &w.container(0);
  EXPECT_NEAR(Angle_ToDegrees(c->pose.theta), 0.0, 1e-6);  // 360 = 0
  EXPECT_NEAR(Angle_ToDegrees(c->pose.phi), 30.0, 1e-6);
  EXPECT_EQ(ToDouble(c->velocity.x), 0.0);
}

TYPED_TEST(WorldTest, SourceFollowsItsOpenSchedule) {
  using R = TypeParam;
  const SceneDesc desc = Parse(kTrackScene);
  static World<R> w;
  ASSERT_EQ(w.Init(desc, g_buffer, sizeof g_buffer), WorldError::kOk);
  int open_steps = 0;
  for (int i = 0; i < 300; ++i) {
    const int64_t t = w.time_us();  // a step is open when its start lies in an interval
    w.Step();
    const bool expect = (t >= 500000 && t < 1000000) || (t >= 2000000 && t < 2500000);
    ASSERT_EQ(w.source(0).is_open, expect) << "at t = " << t << " us";
    open_steps += w.source(0).is_open ? 1 : 0;
  }
  EXPECT_EQ(open_steps, 60);  // 1 s of 60 Hz steps
}

TYPED_TEST(WorldTest, InputOpensASourceWithoutSchedule) {
  using R = TypeParam;
  const SceneDesc desc = Parse("[source tap]\nposition = 0 10 0\nrate = 5\n");
  static World<R> w;
  ASSERT_EQ(w.Init(desc, g_buffer, sizeof g_buffer), WorldError::kOk);
  w.Step();
  EXPECT_FALSE(w.source(0).is_open);
  w.SetSourceOpen(0, true);
  w.Step();
  EXPECT_TRUE(w.source(0).is_open);
  w.SetSourceOpen(5, true);  // no such source: ignored
}

TYPED_TEST(WorldTest, EveryBuiltinSceneKeepsTheLedgerAtEveryStep) {
  using R = TypeParam;
  static World<R> w;
  static SceneDesc desc;
  for (int i = 0; i < Scene_BuiltinCount(); ++i) {
    SceneStatus status{};
    ASSERT_TRUE(Scene_LoadBuiltin(Scene_BuiltinName(i), &desc, &status)) << status.message;
    ASSERT_EQ(w.Init(desc, g_buffer, sizeof g_buffer), WorldError::kOk) << Scene_BuiltinName(i);
    int64_t initial = 0;
    for (int c = 0; c < desc.container_count; ++c) initial += desc.containers[c].volume_ul;
    EXPECT_EQ(w.Ledger().initial_ul, initial);
    const int steps = static_cast<int>(desc.duration.e6 / 1000000) * desc.step_hz;
    for (int s = 0; s < steps; ++s) {
      w.Step();
      ASSERT_EQ(w.Ledger().error_ul, 0) << Scene_BuiltinName(i) << " step " << s;
    }
  }
}

// The Containers phase keeps what has not changed (ContainerState::kept): the figures of a
// container that has not turned, a level the rule returned unchanged. Whatever it kept must
// be what it would have taken: the tilt's figures exactly, and a level that follows the
// volume after a pause (pause-tap), a pour (lab, heavy-pour) and a fill (tap-cup). The level
// is taken at the step's start, from the volume the last step left.
TYPED_TEST(WorldTest, WhatTheContainersPhaseKeepsIsWhatItWouldTake) {
  using R = TypeParam;
  static World<R> w;
  static SceneDesc desc;
  for (const char* name : {"pause-tap", "tap-cup", "lab", "heavy-pour", "trickle"}) {
    SceneStatus status{};
    ASSERT_TRUE(Scene_LoadBuiltin(name, &desc, &status)) << status.message;
    ASSERT_EQ(w.Init(desc, g_buffer, sizeof g_buffer), WorldError::kOk) << name;
    int64_t before[kMaxContainers] = {};
    const int steps = static_cast<int>(desc.duration.e6 / 1000000) * desc.step_hz;
    double worst = 0;
    for (int s = 0; s < steps; ++s) {
      for (int k = 0; k < w.container_count(); ++k) {
        before[k] = w.container(k).volume_ul + w.container(k).displaced_ul;
      }
      w.Step();
      for (int k = 0; k < w.container_count(); ++k) {
        const ContainerState<R>& c = w.container(k);
        const ContainerShape<R>& g = c.geometry;
        const Vec3<R> up{c.rotation.c0.y, c.rotation.c1.y, c.rotation.c2.y};
        ASSERT_EQ(c.up_local, up) << name << " step " << s;
        ASSERT_EQ(c.max_volume, Container_MaxVolume(g, up)) << name << " step " << s;
        ASSERT_EQ(c.upright, c.rotation == Mat3_Identity<R>()) << name << " step " << s;
        if (c.parts != nullptr || before[k] <= 0) continue;
        const R fresh =
            Container_ToCm(g, Container_Level(g, up, Container_FromMicrolitres(g, before[k])));
        const double err = std::fabs(ToDouble(c.level) - ToDouble(fresh));
        worst = err > worst ? err : worst;
        ASSERT_LT(err, 2e-3) << name << " " << c.name << " step " << s << ": level "
                             << ToDouble(c.level) << " cm for " << before[k] << " uL, fresh "
                             << ToDouble(fresh);
      }
    }
    EXPECT_GT(steps, 0) << name << " worst " << worst;
  }
}

// Set after Init (as the knobs bench does), another number of Gauss nodes changes V_m and
// the level of a container that has not turned: the Containers phase keeps nothing across it.
TYPED_TEST(WorldTest, NewNodesAfterInitRetakeTheKeptFigures) {
  using R = TypeParam;
  static const char kScene[] =
      "[scene]\nstep_hz = 60\n[container glass]\nshape = frustum\nradius_bottom = 3\n"
      "radius_top = 4.5\nheight = 12\nposition = 0 8 0\ntilt = 35 0\nvolume = 150\n"
      "[source tap]\nposition = 0 30 0\nrate = 20\nopen = 0.5-1\n";
  const SceneDesc desc = Parse(kScene);
  static World<R> w;
  ASSERT_EQ(w.Init(desc, g_buffer, sizeof g_buffer), WorldError::kOk);
  const R before = w.container(0).max_volume;  // with the default nodes
  ModelParams<R> p = w.params();
  p.container_nodes = 2;
  w.SetParams(p);
  for (int s = 0; s < 120; ++s) {
    const int64_t v0 = w.container(0).volume_ul + w.container(0).displaced_ul;
    w.Step();  // its level is taken at the step's start, from the volume the last step left
    const ContainerState<R>& c = w.container(0);
    ASSERT_EQ(c.geometry.nodes, 2);
    ASSERT_EQ(c.max_volume, Container_MaxVolume(c.geometry, c.up_local)) << "step " << s;
    const R fresh = Container_ToCm(
        c.geometry,
        Container_LevelFrom(c.geometry, c.up_local, Container_FromMicrolitres(c.geometry, v0),
                            c.max_volume, Container_FromCm(c.geometry, c.level)));
    ASSERT_NEAR(ToDouble(c.level), ToDouble(fresh), 2e-3) << "step " << s;
  }
  EXPECT_NE(ToDouble(w.container(0).max_volume), ToDouble(before)) << "the nodes tell, tilted";
}

// HintFor's hints (a ring clear of everything, decided by a level or by height, landing all
// at once) only save work: every built-in scene, and lab and heavy-pour shedding along the
// stream, end in the same state to the bit with them and with every ring near a surface
// put through the whole corner rule (ModelParams::corner_hints 0), and pass through the same
// states on the way.
TYPED_TEST(WorldTest, TheCornerHintsChangeNoResult) {
  using R = TypeParam;
  static World<R> hinted, ruled;
  static SceneDesc desc;
  static unsigned char other[1 << 18];
  for (int i = 0; i < Scene_BuiltinCount() + 2; ++i) {
    const bool shed = i >= Scene_BuiltinCount();
    const char* name =
        shed ? (i == Scene_BuiltinCount() ? "lab" : "heavy-pour") : Scene_BuiltinName(i);
    SceneStatus status{};
    ASSERT_TRUE(Scene_LoadBuiltin(name, &desc, &status)) << status.message;
    if (shed) desc.stream_shed = Dec{250000};  // a quarter of each breaking particle
    ASSERT_EQ(hinted.Init(desc, g_buffer, sizeof g_buffer), WorldError::kOk) << name;
    ASSERT_EQ(ruled.Init(desc, other, sizeof other), WorldError::kOk) << name;
    ModelParams<R> p = ruled.params();
    p.corner_hints = 0;
    ruled.SetParams(p);
    const int steps = static_cast<int>(desc.duration.e6 / 1000000) * desc.step_hz;
    for (int s = 0; s < steps; ++s) {
      hinted.Step();
      ruled.Step();
      if (s % 30 == 29 || s + 1 == steps) {
        ASSERT_EQ(hinted.StateHash(), ruled.StateHash())
            << name << (shed ? " shedding" : "") << " step " << s;
      }
    }
  }
}

// The same at the walls the corner test by a container's constants (CornerAgainst) is for:
// tests/data/walls-splash.scene pours streams along the inside of a glass narrowing upwards
// (its radius falls with the height: the other slope from lab's) and of a box, and one past
// the glass outside, all splashing, so that droplets fly near, through and past the walls.
TYPED_TEST(WorldTest, TheCornerHintsChangeNoResultAtTheWalls) {
  using R = TypeParam;
  const std::string text =
      Test_ReadFile(std::string(SHIZUKU_SOURCE_DIR) + "/tests/data/walls-splash.scene");
  ASSERT_FALSE(text.empty());
  static SceneDesc desc;
  SceneStatus st{};
  ASSERT_TRUE(Scene_Parse(text.data(), text.size(), "walls-splash.scene", &desc, &st))
      << st.message;
  static World<R> hinted, ruled;
  static unsigned char other[1 << 18];
  ASSERT_EQ(hinted.Init(desc, g_buffer, sizeof g_buffer), WorldError::kOk);
  ASSERT_EQ(ruled.Init(desc, other, sizeof other), WorldError::kOk);
  ModelParams<R> p = ruled.params();
  p.corner_hints = 0;
  ruled.SetParams(p);
  int64_t most = 0;
  for (int s = 0; s < 4 * desc.step_hz; ++s) {
    hinted.Step();
    ruled.Step();
    most = std::max<int64_t>(most, hinted.droplets().count());
    if (s % 10 == 9) {
      ASSERT_EQ(hinted.StateHash(), ruled.StateHash()) << "step " << s;
    }
  }
  EXPECT_GT(most, 20) << "the streams must splash";
  EXPECT_EQ(hinted.Ledger().error_ul, 0);
}

TYPED_TEST(WorldTest, SameSceneGivesTheSameHashAndADifferentStateADifferentOne) {
  using R = TypeParam;
  static SceneDesc desc;
  SceneStatus status{};
  ASSERT_TRUE(Scene_LoadBuiltin("lab", &desc, &status));
  static World<R> a, b;
  static unsigned char buffer_b[1 << 18];
  ASSERT_EQ(a.Init(desc, g_buffer, sizeof g_buffer), WorldError::kOk);
  ASSERT_EQ(b.Init(desc, buffer_b, sizeof buffer_b), WorldError::kOk);
  for (int s = 0; s < 300; ++s) {
    a.Step();
    b.Step();
    ASSERT_EQ(a.StateHash(), b.StateHash()) << "step " << s;
  }
  const uint64_t h = a.StateHash();
  a.Step();
  EXPECT_NE(a.StateHash(), h);
}

// A clock that counts its readings: each phase run is charged exactly one tick.
uint64_t CountingClock(void* context) {
  return ++*static_cast<uint64_t*>(context);
}

TYPED_TEST(WorldTest, PhaseClockChargesEachPhaseRunAndChangesNothing) {
  using R = TypeParam;
  static SceneDesc desc;
  SceneStatus status{};
  ASSERT_TRUE(Scene_LoadBuiltin("lab", &desc, &status));  // key particles, splash, waves, color
  static World<R> a, b;
  static unsigned char buffer_b[1 << 18];
  ASSERT_EQ(a.Init(desc, g_buffer, sizeof g_buffer), WorldError::kOk);
  ASSERT_EQ(b.Init(desc, buffer_b, sizeof buffer_b), WorldError::kOk);
  uint64_t readings = 0;
  PhaseClock clock;
  clock.now = CountingClock;
  clock.context = &readings;
  const int steps = 200;
  for (int s = 0; s < steps; ++s) {
    a.Step(&clock);
    b.Step();
    ASSERT_EQ(a.StateHash(), b.StateHash()) << "step " << s;
  }
  uint64_t sum = 0;
  for (int i = 0; i < kStepPhaseCount; ++i) {
    const StepPhase p = static_cast<StepPhase>(i);
    sum += clock.ticks[i];
    // lab has no conventional particles, no concave vessel, no chemistry, no shedding.
    const bool absent = p == StepPhase::kMoveGrains || p == StepPhase::kConvertGrains ||
                        p == StepPhase::kFlows || p == StepPhase::kChemistry ||
                        p == StepPhase::kShed;
    EXPECT_EQ(clock.ticks[i], absent ? 0u : static_cast<uint64_t>(steps)) << StepPhase_Name(p);
  }
  EXPECT_EQ(clock.laps, readings);
  EXPECT_EQ(sum, readings - steps);  // the first reading of each step starts its first phase
  EXPECT_TRUE(StepPhase_IsFalling(StepPhase::kConvert));
  EXPECT_TRUE(StepPhase_IsFalling(StepPhase::kConvertGrains));
  EXPECT_FALSE(StepPhase_IsFalling(StepPhase::kWaves));
  EXPECT_STREQ(StepPhase_Name(StepPhase::kLandDroplets), "land droplets");
  EXPECT_STREQ(StepPhase_Name(StepPhase::kCount), "?");
  a.Step(nullptr);  // no clock: nothing is read
  EXPECT_EQ(clock.laps, readings);
}

TYPED_TEST(WorldTest, BufferTooSmallIsAnErrorNotACrash) {
  using R = TypeParam;
  static SceneDesc desc;
  SceneStatus status{};
  ASSERT_TRUE(Scene_LoadBuiltin("lab", &desc, &status));
  static World<R> w;
  const size_t need = World<R>::BufferBytes(desc);
  ASSERT_GT(need, 0u);
  EXPECT_EQ(w.Init(desc, g_buffer, need - 1), WorldError::kBufferTooSmall);
  EXPECT_EQ(w.Init(desc, nullptr, 0), WorldError::kBufferTooSmall);
  EXPECT_EQ(w.Init(desc, g_buffer, need), WorldError::kOk);
  EXPECT_LE(w.memory_bytes(), sizeof(World<R>) + need);
}

// The memory budgets of issue 4 (docs/performance.md, "Targets"): tap-cup's world within
// 4 KiB and lab's within 64 KiB in Q16.16, pools and all (World::memory_bytes()).
TEST(World, BuiltinWorldsKeepTheirMemoryBudgets) {
  static SceneDesc desc;
  static World<Fixed> w;
  const struct {
    const char* scene;
    size_t budget;
  } kBudgets[] = {{"tap-cup", 4096}, {"lab", 65536}};
  for (const auto& b : kBudgets) {
    SceneStatus status{};
    ASSERT_TRUE(Scene_LoadBuiltin(b.scene, &desc, &status)) << status.message;
    ASSERT_EQ(w.Init(desc, g_buffer, sizeof g_buffer), WorldError::kOk) << b.scene;
    EXPECT_LE(w.memory_bytes(), b.budget) << b.scene << ": sizeof(World) " << sizeof(World<Fixed>);
  }
}

TEST(World, FixedWorldHashIsPinnedAcrossArchitectures) {
  // Every built-in scene, run for its duration in Q16.16, must end in the same state on
  // x86-64, arm64 and armhf (CI runs this test under qemu for both ARM targets). The
  // constants are the x86-64 results; a change to the model changes them on purpose, and
  // then they are updated here (`shizuku-sim NAME --json` prints state_hash).
  struct Pin {
    const char* scene;
    uint64_t hash;
  };
  static constexpr Pin kPins[] = {
      {"lab", UINT64_C(0xa3d3f80fd835acf9)},        {"tap-cup", UINT64_C(0xc3601e7ddef6d38e)},
      {"spill-tilt", UINT64_C(0xd75b42f1da966839)}, {"dunk-scoop", UINT64_C(0x4d11e140e4c37db3)},
      {"pause-tap", UINT64_C(0xdf1e7696d5d552ce)},  {"trickle", UINT64_C(0xbbeee723ccd930c7)},
      {"slosh", UINT64_C(0x41d1500438bdd357)},      {"ripple", UINT64_C(0xc705776e6833ad73)},
      {"stir", UINT64_C(0xf4954ba2bd1ecd32)},       {"dye-mix", UINT64_C(0x8f5de4a022b014a9)},
      {"ph-lab", UINT64_C(0x417821545b7af162)},     {"flask-pour", UINT64_C(0x6491d432f8d7299f)},
  };
  static SceneDesc desc;
  static World<Fixed> w;
  for (const Pin& pin : kPins) {
    SceneStatus status{};
    ASSERT_TRUE(Scene_LoadBuiltin(pin.scene, &desc, &status));
    ASSERT_EQ(w.Init(desc, g_buffer, sizeof g_buffer), WorldError::kOk);
    const int64_t steps = desc.duration.e6 * desc.step_hz / 1000000;
    for (int64_t s = 0; s < steps; ++s) w.Step();
    EXPECT_EQ(w.StateHash(), pin.hash) << pin.scene << ": " << std::hex << w.StateHash();
  }
}

}  // namespace
}  // namespace test_world
}  // namespace shizuku

namespace shizuku {
namespace test_world {
namespace {

TYPED_TEST(WorldTest, InputPoseMovesAMovableContainerAndGivesItsVelocity) {
  using R = TypeParam;
  const SceneDesc desc = Parse(kTrackScene);
  static World<R> w;
  ASSERT_EQ(w.Init(desc, g_buffer, sizeof g_buffer), WorldError::kOk);
  w.Step();
  const Vec3<R> to{FromInt<R>(3), FromInt<R>(8), FromInt<R>(-1)};
  ASSERT_TRUE(w.SetContainerPose(0, to, Angle_FromDegreesE6(20000000), Angle{0}, Angle{0}));
  const Vec3<R> from = w.container(0).pose.position;
  w.Step();
  const ContainerState<R>& c = w.container(0);
  EXPECT_EQ(c.pose.position, to);
  EXPECT_NEAR(Angle_ToDegrees(c.pose.theta), 20.0, 1e-6);
  EXPECT_NEAR(ToDouble(c.velocity.x), (ToDouble(to.x) - ToDouble(from.x)) * 60, 1e-2);
  for (int i = 0; i < 60; ++i) w.Step();  // the track no longer drives it
  EXPECT_EQ(w.container(0).pose.position, to);
  EXPECT_EQ(ToDouble(w.container(0).velocity.x), 0.0);
}

TYPED_TEST(WorldTest, InputPoseIsRefusedForAFixedContainer) {
  using R = TypeParam;
  const SceneDesc desc =
      Parse("[container glass]\nshape = cylinder\nradius = 3\nheight = 6\nposition = 0 3.2 0\n");
  static World<R> w;
  ASSERT_EQ(w.Init(desc, g_buffer, sizeof g_buffer), WorldError::kOk);
  EXPECT_FALSE(w.SetContainerPose(0, Vec3_Zero<R>(), Angle{0}, Angle{0}, Angle{0}));
  EXPECT_FALSE(w.SetContainerPose(3, Vec3_Zero<R>(), Angle{0}, Angle{0}, Angle{0}));
}

}  // namespace
}  // namespace test_world
}  // namespace shizuku
