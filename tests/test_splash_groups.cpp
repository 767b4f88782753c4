// Splash groups (thesis ch. 3.5.1, splash_groups.h; the scene's `groups` feature and
// ModelParams::splash_groups): the volume is exact at every step, a group over a rim splits
// between the container and the outside, its droplets are drawn from its state alone, the
// delivered volumes stay close to per-droplet splashes', and with the knob off nothing
// changes.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>

#include "real_names.h"
#include "shizuku/envelope.h"
#include "shizuku/scene.h"
#include "shizuku/splash_groups.h"
#include "shizuku/world.h"

namespace shizuku {
namespace test_splash_groups {
namespace {

alignas(16) unsigned char g_buffer[1 << 18];

std::unique_ptr<SceneDesc> Builtin(const char* name) {
  std::unique_ptr<SceneDesc> d(new SceneDesc);
  SceneStatus status{};
  EXPECT_TRUE(Scene_LoadBuiltin(name, d.get(), &status)) << status.message;
  return d;
}

std::unique_ptr<SceneDesc> Parse(const std::string& text) {
  std::unique_ptr<SceneDesc> d(new SceneDesc);
  SceneStatus status{};
  EXPECT_TRUE(Scene_Parse(text.c_str(), text.size(), "groups.scene", d.get(), &status))
      << status.message;
  return d;
}

int64_t Steps(const SceneDesc& d) {
  return (d.duration.e6 * d.step_hz + 500000) / 1000000;
}

template <class R>
class SplashGroups : public ::testing::Test {};
using Reals = ::testing::Types<Fixed, float, double>;
TYPED_TEST_SUITE(SplashGroups, Reals, RealNames);

// Groups in flight now, and the most droplets one of them stands for.
template <class R>
int GroupsAlive(const World<R>& w) {
  int n = 0;
  for (uint16_t s = 1; s <= w.droplets().capacity(); ++s) {
    if (w.droplets().AliveAt(s) && w.splash_group(s) != nullptr) ++n;
  }
  return n;
}

TYPED_TEST(SplashGroups, VolumeIsExactAtEveryStepInLabAndHeavyPour) {
  using R = TypeParam;
  for (const char* name : {"lab", "heavy-pour"}) {
    std::unique_ptr<SceneDesc> d = Builtin(name);
    d->features |= kFeatureSplashGroups;
    static World<R> w;
    ASSERT_EQ(w.Init(*d, g_buffer, sizeof g_buffer), WorldError::kOk) << name;
    EXPECT_EQ(w.params().splash_groups, 1);
    int most_groups = 0;
    for (int64_t s = 0; s < Steps(*d); ++s) {
      w.Step();
      ASSERT_EQ(w.Ledger().error_ul, 0) << name << " step " << s;
      most_groups = std::max(most_groups, GroupsAlive(w));
      // Only groups: no splash makes a plain droplet with the knob on.
      ASSERT_EQ(GroupsAlive(w), w.droplets().count()) << name << " step " << s;
    }
    EXPECT_GT(most_groups, 0) << name;
    EXPECT_GT(w.droplets_created(), most_groups) << name;  // n droplets a group
    EXPECT_EQ(w.degrade().droplet_pool_full, 0u) << name;
  }
}

// A tray full of water on the table and a short pour 1 cm inside its +x wall: one particle
// above M_small lands first and splashes (the rest are below M_big), so there is one group,
// and its spread reaches over the wall.
std::string RimScene(const char* tap_x) {
  char text[600];
  snprintf(text, sizeof text,
           "[scene]\nfeatures = groups\nduration = 2\n"
           "[container tray]\nshape = box\nsize = 10 4 10\nwall = 0.3\nposition = 0 2.3 0\n"
           "volume = 300\n"
           "[source tap]\nposition = %s 24.3 0\nrate = 60\nopen = 0-0.1\n",
           tap_x);
  return text;
}

TYPED_TEST(SplashGroups, AGroupLandingAcrossARimSplitsBetweenInsideAndOutside) {
  using R = TypeParam;
  std::unique_ptr<SceneDesc> d = Parse(RimScene("4"));
  static World<R> w;
  ASSERT_EQ(w.Init(*d, g_buffer, sizeof g_buffer), WorldError::kOk);
  int64_t group_ul = 0;
  uint16_t slot = 0;
  bool split_seen = false;
  for (int s = 0; s < 120; ++s) {
    w.Step();
    ASSERT_EQ(w.Ledger().error_ul, 0) << "step " << s;
    for (uint16_t k = 1; k <= w.droplets().capacity(); ++k) {
      if (!w.droplets().AliveAt(k) || w.splash_group(k) == nullptr) continue;
      if (slot == 0) {
        slot = k;
        group_ul = w.splash_group(k)->launch_ul;
      }
      // Part landed, part still in the air: some of its droplets are drawn, some not.
      const int corners = __builtin_popcount(w.droplets().At(k).absorbed);
      if (corners > 0 && corners < w.params().corners) {
        int flying = 0;
        for (int i = 0; i < w.splash_group(k)->count; ++i)
          flying += SplashGroup_DropletFlies(w, k, i) ? 1 : 0;
        EXPECT_GT(flying, 0);
        EXPECT_LT(flying, w.splash_group(k)->count);
        split_seen = true;
      }
    }
  }
  ASSERT_NE(slot, 0) << "no group was made";
  EXPECT_EQ(w.droplets_created(), w.splash_group(slot)->count);  // one splash, one group
  EXPECT_EQ(w.droplets().count(), 0);                            // all of it landed
  EXPECT_TRUE(split_seen);
  // The stream itself lands inside: what is on the ground is the group's outer part, and
  // the rest of the group went into the tray, to the µL.
  const VolumeLedger l = w.Ledger();
  EXPECT_GT(l.ground_ul, 0);
  EXPECT_LT(l.ground_ul, group_ul);
  EXPECT_EQ(w.container(0).volume_ul + l.ground_ul, 300000 + l.emitted_ul);
  // The same pour in the middle of the tray: nothing reaches the ground.
  std::unique_ptr<SceneDesc> middle = Parse(RimScene("0"));
  ASSERT_EQ(w.Init(*middle, g_buffer, sizeof g_buffer), WorldError::kOk);
  for (int s = 0; s < 120; ++s) w.Step();
  EXPECT_GT(w.droplets_created(), 0);
  EXPECT_EQ(w.Ledger().ground_ul, 0);
  EXPECT_EQ(w.container(0).volume_ul, 300000 + w.Ledger().emitted_ul);
}

TYPED_TEST(SplashGroups, DrawnDropletsAreAPureFunctionOfTheGroupAndHoldItsVolume) {
  using R = TypeParam;
  std::unique_ptr<SceneDesc> d = Parse(RimScene("0"));
  static World<R> w;
  ASSERT_EQ(w.Init(*d, g_buffer, sizeof g_buffer), WorldError::kOk);
  uint16_t slot = 0;
  for (int s = 0; s < 120 && slot == 0; ++s) {
    w.Step();
    for (uint16_t k = 1; k <= w.droplets().capacity() && slot == 0; ++k)
      if (w.droplets().AliveAt(k) && w.splash_group(k) != nullptr) slot = k;
  }
  ASSERT_NE(slot, 0);
  w.Step();
  const SplashGroup<R>& g = *w.splash_group(slot);
  ASSERT_GT(g.count, 1);
  const double spread = ToDouble(SplashGroup_Spread(g, w.droplets().At(slot).age, w.step_hz()));
  const Vec3<R> c = w.droplets().At(slot).position;
  double far_up = 0;
  for (int k = 0; k < g.count; ++k) {
    const Vec3<R> a = SplashGroup_Droplet(w, slot, k), b = SplashGroup_Droplet(w, slot, k);
    EXPECT_TRUE(a == b);  // the same every time it is asked
    // Inside the group's cylinder, grown by its spread: the ellipse and 0.45 h about c.
    const double dx = ToDouble(a.x - c.x), dz = ToDouble(a.z - c.z);
    const double ax = ToDouble(g.axis_x), az = ToDouble(g.axis_z);
    const double along = (dx * ax + dz * az) / (ToDouble(g.long_radius) * spread);
    const double across = (-dx * az + dz * ax) / (ToDouble(g.short_radius) * spread);
    EXPECT_LE(along * along + across * across, 1.0 + 1e-3) << k;
    const double up = std::fabs(ToDouble(a.y - c.y)) / (ToDouble(g.height) * spread);
    EXPECT_LE(up, 0.45 + 1e-3) << k;
    far_up = std::max(far_up, up);
  }
  EXPECT_GT(far_up, 0.2);  // spread out, not all at the centre
  // Drawn: n octahedra, their volume the group's (each holds its share, (4/3) a^3).
  static MeshVertex vertices[4096];
  static uint16_t indices[16384];
  MeshBuffer mesh{vertices, indices, 4096, 16384, 0, 0, 0, 0, 0};
  Envelope_BuildMesh(w, &mesh);
  EXPECT_EQ(mesh.droplets_drawn, static_cast<uint32_t>(SplashGroups_DropletsInFlight(w)));
  EXPECT_GE(mesh.droplets_drawn, g.count);
  MeshBuffer only{vertices, indices, 4096, 16384, 0, 0, 0, 0, 0};
  ASSERT_TRUE(Envelope_AddSplashGroup(w, slot, &only, nullptr));
  EXPECT_EQ(only.vertex_count, 6u * g.count);
  EXPECT_EQ(only.index_count, 24u * g.count);
  // Each octahedron about its droplet's place (the mesh's float trigonometry against the
  // model's): its six vertices' mean within 10 um of SplashGroup_Droplet.
  for (int k = 0; k < g.count; ++k) {
    const Vec3<R> at = SplashGroup_Droplet(w, slot, k);
    const double want[3] = {ToDouble(at.x), ToDouble(at.y), ToDouble(at.z)};
    for (int i = 0; i < 3; ++i) {
      double mean = 0;
      for (int e = 0; e < 6; ++e) mean += vertices[6 * k + e].position[i] / 6.0;
      EXPECT_NEAR(mean, want[i], 1e-3) << "droplet " << k << " axis " << i;
    }
  }
  const double drawn_ml = Mesh_EnclosedVolume(only);
  EXPECT_NEAR(drawn_ml, g.launch_ul / 1000.0, 0.01 * g.launch_ul / 1000.0);
}

// Each built-in scene with splashes, per droplet and as groups (Q16.16): every container's
// liquid and the ground's at the end. The groups differ from per-droplet splashes only in
// where a splash's droplets land (one ring instead of n, none thrown beyond its spread), out
// of a tenth of what splashes: within 1 % of the scene's liquid in every place (the largest
// is dye-mix's 0.75 %: its per-droplet splashes throw 1.3 mL over the glass's rim).
TEST(SplashGroupsFixed, DeliveredVolumesStayWithinOnePercentOfPerDroplet) {
  int compared = 0;
  for (int i = 0; i < Scene_BuiltinCount(); ++i) {
    std::unique_ptr<SceneDesc> d = Builtin(Scene_BuiltinName(i));
    if ((d->features & kFeatureSplash) == 0) continue;
    int64_t place[2][kMaxContainers + 1] = {};
    int64_t liquid = 0;
    for (int v = 0; v < 2; ++v) {
      if (v == 1) d->features |= kFeatureSplashGroups;
      static World<Fixed> w;
      ASSERT_EQ(w.Init(*d, g_buffer, sizeof g_buffer), WorldError::kOk) << d->name;
      for (int64_t s = 0; s < Steps(*d); ++s) w.Step();
      const VolumeLedger l = w.Ledger();
      ASSERT_EQ(l.error_ul, 0) << d->name;
      for (int c = 0; c < w.container_count(); ++c) place[v][c] = w.container(c).volume_ul;
      place[v][w.container_count()] = l.ground_ul;
      liquid = l.initial_ul + l.emitted_ul;
    }
    double most = 0;
    for (int c = 0; c <= d->container_count; ++c) {
      const double diff = std::fabs(static_cast<double>(place[1][c] - place[0][c]));
      EXPECT_LE(diff, 0.01 * static_cast<double>(liquid))
          << d->name << " place " << c << ": " << place[0][c] << " vs " << place[1][c] << " uL";
      most = std::max(most, diff);
    }
    printf("%-12s largest difference %6.0f uL = %.2f %% of %.0f mL\n", d->name, most,
           100.0 * most / static_cast<double>(liquid), static_cast<double>(liquid) / 1000.0);
    ++compared;
  }
  EXPECT_GE(compared, 5);
}

TYPED_TEST(SplashGroups, WithTheKnobOffNothingChanges) {
  using R = TypeParam;
  std::unique_ptr<SceneDesc> d = Builtin("lab");
  static World<R> a, b;
  alignas(16) static unsigned char other[1 << 18];
  // No `groups`: no records, not a byte more than a capacity without them.
  WorldCapacity none = World_DefaultCapacity(*d);
  EXPECT_EQ(none.groups, 0);
  ASSERT_EQ(a.Init(*d, g_buffer, sizeof g_buffer), WorldError::kOk);
  EXPECT_EQ(a.params().splash_groups, 0);
  // The knob set without records stays off: the same run to the bit.
  ASSERT_EQ(b.Init(*d, other, sizeof other), WorldError::kOk);
  ModelParams<R> p = b.params();
  p.splash_groups = 1;
  b.SetParams(p);
  EXPECT_EQ(b.params().splash_groups, 0);
  for (int s = 0; s < 240; ++s) a.Step(), b.Step();
  EXPECT_EQ(a.StateHash(), b.StateHash());
  EXPECT_GT(a.droplets_created(), 0);
  // With `groups` the records cost bytes, and turning the knob off runs per droplet.
  d->features |= kFeatureSplashGroups;
  const WorldCapacity with = World_DefaultCapacity(*d);
  EXPECT_EQ(with.groups, 1);
  WorldCapacity without = with;
  without.groups = 0;
  EXPECT_GT(World<R>::BufferBytes(*d, &with), World<R>::BufferBytes(*d, &without));
  ASSERT_EQ(b.Init(*d, other, sizeof other), WorldError::kOk);
  p = b.params();
  p.splash_groups = 0;
  b.SetParams(p);
  for (int s = 0; s < 240; ++s) b.Step();
  EXPECT_EQ(GroupsAlive(b), 0);
  EXPECT_EQ(b.Ledger().error_ul, 0);
}

}  // namespace
}  // namespace test_splash_groups
}  // namespace shizuku
