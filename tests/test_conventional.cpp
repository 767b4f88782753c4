// The conventional model (MODEL.md §9): N equal particles per mL, the random spread, whole
// conversion at a surface, its quads, and agreement with the key-particle model.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "real_names.h"
#include "shizuku/envelope.h"
#include "shizuku/scene.h"
#include "shizuku/world.h"

namespace shizuku {
namespace test_conventional {
namespace {

alignas(16) unsigned char g_buffer[8 << 20];

template <class R>
class Conventional : public ::testing::Test {};
using Reals = ::testing::Types<Fixed, float, double>;
TYPED_TEST_SUITE(Conventional, Reals, RealNames);

const SceneDesc& Parse(const char* text) {
  static SceneDesc desc;
  SceneStatus status{};
  EXPECT_TRUE(Scene_Parse(text, strlen(text), "conv.scene", &desc, &status)) << status.message;
  return desc;
}

TYPED_TEST(Conventional, OutflowBecomesNEqualParticlesPerMl) {
  using R = TypeParam;
  for (int n : {10, 40}) {
    char text[256];
    snprintf(text, sizeof text,
             "[scene]\nmodel = conventional\nparticles_per_ml = %d\n"
             "[source tap]\nposition = 0 50 0\nrate = 60\nopen = 0-1\n",
             n);
    static World<R> w;
    ASSERT_EQ(w.Init(Parse(text), g_buffer, sizeof g_buffer), WorldError::kOk);
    EXPECT_EQ(w.particles().capacity(), 0);  // no key-particle pools for this model
    for (int i = 0; i < 5; ++i) w.Step();
    // 5 steps of 1000 µL, N per mL: 5 N particles of 1000 / N µL.
    EXPECT_EQ(w.grains().count(), 5 * n);
    for (uint16_t s = 1; s <= w.grains().capacity(); ++s) {
      if (w.grains().AliveAt(s)) {
        ASSERT_EQ(w.grains().At(s).volume_ul, 1000 / n);
      }
    }
    EXPECT_EQ(w.Ledger().falling_ul, 5000);
    EXPECT_EQ(w.Ledger().error_ul, 0);
  }
}

TYPED_TEST(Conventional, RandomSpreadScattersParticlesButConservesVolume) {
  using R = TypeParam;
  static World<R> w;
  ASSERT_EQ(w.Init(Parse("[scene]\nmodel = conventional\n[source tap]\nposition = 0 50 0\n"
                         "rate = 60\nopen = 0-0.016\n"),
                   g_buffer, sizeof g_buffer),
            WorldError::kOk);
  for (int i = 0; i < 10; ++i) w.Step();
  double min_x = 1e9, max_x = -1e9;
  for (uint16_t s = 1; s <= w.grains().capacity(); ++s) {
    if (!w.grains().AliveAt(s)) continue;
    const double x = ToDouble(w.grains().At(s).position.x);
    min_x = x < min_x ? x : min_x;
    max_x = x > max_x ? x : max_x;
  }
  EXPECT_GT(max_x - min_x, 0.005);  // spread
  EXPECT_LT(max_x - min_x, 0.5);    // but small
  for (int i = 0; i < 120; ++i) {
    w.Step();
    ASSERT_EQ(w.Ledger().error_ul, 0);
  }
  EXPECT_EQ(w.ground_ul(), 1000);
}

TYPED_TEST(Conventional, QuadsFaceTheCamera) {
  using R = TypeParam;
  static World<R> w;
  ASSERT_EQ(w.Init(Parse("[scene]\nmodel = conventional\n[source tap]\nposition = 0 50 0\n"
                         "rate = 60\nopen = 0-1\n"),
                   g_buffer, sizeof g_buffer),
            WorldError::kOk);
  for (int i = 0; i < 3; ++i) w.Step();
  static MeshVertex vertices[4096];
  static uint16_t indices[8192];
  MeshBuffer mesh{vertices, indices, 4096, 8192, 0, 0, 0, 0, 0};
  const float right[3] = {1, 0, 0}, up[3] = {0, 1, 0};
  Conventional_BuildQuads(w, right, up, 0.1f, &mesh);
  EXPECT_EQ(mesh.vertex_count, 4u * w.grains().count());
  EXPECT_EQ(mesh.index_count, 6u * w.grains().count());
  EXPECT_FLOAT_EQ(vertices[0].normal[2], 1.0f);  // towards +z, the camera
  EXPECT_NEAR(vertices[2].position[0] - vertices[0].position[0], 0.2f, 1e-5f);
  mesh.vertex_capacity = 8;  // room for two: the rest are counted, not written
  Conventional_BuildQuads(w, right, up, 0.1f, &mesh);
  EXPECT_EQ(mesh.segments_drawn, 2u);
  EXPECT_EQ(mesh.segments_dropped, w.grains().count() - 2u);
}

// Both models deliver the same volumes to the same places, within 1 % of the scene's liquid.
TEST(ConventionalAgreement, EveryBuiltinSceneWithinOnePercent) {
  static SceneDesc desc;
  static World<Fixed> key, conv;
  static unsigned char conv_buffer[8 << 20];
  for (int i = 0; i < Scene_BuiltinCount(); ++i) {
    SceneStatus status{};
    ASSERT_TRUE(Scene_LoadBuiltin(Scene_BuiltinName(i), &desc, &status));
    desc.model = ModelKind::kKey;
    ASSERT_EQ(key.Init(desc, g_buffer, sizeof g_buffer), WorldError::kOk);
    desc.model = ModelKind::kConventional;
    desc.particles_per_ml = 40;
    ASSERT_EQ(conv.Init(desc, conv_buffer, sizeof conv_buffer), WorldError::kOk);
    const int64_t steps = desc.duration.e6 * desc.step_hz / 1000000;
    for (int64_t s = 0; s < steps; ++s) {
      key.Step();
      conv.Step();
      ASSERT_EQ(conv.Ledger().error_ul, 0);
    }
    const VolumeLedger l = key.Ledger();
    const double total = static_cast<double>(l.initial_ul + l.emitted_ul);
    EXPECT_EQ(conv.Ledger().emitted_ul, l.emitted_ul) << Scene_BuiltinName(i);
    for (int c = 0; c < key.container_count(); ++c) {
      const double a = static_cast<double>(key.container(c).volume_ul);
      const double b = static_cast<double>(conv.container(c).volume_ul);
      EXPECT_LE(std::abs(a - b), 0.01 * total)
          << Scene_BuiltinName(i) << " " << key.container(c).name << ": key " << a << " conv " << b;
    }
    const double ga = static_cast<double>(key.ground_ul() + l.droplets_ul + l.falling_ul);
    const double gb = static_cast<double>(conv.ground_ul() + conv.Ledger().falling_ul);
    EXPECT_LE(std::abs(ga - gb), 0.01 * total) << Scene_BuiltinName(i) << " ground";
  }
}

}  // namespace
}  // namespace test_conventional
}  // namespace shizuku
