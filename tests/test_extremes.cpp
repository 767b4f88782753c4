// Numerical stability at the extremes (issue 4): step rates 30 and 240 Hz, a frame hitch,
// taps from 0.1 to 2000 mL/s, containers flung at 10 m/s and spun, volumes of 1 µL and of
// the largest container, every pool full at once. Nothing overflows (the sanitizer build
// traps any wrapping fixed-point operation), no particle sticks, no liquid is lost, and the
// degrade counters say what happened.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "real_names.h"
#include "shizuku/scene.h"
#include "shizuku/step_clock.h"
#include "shizuku/world.h"

namespace shizuku {
namespace test_extremes {
namespace {

alignas(16) unsigned char g_buffer[1 << 20];

const SceneDesc& Parse(const char* text) {
  static SceneDesc desc;
  SceneStatus status{};
  EXPECT_TRUE(Scene_Parse(text, strlen(text), "extreme.scene", &desc, &status)) << status.message;
  return desc;
}

template <class R>
class Extremes : public ::testing::Test {};
using Reals = ::testing::Types<Fixed, float, double>;
TYPED_TEST_SUITE(Extremes, Reals, RealNames);

// Runs `seconds`, checking the ledger every step; then runs on until nothing is in the air
// (at most `settle` more seconds) and checks that everything came down.
template <class R>
void RunAndSettle(World<R>& w, double seconds, double settle = 10) {
  const int64_t steps = static_cast<int64_t>(seconds * w.step_hz());
  for (int64_t i = 0; i < steps; ++i) {
    w.Step();
    const VolumeLedger l = w.Ledger();
    ASSERT_EQ(l.error_ul, 0) << "step " << i;
    ASSERT_GE(l.falling_ul, 0);
    ASSERT_GE(l.droplets_ul, 0);
    for (int c = 0; c < w.container_count(); ++c) ASSERT_GE(w.container(c).volume_ul, 0);
  }
  const int64_t more = static_cast<int64_t>(settle * w.step_hz());
  for (int64_t i = 0; i < more; ++i) {
    const VolumeLedger l = w.Ledger();
    if (l.falling_ul == 0 && l.droplets_ul == 0 && w.particles().count() == 0 &&
        w.droplets().count() == 0 && w.grains().count() == 0) {
      break;
    }
    w.Step();
    ASSERT_EQ(w.Ledger().error_ul, 0);
  }
  // No particle sticks: everything in the air has come down.
  EXPECT_EQ(w.Ledger().falling_ul, 0);
  EXPECT_EQ(w.Ledger().droplets_ul, 0);
  EXPECT_EQ(w.particles().count(), 0);
  EXPECT_EQ(w.droplets().count(), 0);
}

TYPED_TEST(Extremes, EveryBuiltinSceneAt30And240Hz) {
  using R = TypeParam;
  static SceneDesc desc;
  static World<R> w;
  for (int hz : {30, 240}) {
    for (int i = 0; i < Scene_BuiltinCount(); ++i) {
      SceneStatus status{};
      ASSERT_TRUE(Scene_LoadBuiltin(Scene_BuiltinName(i), &desc, &status));
      desc.step_hz = hz;
      ASSERT_EQ(w.Init(desc, g_buffer, sizeof g_buffer), WorldError::kOk);
      RunAndSettle(w, static_cast<double>(desc.duration.e6) / 1e6);
      EXPECT_EQ(w.degrade().particle_pool_full + w.degrade().segment_pool_full, 0u)
          << Scene_BuiltinName(i) << " at " << hz << " Hz";
    }
  }
}

TEST(StepClockTest, FramesOfAnyLengthAreCoveredByWholeStepsAndAHitchIsCapped) {
  StepClock clock(60, 8);
  int total = 0;
  for (int i = 0; i < 100; ++i) total += clock.StepsFor(16667);  // 100 frames at ~60 fps
  EXPECT_EQ(total, 100);
  EXPECT_EQ(clock.StepsFor(7000), 0);  // a short frame: carried
  EXPECT_EQ(clock.StepsFor(10000), 1);
  EXPECT_EQ(clock.StepsFor(500000), 8);  // a 0.5 s hitch: capped
  EXPECT_EQ(clock.dropped_steps(), 30 - 8 + 0);
  EXPECT_EQ(clock.StepsFor(-5), 0);
  StepClock fast(240, 100);
  EXPECT_EQ(fast.StepsFor(1000000), 100);  // one second at 240 Hz, capped at 100
}

TYPED_TEST(Extremes, HitchOfHalfASecondKeepsTheWorldSane) {
  using R = TypeParam;
  static SceneDesc desc;
  SceneStatus status{};
  ASSERT_TRUE(Scene_LoadBuiltin("lab", &desc, &status));
  static World<R> w;
  ASSERT_EQ(w.Init(desc, g_buffer, sizeof g_buffer), WorldError::kOk);
  StepClock clock(desc.step_hz, 8);
  for (int frame = 0; frame < 400; ++frame) {
    const int64_t frame_us = frame == 100 ? 500000 : 16667;
    for (int s = clock.StepsFor(frame_us); s > 0; --s) {
      w.Step();
      ASSERT_EQ(w.Ledger().error_ul, 0);
    }
  }
  EXPECT_GT(clock.dropped_steps(), 0);
}

TYPED_TEST(Extremes, TapsFromATenthToTwoThousandMlPerSecond) {
  using R = TypeParam;
  for (const char* rate : {"0.1", "1", "60", "500", "2000"}) {
    char text[300];
    snprintf(text, sizeof text,
             "[scene]\nfeatures = splash\n[container tank]\nshape = box\nsize = 40 15 40\n"
             "wall = 0.5\nposition = 0 8 0\n[source tap]\nposition = 0 40 0\nrate = %s\n"
             "open = 0-2\n",
             rate);
    static World<R> w;
    ASSERT_EQ(w.Init(Parse(text), g_buffer, sizeof g_buffer), WorldError::kOk);
    RunAndSettle(w, 3);
    const int64_t emitted = w.emitted_ul();
    EXPECT_EQ(emitted, static_cast<int64_t>(std::atof(rate) * 2000 + 0.5)) << rate;
    EXPECT_EQ(w.container(0).volume_ul + w.ground_ul(), emitted) << rate;
    EXPECT_GE(w.container(0).volume_ul, emitted * 99 / 100) << rate;
  }
}

TYPED_TEST(Extremes, ContainerFlungAtTenMetresASecondAndSpun) {
  using R = TypeParam;
  // A full beaker thrown sideways at 10 m/s while spinning and tumbling: it spills, the
  // liquid flies off and lands; nothing is lost and nothing overflows.
  const SceneDesc& d = Parse(
      "[container beaker]\nshape = cylinder\nradius = 4\nheight = 10\nvolume = 480\n"
      "position = 0 30 0\nmovable = yes\n"
      "[track beaker]\n0 0 30 0 0 0 0\n0.25 250 30 0 360 180 360\n"
      "0.5 500 30 0 -360 -180 -360\n1 -500 30 0 0 0 0\n1.5 0 30 0 180 0 0\n");
  static World<R> w;
  ASSERT_EQ(w.Init(d, g_buffer, sizeof g_buffer), WorldError::kOk);
  RunAndSettle(w, 2, 20);
  EXPECT_EQ(w.container(0).volume_ul, 0);  // upside down at the end
  EXPECT_EQ(w.ground_ul(), 480000);
}

TYPED_TEST(Extremes, OneMicrolitreAndTheLargestContainer) {
  using R = TypeParam;
  // The largest container the format accepts (30 L) full, tipped over; and a 1 µL drop.
  const SceneDesc& d = Parse(
      "[container vat]\nshape = box\nsize = 50 30 20\nwall = 1\nvolume = 30000\n"
      "position = 0 40 0\nmovable = yes\n"
      "[track vat]\n0 0 40 0 0 0 0\n2 0 40 0 100 0 0\n"
      "[container thimble]\nshape = cylinder\nradius = 0.5\nheight = 1\nvolume = 0.001\n"
      "position = 60 40 0\nmovable = yes\n"
      "[track thimble]\n0 60 40 0 0 0 0\n1 60 40 0 180 0 0\n");
  static World<R> w;
  ASSERT_EQ(w.Init(d, g_buffer, sizeof g_buffer), WorldError::kOk);
  EXPECT_EQ(w.Ledger().initial_ul, 30000001);
  RunAndSettle(w, 3, 20);
  EXPECT_EQ(w.container(1).volume_ul, 0);
  EXPECT_EQ(w.container(0).volume_ul + w.ground_ul(), 30000001);
  EXPECT_GT(w.ground_ul(), 15000000);
}

TYPED_TEST(Extremes, EveryPoolFullAtOnceDegradesWithoutLoss) {
  using R = TypeParam;
  // Eight taps at 2000 mL/s into a tank with splashes, for a pool sized for one slow tap:
  // particle, segment and droplet pools all run full.
  std::string text =
      "[scene]\nfeatures = splash\nstep_hz = 240\n"
      "[container tank]\nshape = box\nsize = 50 12 40\nwall = 0.5\n"
      "position = 0 6.5 0\n";
  for (int i = 0; i < 8; ++i) {
    char s[160];
    snprintf(s, sizeof s, "[source t%d]\nposition = %d 60 0\nrate = 2000\nopen = 0-1\n", i,
             -21 + 6 * i);
    text += s;
  }
  static World<R> w;
  const WorldCapacity small{40, 4, 64, 0, 0};  // a tight capacity profile
  ASSERT_EQ(w.Init(Parse(text.c_str()), g_buffer, sizeof g_buffer, &small), WorldError::kOk);
  ModelParams<R> p = w.params();
  p.key_distance = Lit<R>(0.01);  // a new particle every step: the pools fill
  w.SetParams(p);
  RunAndSettle(w, 2, 30);
  const DegradeCounters dc = w.degrade();
  EXPECT_GT(dc.particle_pool_full, 0u);
  EXPECT_GT(dc.segment_pool_full, 0u);
  EXPECT_GT(dc.droplet_pool_full, 0u);
  EXPECT_EQ(w.particles().peak(), 40);
  EXPECT_EQ(w.droplets().peak(), 64);
  EXPECT_EQ(w.container(0).volume_ul + w.ground_ul(), 16000000);
  EXPECT_EQ(w.emitted_ul(), 16000000);
}

}  // namespace
}  // namespace test_extremes
}  // namespace shizuku
