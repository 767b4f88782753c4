// Splashes along the stream (issue 16, item 4; core/src/phase_shed.cpp): with `splash` and
// `stream_shed`, key particles throw droplets where the stream breaks up or thins. The
// ledger stays exact, the droplets start above where the stream lands and next to a neck
// that has stretched or pinched, a short thick stream throws none, and with the knob off
// the world is the one it was.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <string>

#include "real_names.h"
#include "shizuku/scene.h"
#include "shizuku/world.h"

namespace shizuku {
namespace test_shed {
namespace {

alignas(16) unsigned char g_buffer[1 << 18];
alignas(16) unsigned char g_other[1 << 18];  // a second world beside the first

// A built-in scene with its [scene] stream_shed set to `shed` (as a scene file says it).
SceneDesc Builtin(const char* name, const char* shed) {
  for (int k = 0; k < Scene_BuiltinCount(); ++k) {
    if (strcmp(Scene_BuiltinName(k), name) != 0) continue;
    std::string text = Scene_BuiltinText(k);
    if (shed != nullptr) {
      const size_t at = text.find("[scene]\n");
      EXPECT_NE(at, std::string::npos) << name;
      text.insert(at + 8, std::string("stream_shed = ") + shed + "\n");
    }
    SceneDesc desc{};
    SceneStatus status{};
    EXPECT_TRUE(Scene_Parse(text.data(), text.size(), "shed.scene", &desc, &status))
        << status.message;
    return desc;
  }
  ADD_FAILURE() << "no built-in scene " << name;
  return SceneDesc{};
}

// What a run saw of the droplets thrown from the stream.
struct ShedRun {
  int64_t droplets = 0;  // droplets shed from the stream
  int64_t ul = 0;        // µL they held when they appeared
  int64_t max_ledger_error = 0;
  int most_in_flight = 0;     // the most stream droplets at once
  int not_above_landing = 0;  // appeared at or below a liquid surface or the ground under them
  int not_at_a_neck = 0;      // appeared away from every stretched or pinched neck
  uint64_t hash = 0;
};

// The liquid surface (or the ground) under a point: the highest of the containers whose
// rim's radius it is within (horizontally, from the container's centre), cm.
template <class R>
double SurfaceUnder(const World<R>& w, Vec3<R> p, double ground_y) {
  double top = ground_y;
  for (int i = 0; i < w.container_count(); ++i) {
    const ContainerState<R>& c = w.container(i);
    const double dx = ToDouble(p.x - c.pose.position.x), dz = ToDouble(p.z - c.pose.position.z);
    if (std::sqrt(dx * dx + dz * dz) > ToDouble(c.opening_radius)) continue;
    top = std::fmax(top, ToDouble(c.pose.position.y + c.level));
  }
  return top;
}

// Whether a droplet at `d` sits where the phase throws one: beside the neck between a
// particle that has shed and another, which have stretched past shed_stretch radii or
// are no longer neighbours (cut: the stream pinched off there).
template <class R>
bool AtANeck(const World<R>& w, Vec3<R> d) {
  const Pool<KeyParticle<R>>& ps = w.particles();
  const double stretch = ToDouble(w.params().shed_stretch);
  for (uint16_t a = 1; a <= ps.capacity(); ++a) {
    if (!ps.AliveAt(a) || (ps.At(a).flags & kParticleShed) == 0) continue;
    for (uint16_t b = 1; b <= ps.capacity(); ++b) {
      if (b == a || !ps.AliveAt(b)) continue;
      const KeyParticle<R>& p = ps.At(a);
      const KeyParticle<R>& q = ps.At(b);
      const double ra = ToDouble(w.TubeRadius(a)), rb = ToDouble(w.TubeRadius(b));
      const double r = std::fmax(ra, rb);
      const double spacing = ToDouble(Length(q.position - p.position));
      const double off = ToDouble(Length(d - (p.position + q.position) * Lit<R>(0.5)));
      const bool neighbours = p.newer == b || p.older == b;
      if (off <= 2 * r + 0.05 && (!neighbours || spacing > 0.9 * stretch * (ra + rb) / 2))
        return true;
    }
  }
  return false;
}

template <class R>
ShedRun Run(const SceneDesc& desc) {
  static World<R> w;
  EXPECT_EQ(w.Init(desc, g_buffer, sizeof g_buffer), WorldError::kOk);
  static uint32_t seen[1024];  // each droplet slot's handle at the last step
  memset(seen, 0, sizeof seen);
  ShedRun run;
  const int64_t steps = desc.duration.e6 * desc.step_hz / 1000000;
  const double ground = static_cast<double>(desc.ground_y.e6) / 1e6;
  for (int64_t k = 0; k < steps; ++k) {
    w.Step();
    const int64_t e = w.Ledger().error_ul;
    run.max_ledger_error = std::max(run.max_ledger_error, e < 0 ? -e : e);
    const Pool<KeyParticle<R>>& ds = w.droplets();
    int in_flight = 0;
    for (uint16_t s = 1; s <= ds.capacity(); ++s) {
      if (!ds.AliveAt(s)) continue;
      const KeyParticle<R>& d = ds.At(s);
      if ((d.flags & kParticleFromStream) == 0) continue;
      ++in_flight;
      if (ds.HandleAt(s).bits == seen[s]) continue;
      seen[s] = ds.HandleAt(s).bits;  // a new droplet: where did it appear?
      ++run.droplets;
      run.ul += d.volume_ul;
      if (!(ToDouble(d.position.y) > SurfaceUnder(w, d.position, ground))) ++run.not_above_landing;
      if (!AtANeck(w, d.position)) ++run.not_at_a_neck;
    }
    run.most_in_flight = std::max(run.most_in_flight, in_flight);
  }
  run.hash = w.StateHash();
  return run;
}

template <class R>
class Shed : public ::testing::Test {};
using Reals = ::testing::Types<Fixed, float, double>;
TYPED_TEST_SUITE(Shed, Reals, RealNames);

TYPED_TEST(Shed, TheLedgerIsExactAtEveryStepAndDropletsLeaveTheStream) {
  using R = TypeParam;
  for (const char* name : {"lab", "heavy-pour"}) {
    const ShedRun run = Run<R>(Builtin(name, "0.05"));
    EXPECT_EQ(run.max_ledger_error, 0) << name;
    EXPECT_GT(run.droplets, 10) << name;
    EXPECT_GT(run.ul, 0) << name;
    // They start in flight above where the stream lands, beside a neck that stretched or
    // pinched off: nowhere else.
    EXPECT_EQ(run.not_above_landing, 0) << name << " of " << run.droplets;
    EXPECT_EQ(run.not_at_a_neck, 0) << name << " of " << run.droplets;
    // Landings keep a quarter of the droplet pool for their splashes.
    EXPECT_LE(run.most_in_flight, 256 - 256 / 4) << name;
  }
}

TYPED_TEST(Shed, AShortThickStreamThrowsNoneButStillSplashesWhereItLands) {
  using R = TypeParam;
  // 200 mL/s falling 2 cm onto the liquid of a tank: the tube neither stretches past 2 pi
  // radii nor lives long enough to pinch off.
  const char* text =
      "[scene]\nfeatures = splash\nduration = 3\nstream_shed = 0.2\n"
      "[container tank]\nshape = box\nsize = 30 10 30\nposition = 0 5.2 0\nvolume = 4000\n"
      "[source tap]\nposition = 0 6 0\nrate = 200\nopen = 0-2\n";
  SceneDesc desc{};
  SceneStatus status{};
  ASSERT_TRUE(Scene_Parse(text, strlen(text), "thick.scene", &desc, &status)) << status.message;
  const ShedRun run = Run<R>(desc);
  EXPECT_EQ(run.max_ledger_error, 0);
  EXPECT_EQ(run.droplets, 0);
  static World<R> w;
  ASSERT_EQ(w.Init(desc, g_buffer, sizeof g_buffer), WorldError::kOk);
  for (int k = 0; k < 120; ++k) w.Step();
  EXPECT_GT(w.droplets_created(), 0);  // the landing's own splash
}

TYPED_TEST(Shed, OffTheWorldIsTheSameWhateverItsOtherConstantsSay) {
  using R = TypeParam;
  for (const char* name : {"lab", "heavy-pour", "trickle"}) {
    const ShedRun plain = Run<R>(Builtin(name, nullptr));
    const ShedRun zero = Run<R>(Builtin(name, "0"));
    EXPECT_EQ(plain.hash, zero.hash) << name;
    EXPECT_EQ(plain.droplets, 0) << name;
    // Off, the phase does not run at all: its own constants change nothing.
    static World<R> w;
    ASSERT_EQ(w.Init(Builtin(name, nullptr), g_buffer, sizeof g_buffer), WorldError::kOk);
    ModelParams<R> p = w.params();
    p.shed_stretch = Lit<R>(0.1);
    w.SetParams(p);
    const int64_t steps = 60 * 4;
    static World<R> v;
    ASSERT_EQ(v.Init(Builtin(name, nullptr), g_other, sizeof g_other), WorldError::kOk);
    for (int64_t k = 0; k < steps; ++k) {
      w.Step();
      v.Step();
    }
    EXPECT_EQ(w.StateHash(), v.StateHash()) << name;
  }
}

TEST(ShedFixed, DeliveredVolumesStayWithinATenthOfAPercentOfTheSceneLiquid) {
  for (const char* name : {"lab", "heavy-pour", "trickle"}) {
    static World<Fixed> off, on;
    ASSERT_EQ(off.Init(Builtin(name, nullptr), g_buffer, sizeof g_buffer), WorldError::kOk);
    ASSERT_EQ(on.Init(Builtin(name, "0.05"), g_other, sizeof g_other), WorldError::kOk);
    const SceneDesc desc = Builtin(name, nullptr);
    const int64_t steps = desc.duration.e6 * desc.step_hz / 1000000;
    for (int64_t k = 0; k < steps; ++k) {
      off.Step();
      on.Step();
    }
    const VolumeLedger a = off.Ledger(), b = on.Ledger();
    const int64_t liquid = a.initial_ul + a.emitted_ul;
    ASSERT_EQ(liquid, b.initial_ul + b.emitted_ul) << name;
    const int64_t tolerance = liquid / 1000;
    for (int i = 0; i < off.container_count(); ++i) {
      EXPECT_LE(std::llabs(off.container(i).volume_ul - on.container(i).volume_ul), tolerance)
          << name << " " << off.container(i).name;
    }
    EXPECT_LE(std::llabs(a.ground_ul - b.ground_ul), tolerance) << name;
    EXPECT_NE(off.StateHash(), on.StateHash()) << name;  // it did something
  }
}

TEST(ShedScene, TheKeyIsReadWithinItsRange) {
  const char* ok = "[scene]\nfeatures = splash\nstream_shed = 0.05\n";
  SceneDesc desc{};
  SceneStatus status{};
  ASSERT_TRUE(Scene_Parse(ok, strlen(ok), "ok.scene", &desc, &status)) << status.message;
  EXPECT_EQ(desc.stream_shed.e6, 50000);
  static World<Fixed> w;
  ASSERT_EQ(w.Init(desc, g_buffer, sizeof g_buffer), WorldError::kOk);
  EXPECT_NEAR(ToDouble(w.params().stream_shed), 0.05, 1e-4);
  const char* bad = "[scene]\nfeatures = splash\nstream_shed = 0.6\n";
  EXPECT_FALSE(Scene_Parse(bad, strlen(bad), "bad.scene", &desc, &status));
  EXPECT_NE(strstr(status.message, "stream_shed"), nullptr) << status.message;
  EXPECT_EQ(status.line, 3);
}

TYPED_TEST(Shed, SetParamsKeepsTheShareWithinHalfAndTheLedgerExact) {
  using R = TypeParam;
  static World<R> w;
  ASSERT_EQ(w.Init(Builtin("trickle", nullptr), g_buffer, sizeof g_buffer), WorldError::kOk);
  ModelParams<R> p = w.params();
  p.stream_shed = Lit<R>(3.0);  // more than a particle holds
  w.SetParams(p);
  EXPECT_EQ(w.params().stream_shed, Lit<R>(0.5));
  int64_t shed = 0;
  for (int k = 0; k < 600; ++k) {
    w.Step();
    ASSERT_EQ(w.Ledger().error_ul, 0) << "step " << k;
    for (uint16_t s = 1; s <= w.particles().capacity(); ++s) {
      if (w.particles().AliveAt(s)) {
        ASSERT_GE(w.particles().At(s).volume_ul, 0);
      }
    }
    for (uint16_t s = 1; s <= w.droplets().capacity(); ++s) {
      if (w.droplets().AliveAt(s) && (w.droplets().At(s).flags & kParticleFromStream) != 0) ++shed;
    }
  }
  EXPECT_GT(shed, 0);
}

}  // namespace
}  // namespace test_shed
}  // namespace shizuku
