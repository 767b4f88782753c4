// Dyes (`features = color`, dyes.h): conserved exactly through every transfer, mixed by
// Beer–Lambert, carried by poured liquid. Scenes with other colours, volumes and containers
// than the built-ins, in every scalar type.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "real_names.h"
#include "render_gles/render_dyes.h"
#include "shizuku/dyes.h"
#include "shizuku/scene.h"
#include "shizuku/world.h"

namespace shizuku {
namespace test_dyes {
namespace {

alignas(16) unsigned char g_buffer[4 << 20];

SceneDesc ParseOk(const std::string& text) {
  SceneDesc desc{};
  SceneStatus status{};
  EXPECT_TRUE(Scene_Parse(text.data(), text.size(), "dyes.scene", &desc, &status))
      << status.message << "\n"
      << text;
  return desc;
}

template <class R>
class Dyes : public ::testing::Test {};
using Reals = ::testing::Types<Fixed, float, double>;
TYPED_TEST_SUITE(Dyes, Reals, RealNames);

// Every dye's ledger error is 0 and no place holds a negative amount (or more than its
// volume), checked after every step.
template <class R>
void CheckDyes(const World<R>& w) {
  const DyeState* y = w.dyes();
  ASSERT_NE(y, nullptr);
  const int k = y->count;
  for (int d = 0; d < k; ++d) {
    const DyeLedger l = w.DyeLedgerOf(d);
    ASSERT_EQ(l.error, 0) << "dye " << d << " at step " << w.steps();
    ASSERT_GE(l.ground, 0);
  }
  for (int i = 0; i < w.container_count(); ++i) {
    int64_t sum = 0;
    for (int d = 0; d < k; ++d) {
      const int64_t a = y->container[i * k + d];
      ASSERT_GE(a, 0) << "container " << i << " dye " << d << " at step " << w.steps();
      sum += a;
    }
    // (A concave container's dyes are its parts' and its flows' together: parts.h.)
    ASSERT_LE(sum, w.container(i).volume_ul + w.container(i).flow_ul)
        << "container " << i << " at step " << w.steps();
  }
  auto rows = [&](const int32_t* a, const auto& pool) {
    for (uint16_t s = 1; s <= pool.capacity(); ++s) {
      if (!pool.AliveAt(s)) continue;
      int64_t sum = 0;
      for (int d = 0; d < k; ++d) {
        EXPECT_GE(a[s * k + d], 0);
        sum += a[s * k + d];
      }
      EXPECT_LE(sum, pool.At(s).volume_ul);
    }
  };
  rows(y->particle, w.particles());
  rows(y->droplet, w.droplets());
  rows(y->grain, w.grains());
}

template <class R>
void RunChecked(World<R>& w, int steps) {
  for (int i = 0; i < steps; ++i) {
    w.Step();
    ASSERT_EQ(w.Ledger().error_ul, 0) << "step " << w.steps();
    CheckDyes(w);
    if (::testing::Test::HasFatalFailure()) return;
  }
}

// A glass of `volume` mL of colour `a`, and a tap of colour `b` pouring `poured` mL into it
// (50 mL/s from 20 cm above), then 3 s to settle. `extra`: more [scene] lines.
std::string MixScene(double volume, const char* a, double poured, const char* b,
                     const char* extra = "") {
  char text[2048];
  std::snprintf(text, sizeof text,
                "[scene]\nname = mix\nstep_hz = 60\ngravity = 0 -980.665 0\nground_y = 0\n"
                "seed = 3\nduration = %.3f\nfeatures = color%s\n\n"
                "[container glass]\nshape = cylinder\nradius = 3.5\nheight = 12\nwall = 0.2\n"
                "position = 0 6.2 0\nvolume = %.3f\ncolor = %s 0.4\n\n"
                "[source tap]\nposition = 0 20 0\nrate = 50\nvelocity = 0 0 0\n"
                "color = %s 0.6\nopen = 0-%.3f\n",
                poured / 50.0 + 3.0, extra, volume, a, b, poured / 50.0);
  return text;
}

TYPED_TEST(Dyes, YellowAndBlueInEqualPartsAreGreen) {
  const SceneDesc desc = ParseOk(MixScene(100, "1 0.9 0.1", 100, "0.1 0.2 1"));
  static World<TypeParam> w;
  ASSERT_EQ(w.Init(desc, g_buffer, sizeof g_buffer), WorldError::kOk);
  RunChecked(w, static_cast<int>(desc.duration.e6 * desc.step_hz / 1000000));
  const ContainerState<TypeParam>& glass = w.container(0);
  ASSERT_EQ(glass.volume_ul, 200000);  // nothing missed the glass (no splashes)
  double rgb[3];
  Dyes_Transmittance(*w.dyes(), w.dyes()->container, glass.volume_ul, rgb);
  const double t1[3] = {1, 0.9, 0.1}, t2[3] = {0.1, 0.2, 1};
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(rgb[c], std::sqrt(t1[c] * t2[c]), 0.02) << c;
  std::printf("yellow + blue, 100 + 100 mL: %.4f %.4f %.4f (sqrt: %.4f %.4f %.4f)\n", rgb[0],
              rgb[1], rgb[2], std::sqrt(t1[0] * t2[0]), std::sqrt(t1[1] * t2[1]),
              std::sqrt(t1[2] * t2[2]));
  EXPECT_GT(rgb[1], rgb[0] + 0.1);  // green: more green than red or blue gets through
  EXPECT_GT(rgb[1], rgb[2] + 0.1);
}

// Any ratio: T1^(1-f) T2^f, f the second liquid's share; other colours and volumes.
TYPED_TEST(Dyes, AnyRatioFollowsBeerLambert) {
  struct Case {
    double volume, poured;
    const char *a, *b;
    double ta[3], tb[3];
  };
  const Case cases[] = {
      {150, 50, "0.95 0.3 0.2", "0.3 0.8 0.9", {0.95, 0.3, 0.2}, {0.3, 0.8, 0.9}},
      {40, 160, "0.5 0.5 0.9", "0.9 0.7 0.15", {0.5, 0.5, 0.9}, {0.9, 0.7, 0.15}},
  };
  for (const Case& k : cases) {
    const SceneDesc desc = ParseOk(MixScene(k.volume, k.a, k.poured, k.b));
    static World<TypeParam> w;
    ASSERT_EQ(w.Init(desc, g_buffer, sizeof g_buffer), WorldError::kOk);
    RunChecked(w, static_cast<int>(desc.duration.e6 * desc.step_hz / 1000000));
    const int64_t v = w.container(0).volume_ul;
    ASSERT_EQ(v, static_cast<int64_t>((k.volume + k.poured) * 1000));
    double rgb[3];
    Dyes_Transmittance(*w.dyes(), w.dyes()->container, v, rgb);
    const double f = k.poured / (k.volume + k.poured);
    for (int c = 0; c < 3; ++c) {
      EXPECT_NEAR(rgb[c], std::pow(k.ta[c], 1 - f) * std::pow(k.tb[c], f), 0.02) << c;
    }
  }
}

// A glass of red water tipped into an empty glass: the second holds the same colour, and
// every dye's ledger balances through the pour, its splashes and what misses.
TYPED_TEST(Dyes, PouredLiquidCarriesItsColour) {
  const std::string text =
      "[scene]\nname = pour\nstep_hz = 60\ngravity = 0 -980.665 0\nground_y = 0\nseed = 5\n"
      "duration = 6\nfeatures = color splash\n\n"
      "[container jug]\nshape = frustum\nradius_bottom = 3\nradius_top = 3.6\nheight = 9\n"
      "wall = 0.2\nposition = 7 20 0\nvolume = 180\ncolor = 0.92 0.12 0.08 0.5\nmovable = yes\n\n"
      "[container bowl]\nshape = box\nsize = 14 6 10\nwall = 0.3\nposition = 0 3.3 0\n"
      "volume = 0\ncolor = 1 1 1 0.3\n\n"
      "[track jug]\n0 7 20 0 0 0 0\n1 7 20 0 0 0 0\n2.5 7 20 0 120 0 0\n6 7 20 0 120 0 0\n";
  const SceneDesc desc = ParseOk(text);
  static World<TypeParam> w;
  ASSERT_EQ(w.Init(desc, g_buffer, sizeof g_buffer), WorldError::kOk);
  RunChecked(w, static_cast<int>(desc.duration.e6 * desc.step_hz / 1000000));
  const int64_t got = w.container(1).volume_ul;
  ASSERT_GT(got, 50000);  // most of it arrived
  double rgb[3];
  Dyes_Transmittance(*w.dyes(), w.dyes()->container + w.dyes()->count, got, rgb);
  const double red[3] = {0.92, 0.12, 0.08};
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(rgb[c], red[c], 0.02) << c;
  std::printf("poured %lld uL of red: %.4f %.4f %.4f\n", static_cast<long long>(got), rgb[0],
              rgb[1], rgb[2]);
}

// The conventional model carries the dyes through its particles too; a mixed glass poured
// on, splashing.
TYPED_TEST(Dyes, TheConventionalModelAndSplashesKeepEveryDye) {
  for (const char* extra : {" splash", ""}) {
    std::string text = MixScene(60, "0.7 0.95 0.4", 120, "0.2 0.3 0.95", extra);
    if (std::string(extra).empty()) {
      text.insert(text.find("features"), "model = conventional\nparticles_per_ml = 20\n");
    }
    const SceneDesc desc = ParseOk(text);
    static World<TypeParam> w;
    ASSERT_EQ(w.Init(desc, g_buffer, sizeof g_buffer), WorldError::kOk);
    RunChecked(w, static_cast<int>(desc.duration.e6 * desc.step_hz / 1000000));
    EXPECT_EQ(w.dyes()->count, 2);
  }
}

// Every built-in scene with `color` keeps every dye at every step.
TYPED_TEST(Dyes, EveryBuiltinSceneWithColorKeepsEveryDye) {
  int checked = 0;
  for (int i = 0; i < Scene_BuiltinCount(); ++i) {
    static SceneDesc desc;
    SceneStatus status{};
    ASSERT_TRUE(Scene_LoadBuiltin(Scene_BuiltinName(i), &desc, &status));
    // A scene may list `color` (or `chemistry`, which implies it) and have no dye: ph-lab's
    // water is clear, its colour its indicators'.
    if ((desc.features & kFeatureColor) == 0 || Dyes_Collect(desc, nullptr) == 0) continue;
    static World<TypeParam> w;
    ASSERT_EQ(w.Init(desc, g_buffer, sizeof g_buffer), WorldError::kOk);
    RunChecked(w, static_cast<int>(desc.duration.e6 * desc.step_hz / 1000000));
    ++checked;
  }
  EXPECT_GE(checked, 1);
}

// Scenes without `color` carry no dyes and pay nothing for them; too many colours is one
// clear line from the reader.
TEST(DyesScene, WithoutColorThereAreNoDyesAndTooManyColoursAreRefused) {
  std::string text = MixScene(100, "1 0.9 0.1", 100, "0.1 0.2 1");
  const SceneDesc with = ParseOk(text);
  SceneDesc without = with;
  without.features &= ~static_cast<uint32_t>(kFeatureColor);
  static World<Fixed> w;
  ASSERT_EQ(w.Init(without, g_buffer, sizeof g_buffer), WorldError::kOk);
  EXPECT_EQ(w.dyes(), nullptr);
  const size_t bytes_without = w.memory_bytes();
  ASSERT_EQ(w.Init(with, g_buffer, sizeof g_buffer), WorldError::kOk);
  EXPECT_NE(w.dyes(), nullptr);
  EXPECT_GT(w.memory_bytes(), bytes_without);
  EXPECT_LT(World<Fixed>::BufferBytes(without), World<Fixed>::BufferBytes(with));

  std::string many = text;
  for (int i = 0; i < kMaxDyes; ++i) {
    char extra[256];
    std::snprintf(extra, sizeof extra,
                  "\n[source tap%d]\nposition = %d 30 0\nrate = 10\nvelocity = 0 0 0\n"
                  "color = 0.%d 0.5 0.5 1\n",
                  i, 20 + i, i + 1);
    many += extra;
  }
  SceneDesc desc{};
  SceneStatus status{};
  EXPECT_FALSE(Scene_Parse(many.data(), many.size(), "many.scene", &desc, &status));
  EXPECT_EQ(status.code, SceneError::kTooMany);
  EXPECT_NE(std::string(status.message).find("dyes"), std::string::npos) << status.message;
  EXPECT_EQ(std::string(status.message).find('\n'), std::string::npos);
  std::printf("%s\n", status.message);
}

}  // namespace
}  // namespace test_dyes
}  // namespace shizuku
