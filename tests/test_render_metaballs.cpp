// The third way to draw falling liquid (render_frame.h's RenderMetaballs): the conventional
// model's particles as metaballs polygonised by marching cubes, through the falling liquid's
// pass. Headless, as test_render.cpp: the stream is drawn where the quads are, and two golden
// images (tests/golden/lab-metaballs.png, heavy-pour-metaballs.png, 160x120;
// SHIZUKU_UPDATE_GOLDEN=lab-metaballs ctest -R RenderMetaballs rewrites one).
#if SHIZUKU_TEST_RENDER

#include <GLES2/gl2.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "platform/common/png_write.h"
#include "platform/display/display.h"
#include "render_gles/render_frame.h"
#include "render_gles/renderer.h"
#include "shizuku/metaballs.h"
#include "shizuku/scene.h"
#include "shizuku/world.h"

namespace shizuku {
namespace test_render_metaballs {
namespace {

constexpr int kW = 160, kH = 120;

class RenderMetaballsGl : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    PlatformOptions o;
    o.width = kW;
    o.height = kH;
    char error[256];
    ok_ = Platform_OpenSurfaceless(o, &platform_, error, sizeof error);
  }
  static void TearDownTestSuite() {
    if (ok_) platform_.close(&platform_);
    ok_ = false;
  }
  void SetUp() override {
    if (!ok_) GTEST_SKIP() << "no headless EGL display";
  }
  static bool ok_;
  static Platform platform_;
};
bool RenderMetaballsGl::ok_ = false;
Platform RenderMetaballsGl::platform_;

// A scene with the conventional model at N = 40/mL, `seconds` in.
struct ConventionalRun {
  SceneDesc desc;
  World<Fixed> world;
  std::vector<unsigned char> buffer;
  ConventionalRun(const char* scene, double seconds) {
    EXPECT_TRUE(Scene_LoadBuiltin(scene, &desc, nullptr)) << scene;
    desc.model = ModelKind::kConventional;
    desc.particles_per_ml = 40;
    buffer.resize(World<Fixed>::BufferBytes(desc) + 64);
    EXPECT_EQ(world.Init(desc, buffer.data(), buffer.size()), WorldError::kOk);
    for (int i = 0; i < static_cast<int>(seconds * desc.step_hz + 0.5); ++i) world.Step();
  }
};

struct Picture {
  std::vector<uint8_t> rgb = std::vector<uint8_t>(kW * kH * 3);
  RenderStats stats{};
  MetaballStats metaballs{};
};

// The run drawn by the default camera: falling liquid as quads, as metaballs, or not at all.
enum class Falling { kQuads, kMetaballs, kNone };

Picture Draw(ConventionalRun& run, Falling falling) {
  char error[256];
  RenderConfig config = RenderConfig_ForRun(run.desc, RenderRun{});
  config.falling_vertices = kRenderEnvelopeMaxVertices;  // as shizuku-demo sizes it
  config.falling_indices = 6 * kRenderEnvelopeMaxVertices;
  Renderer* r = Renderer_Create(run.desc, config, error, sizeof error);
  Picture p;
  EXPECT_NE(r, nullptr) << error;
  if (r == nullptr) return p;
  Renderer_Layers(r)->envelope = falling != Falling::kNone;
  *Renderer_Camera(r) = Render_DefaultCamera(run.desc, kW, kH);
  MeshBuffer mesh = Renderer_EnvelopeBuffer(r);
  const MetaballDesc desc = Metaballs_DefaultDesc();
  static std::vector<unsigned char> scratch(Metaballs_ScratchBytes<Fixed>(desc));
  RenderMetaballs mb{desc, scratch.data(), scratch.size(), MetaballStats{}};
  static RenderFrame f;
  f = RenderFrame{};
  PuddleState puddle;
  PuddleState_Init(&puddle, run.desc);
  RenderFrame_FromWorld(run.world, &mesh, &puddle, &f, Renderer_Camera(r), nullptr,
                        falling == Falling::kMetaballs ? &mb : nullptr);
  f.selected = -1;
  f.hud = nullptr;
  Renderer_Draw(r, f, kW, kH);
  glFinish();
  EXPECT_EQ(Renderer_GlError(), 0u);
  static uint8_t read[kW * kH * 4];
  EXPECT_TRUE(Platform_ReadRgb(kW, kH, p.rgb.data(), read));
  p.stats = Renderer_Stats(r);
  p.metaballs = mb.stats;
  Renderer_Destroy(r);
  return p;
}

int MaxDiff(const uint8_t* a, const uint8_t* b) {
  int m = 0;
  for (int k = 0; k < 3; ++k) {
    const int d = std::abs(static_cast<int>(a[k]) - b[k]);
    m = d > m ? d : m;
  }
  return m;
}

// Pixels where a and b differ by more than 24 in a channel.
std::vector<bool> Changed(const Picture& a, const Picture& b) {
  std::vector<bool> c(kW * kH);
  for (int i = 0; i < kW * kH; ++i) c[i] = MaxDiff(&a.rgb[i * 3], &b.rgb[i * 3]) > 24;
  return c;
}

// The metaballs are drawn as the closed, lit surface of the stream the quads draw (heavy-pour
// mid-pour: at 160x120 lab's stream is a few pixels wide): nothing dropped, and a good part of
// the pixels the quads cover are covered by it.
TEST_F(RenderMetaballsGl, TheStreamIsDrawnWhereTheQuadsAre) {
  ConventionalRun run("heavy-pour", 3.6);
  const Picture none = Draw(run, Falling::kNone);
  const Picture quads = Draw(run, Falling::kQuads);
  const Picture balls = Draw(run, Falling::kMetaballs);
  EXPECT_GT(balls.metaballs.triangles, 100u);
  EXPECT_EQ(balls.stats.envelope_segments_dropped, 0u);
  EXPECT_GT(balls.stats.envelope_vertices, 0u);
  const std::vector<bool> q = Changed(quads, none), m = Changed(balls, none);
  int nq = 0, both = 0, nm = 0;
  for (int i = 0; i < kW * kH; ++i) {
    nq += q[i];
    nm += m[i];
    both += q[i] && m[i];
  }
  ASSERT_GT(nq, 20);
  EXPECT_GT(nm, nq / 4) << nm << " pixels against the quads' " << nq;
  EXPECT_GT(both, nq / 4) << both << " of the quads' " << nq << " pixels";
}

bool UpdateGolden(const char* name) {
  const char* e = getenv("SHIZUKU_UPDATE_GOLDEN");
  if (e == nullptr || strcmp(e, "0") == 0 || e[0] == 0) return false;
  if (strcmp(e, "1") == 0) return true;
  const std::string list = std::string(",") + e + ",";
  return list.find(std::string(",") + name + ",") != std::string::npos;
}

// lab at 40 % of its duration and heavy-pour mid-pour, the conventional grains as metaballs.
TEST_F(RenderMetaballsGl, GoldenImages) {
  struct Shot {
    const char* image;
    const char* scene;
    double seconds;
  };
  for (const Shot& s :
       {Shot{"lab-metaballs", "lab", 4.8}, Shot{"heavy-pour-metaballs", "heavy-pour", 3.6}}) {
    ConventionalRun run(s.scene, s.seconds);
    const Picture p = Draw(run, Falling::kMetaballs);
    const std::string path = std::string(SHIZUKU_SOURCE_DIR) + "/tests/golden/" + s.image + ".png";
    char error[512];
    if (UpdateGolden(s.image)) {
      ASSERT_TRUE(Png_WriteRgb(path.c_str(), p.rgb.data(), kW, kH, error, sizeof error)) << error;
      printf("wrote %s\n", path.c_str());
      continue;
    }
    static uint8_t golden[kW * kH * 3];
    int gw = 0, gh = 0;
    ASSERT_TRUE(Png_ReadRgb(path.c_str(), golden, sizeof golden, &gw, &gh, error, sizeof error))
        << error << " (SHIZUKU_UPDATE_GOLDEN=" << s.image << " ctest -R RenderMetaballs)";
    ASSERT_EQ(gw, kW);
    ASSERT_EQ(gh, kH);
    int off = 0;
    double sum = 0;
    for (int i = 0; i < kW * kH; ++i) {
      const int d = MaxDiff(&p.rgb[i * 3], &golden[i * 3]);
      off += d > 40;
      sum += d;
    }
    // As test_render.cpp's: another Mesa or CPU may round a little differently at edges.
    EXPECT_LT(off, kW * kH / 100) << s.image << ": " << off << " pixels differ by more than 40";
    EXPECT_LT(sum / (kW * kH), 3.0) << s.image;
    if (off >= kW * kH / 100) {
      const std::string got = std::string(SHIZUKU_BINARY_DIR) + "/golden-" + s.image + ".png";
      Png_WriteRgb(got.c_str(), p.rgb.data(), kW, kH, error, sizeof error);
      ADD_FAILURE() << "this run's picture: " << got;
    }
  }
}

}  // namespace
}  // namespace test_render_metaballs
}  // namespace shizuku

#endif  // SHIZUKU_TEST_RENDER
