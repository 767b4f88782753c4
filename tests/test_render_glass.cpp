// The glass and the passes of a frame (docs/rendering.md "The glass after the liquid"): the
// renderer's pass hook, the fragment counter shizuku-render-bench uses (render_count.h), and
// RenderLayers::glass_after_liquid, which draws each container's liquid before its glass's
// back faces so that the back faces behind the liquid are not shaded. Headless, as
// test_render.cpp.
#if SHIZUKU_TEST_RENDER

#include <GLES2/gl2.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "platform/bench/render_count.h"
#include "platform/common/png_write.h"
#include "platform/display/display.h"
#include "render_gles/render_frame.h"
#include "render_gles/renderer.h"
#include "shizuku/scene.h"
#include "shizuku/world.h"

namespace shizuku {
namespace test_render_glass {
namespace {

constexpr int kW = 320, kH = 240;

class RenderGlass : public ::testing::Test {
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
bool RenderGlass::ok_ = false;
Platform RenderGlass::platform_;

// A scene's world after `seconds`, its renderer and its frame (the default camera, no text).
struct GlassScene {
  SceneDesc desc;
  World<Fixed> world;
  std::vector<unsigned char> buffer;
  Renderer* renderer = nullptr;
  RenderFrame frame{};
  MeshBuffer mesh{};  // the falling liquid's (the frame points at it)
  PuddleState puddle{};
  GlassScene(const char* name, double seconds) {
    EXPECT_TRUE(Scene_LoadBuiltin(name, &desc, nullptr)) << name;
    buffer.resize(World<Fixed>::BufferBytes(desc) + 64);
    EXPECT_EQ(world.Init(desc, buffer.data(), buffer.size()), WorldError::kOk);
    const int steps = static_cast<int>(seconds * desc.step_hz + 0.5);
    for (int i = 0; i < steps; ++i) world.Step();
    char error[256];
    renderer = Renderer_Create(desc, RenderConfig_ForRun(desc, RenderRun{}), error, sizeof error);
    EXPECT_NE(renderer, nullptr) << error;
    if (renderer == nullptr) return;
    *Renderer_Camera(renderer) = Render_DefaultCamera(desc, kW, kH);
    mesh = Renderer_EnvelopeBuffer(renderer);
    PuddleState_Init(&puddle, desc);
    RenderFrame_FromWorld(world, &mesh, &puddle, &frame, Renderer_Camera(renderer));
    frame.selected = -1;
    frame.hud = nullptr;
  }
  ~GlassScene() { Renderer_Destroy(renderer); }
  // The frame drawn and read back (RGB, top row first).
  std::vector<uint8_t> Draw(const RenderLayers& layers) {
    std::vector<uint8_t> rgb(static_cast<size_t>(kW) * kH * 3);
    std::vector<uint8_t> scratch(static_cast<size_t>(kW) * kH * 4);
    *Renderer_Layers(renderer) = layers;
    Renderer_Draw(renderer, frame, kW, kH);
    glFinish();
    EXPECT_EQ(Renderer_GlError(), 0u);
    EXPECT_TRUE(Platform_ReadRgb(kW, kH, rgb.data(), scratch.data()));
    return rgb;
  }
};

int PixelDiff(const std::vector<uint8_t>& a, const std::vector<uint8_t>& b, size_t i) {
  int d = 0;
  for (int k = 0; k < 3; ++k) d = std::max(d, std::abs(a[i * 3 + k] - b[i * 3 + k]));
  return d;
}

RenderLayers GlassAfterLiquid(bool on) {
  RenderLayers l;
  l.glass_after_liquid = on;
  return l;
}

TEST_F(RenderGlass, ThePassHookSeesEveryPassInOrder) {
  GlassScene s("lab", 8.0);  // the beaker pouring into the glass: all three hold liquid
  ASSERT_NE(s.renderer, nullptr);
  struct Log {
    std::string text;
  } log;
  Renderer_SetPassHook(
      s.renderer,
      [](void* user, RenderPass p) {
        static_cast<Log*>(user)->text += std::string(RenderPass_Name(p)) + ",";
      },
      &log);
  for (bool after : {false, true}) {
    log.text.clear();
    s.Draw(GlassAfterLiquid(after));
    const std::string each =
        after ? "liquid,glass back,glass front," : "glass back,liquid,glass front,";
    EXPECT_EQ(log.text, "clear,table,taps,falling,upload," + each + each + each + "end,")
        << (after ? "after the liquid" : "before");
  }
  Renderer_SetPassHook(s.renderer, nullptr, nullptr);
  log.text.clear();
  s.Draw(RenderLayers{});
  EXPECT_EQ(log.text, "");
}

// The counter counts what is drawn: the table drawn as a background covers its pixels once
// each, the frame's count is the sum of its passes' counts, and leaving the glass out takes
// exactly its two passes' fragments away.
TEST_F(RenderGlass, TheFragmentCounterAddsUpThePasses) {
  GlassScene s("lab", 8.0);
  ASSERT_NE(s.renderer, nullptr);
  FragmentCounter counter;
  char error[256];
  if (!FragmentCounter_Init(&counter, kW, kH, error, sizeof error)) GTEST_SKIP() << error;
  auto count = [&](RenderPass only, bool glass, uint64_t* covered) {
    for (int p = 0; p < kRenderPassCount; ++p) {
      counter.counted[p] = only == RenderPass::kEnd || p == static_cast<int>(only);
    }
    RenderLayers l;
    l.glass = glass;
    *Renderer_Layers(s.renderer) = l;
    FragmentCounter_Begin(&counter, s.renderer);
    Renderer_Draw(s.renderer, s.frame, kW, kH);
    return FragmentCounter_End(&counter, s.renderer, covered, nullptr);
  };
  uint64_t covered = 0, table_covered = 0;
  const uint64_t all = count(RenderPass::kEnd, true, &covered);
  const uint64_t table = count(RenderPass::kTable, true, &table_covered);
  EXPECT_TRUE(Renderer_Stats(s.renderer).table_as_background);
  EXPECT_EQ(table, table_covered);  // a background: each pixel once
  EXPECT_GT(table, static_cast<uint64_t>(kW * kH / 4));
  uint64_t sum = 0;
  for (int p = 0; p < kRenderPassCount; ++p)
    sum += count(static_cast<RenderPass>(p), true, nullptr);
  EXPECT_EQ(sum, all);
  const uint64_t glass =
      count(RenderPass::kGlassBack, true, nullptr) + count(RenderPass::kGlassFront, true, nullptr);
  EXPECT_GT(glass, 1000u);
  EXPECT_EQ(count(RenderPass::kEnd, false, nullptr), all - glass);
  EXPECT_LE(covered, static_cast<uint64_t>(kW * kH));
  FragmentCounter_Destroy(&counter);
  EXPECT_EQ(Renderer_GlError(), 0u);
}

// With the liquid first, the back faces behind it are not shaded (fewer fragments where a
// container holds liquid, the same where none does), and the picture changes only where the
// liquid is, by a few levels: the far wall's faint layer seen through the liquid.
TEST_F(RenderGlass, TheLiquidFirstHidesOnlyTheBackFacesBehindIt) {
  struct Case {
    const char* scene;
    double seconds;
  };
  for (const Case& c : {Case{"lab", 8.0}, Case{"heavy-pour", 3.0}, Case{"flask-pour", 3.5}}) {
    GlassScene s(c.scene, c.seconds);
    ASSERT_NE(s.renderer, nullptr);
    const std::vector<uint8_t> before = s.Draw(GlassAfterLiquid(false));
    const std::vector<uint8_t> after = s.Draw(GlassAfterLiquid(true));
    RenderLayers dry = GlassAfterLiquid(false);
    dry.liquid = false;
    const std::vector<uint8_t> without = s.Draw(dry);
    int most = 0, changed = 0, outside = 0, strong = 0;
    for (size_t i = 0; i < static_cast<size_t>(kW) * kH; ++i) {
      const int d = PixelDiff(before, after, i);
      most = std::max(most, d);
      changed += d > 0;
      strong += d > 16;
      // A pixel the liquid does not touch must not change at all.
      if (d > 0 && PixelDiff(before, without, i) == 0) ++outside;
    }
    EXPECT_GT(changed, 0) << c.scene << ": the far wall behind the liquid was still drawn";
    EXPECT_EQ(outside, 0) << c.scene << ": pixels changed where there is no liquid";
    // The layer is faint but for its bright edges (the edge term makes a grazing wall nearly
    // opaque): where such an edge lay behind the liquid a line of pixels changes more.
    EXPECT_LE(most, 48) << c.scene << ": more than a faint layer changed";
    EXPECT_LT(strong, changed / 4 + 1)
        << c.scene << ": " << strong << " of " << changed << " changed pixels by more than 16";
    printf("%s: %d pixels changed (%d by more than 16, at most %d)\n", c.scene, changed, strong,
           most);
    if (HasFailure() || getenv("SHIZUKU_GLASS_PICTURES") != nullptr) {
      char error[256];
      for (int way = 0; way < 2; ++way) {
        const std::string path = std::string(SHIZUKU_BINARY_DIR) + "/glass-" + c.scene +
                                 (way == 0 ? "-before.png" : "-after.png");
        Png_WriteRgb(path.c_str(), (way == 0 ? before : after).data(), kW, kH, error, sizeof error);
        printf("wrote %s\n", path.c_str());
      }
    }

    FragmentCounter counter;
    char error[256];
    if (!FragmentCounter_Init(&counter, kW, kH, error, sizeof error)) GTEST_SKIP() << error;
    for (int p = 0; p < kRenderPassCount; ++p) {
      counter.counted[p] = p == static_cast<int>(RenderPass::kGlassBack);
    }
    uint64_t back[2];
    for (int way = 0; way < 2; ++way) {
      *Renderer_Layers(s.renderer) = GlassAfterLiquid(way == 1);
      FragmentCounter_Begin(&counter, s.renderer);
      Renderer_Draw(s.renderer, s.frame, kW, kH);
      back[way] = FragmentCounter_End(&counter, s.renderer, nullptr, nullptr);
    }
    EXPECT_LT(back[1], back[0] * 9 / 10) << c.scene << ": " << back[1] << " of " << back[0];
    // Without liquid nothing hides the back faces: the same count either way.
    for (int way = 0; way < 2; ++way) {
      RenderLayers l = GlassAfterLiquid(way == 1);
      l.liquid = false;
      *Renderer_Layers(s.renderer) = l;
      FragmentCounter_Begin(&counter, s.renderer);
      Renderer_Draw(s.renderer, s.frame, kW, kH);
      back[way] = FragmentCounter_End(&counter, s.renderer, nullptr, nullptr);
    }
    EXPECT_EQ(back[0], back[1]) << c.scene;
    FragmentCounter_Destroy(&counter);
  }
}

}  // namespace
}  // namespace test_render_glass
}  // namespace shizuku

#endif  // SHIZUKU_TEST_RENDER
