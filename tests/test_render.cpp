// The renderer, headless (EGL surfaceless on Mesa's llvmpipe): pixels of built-in scenes at
// fixed steps, small golden images, and shizuku-demo in a window under Xvfb.
//
// Golden images: tests/golden/<scene>.png, 160x120. After a deliberate change of the
// picture, regenerate them with
//   SHIZUKU_UPDATE_GOLDEN=1 ctest --test-dir build -R Render
// (or only some scenes: SHIZUKU_UPDATE_GOLDEN=slosh,stir) and look at them before committing.
#if SHIZUKU_TEST_RENDER

#include <GLES2/gl2.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "platform/common/png_write.h"
#include "platform/display/display.h"
#include "render_gles/render_frame.h"
#include "render_gles/render_geometry.h"
#include "render_gles/render_surface.h"
#include "render_gles/renderer.h"
#include "shizuku/container.h"
#include "shizuku/scene.h"
#include "shizuku/world.h"
#include "tests/test_files.h"

#if SHIZUKU_TEST_XTEST
#include <X11/Xlib.h>
#include <X11/Xutil.h>
#include <X11/extensions/XTest.h>
#include <X11/keysym.h>
#endif

namespace shizuku {
namespace test_render {
namespace {

constexpr int kMaxW = 320, kMaxH = 240;

// One headless context for the whole suite.
class RenderTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    PlatformOptions o;
    o.width = kMaxW;
    o.height = kMaxH;
    char error[256];
    ok_ = Platform_OpenSurfaceless(o, &platform_, error, sizeof error);
    if (!ok_) why_ = error;
  }
  static void TearDownTestSuite() {
    if (ok_) platform_.close(&platform_);
    ok_ = false;
  }
  void SetUp() override {
    if (!ok_) GTEST_SKIP() << "no headless EGL display: " << why_;
  }
  static bool ok_;
  static std::string why_;
  static Platform platform_;
};
bool RenderTest::ok_ = false;
std::string RenderTest::why_;
Platform RenderTest::platform_;

uint8_t g_scratch[kMaxW * kMaxH * 4];

struct Shot {
  int w, h;
  std::vector<uint8_t> rgb;
  RenderStats stats;
  const uint8_t* At(int x, int y) const { return &rgb[(static_cast<size_t>(y) * w + x) * 3]; }
};

SceneDesc LoadScene(const char* name) {
  SceneDesc d;
  EXPECT_TRUE(Scene_LoadBuiltin(name, &d, nullptr)) << name;
  return d;
}

// Steps a world of `desc` and renders it.
template <class R>
struct Scene {
  SceneDesc desc;
  World<R> world;
  MeshBuffer mesh;
  std::vector<unsigned char> buffer;    // the world's memory (new[]: aligned for any type)
  RenderDyeGrids* dye_grids = nullptr;  // set: the frame passes the core's dye grids
  explicit Scene(const SceneDesc& d, int steps)
      : desc(d), world(), mesh(), buffer(World<R>::BufferBytes(d) + 64) {
    EXPECT_EQ(world.Init(desc, buffer.data(), buffer.size()), WorldError::kOk);
    for (int i = 0; i < steps; ++i) world.Step();
  }
  // `edit` may change the frame before it is drawn.
  Shot Render(int w, int h, const RenderLayers& layers, const Camera* camera = nullptr,
              bool time_falling_pass = false,
              const std::function<void(RenderFrame*)>& edit = nullptr) {
    char error[256];
    Renderer* r =
        Renderer_Create(desc, RenderConfig_ForRun(desc, RenderRun{}), error, sizeof error);
    EXPECT_NE(r, nullptr) << error;
    Shot s{w, h, std::vector<uint8_t>(static_cast<size_t>(w) * h * 3), RenderStats{}};
    if (r == nullptr) return s;
    *Renderer_Layers(r) = layers;
    Renderer_TimeFallingPass(r, time_falling_pass);
    *Renderer_Camera(r) = camera != nullptr ? *camera : Render_DefaultCamera(desc, w, h);
    mesh = Renderer_EnvelopeBuffer(r);
    static RenderFrame f;
    f = RenderFrame{};
    PuddleState puddle;
    PuddleState_Init(&puddle, desc);
    RenderFrame_FromWorld(world, &mesh, &puddle, &f, Renderer_Camera(r), dye_grids);
    f.selected = -1;
    f.hud = nullptr;
    if (edit) edit(&f);
    Renderer_Draw(r, f, w, h);
    glFinish();
    EXPECT_EQ(Renderer_GlError(), 0u);
    EXPECT_TRUE(Platform_ReadRgb(w, h, s.rgb.data(), g_scratch));
    s.stats = Renderer_Stats(r);
    Renderer_Destroy(r);
    return s;
  }
};

int MaxDiff(const uint8_t* a, const uint8_t* b) {
  int m = 0;
  for (int k = 0; k < 3; ++k) m = std::max(m, std::abs(static_cast<int>(a[k]) - b[k]));
  return m;
}

// Largest difference between two shots in the 3x3 pixels about (x, y).
int NearDiff(const Shot& a, const Shot& b, int x, int y) {
  int m = 0;
  for (int dy = -1; dy <= 1; ++dy) {
    for (int dx = -1; dx <= 1; ++dx) {
      const int px = x + dx, py = y + dy;
      if (px < 0 || py < 0 || px >= a.w || py >= a.h) continue;
      m = std::max(m, MaxDiff(a.At(px, py), b.At(px, py)));
    }
  }
  return m;
}

// The mean colour of the pixels where shot a differs from b (by 24 or more in a channel), and
// how many there are: the pixels of the part that b leaves out.
int MeanWhereDifferent(const Shot& a, const Shot& b, double rgb[3]) {
  int n = 0;
  rgb[0] = rgb[1] = rgb[2] = 0;
  for (int y = 0; y < a.h; ++y) {
    for (int x = 0; x < a.w; ++x) {
      if (MaxDiff(a.At(x, y), b.At(x, y)) < 24) continue;
      for (int k = 0; k < 3; ++k) rgb[k] += a.At(x, y)[k];
      ++n;
    }
  }
  for (int k = 0; k < 3; ++k) rgb[k] /= n > 0 ? n : 1;
  return n;
}

int CountDiff(const Shot& a, const Shot& b, int threshold) {
  int n = 0;
  for (int y = 0; y < a.h; ++y) {
    for (int x = 0; x < a.w; ++x) n += MaxDiff(a.At(x, y), b.At(x, y)) > threshold;
  }
  return n;
}

RenderLayers Without(bool RenderLayers::*layer) {
  RenderLayers l;
  l.*layer = false;
  return l;
}

TEST_F(RenderTest, TheStreamIsVisibleBetweenTheSpoutAndTheSurface) {
  // lab at 1 s: the tap (x = 25, y = 40) runs into the tank; the beaker is still at x <= 14.
  Scene<Fixed> s(LoadScene("lab"), 60);
  const Shot with = s.Render(kMaxW, kMaxH, RenderLayers{});
  const Shot without = s.Render(kMaxW, kMaxH, Without(&RenderLayers::envelope));
  EXPECT_GT(with.stats.envelope_vertices, 0u);
  const Camera cam = Render_DefaultCamera(s.desc, kMaxW, kMaxH);
  const double surface =
      ToDouble(s.world.container(2).pose.position.y + s.world.container(2).level);
  int seen = 0, samples = 0;
  for (double y = 38; y > surface + 1.5; y -= (38 - surface) / 12) {
    float px = 0, py = 0;
    ASSERT_TRUE(Camera_Project(cam, V3{25, static_cast<float>(y), 0}, kMaxW, kMaxH, &px, &py));
    ++samples;
    const int d = NearDiff(with, without, static_cast<int>(px), static_cast<int>(py));
    seen += d > 24;
  }
  EXPECT_GE(samples, 10);
  EXPECT_GE(seen, samples - 1) << seen << " of " << samples << " points on the stream's line";
  // Away from the stream nothing changes: the same line 8 cm to the left.
  int elsewhere = 0;
  for (double y = 38; y > 20; y -= 2) {
    float px = 0, py = 0;
    Camera_Project(cam, V3{17, static_cast<float>(y), 0}, kMaxW, kMaxH, &px, &py);
    elsewhere += NearDiff(with, without, static_cast<int>(px), static_cast<int>(py)) > 24;
  }
  EXPECT_EQ(elsewhere, 0);
}

TEST_F(RenderTest, LiquidInATiltedContainerLiesFlatInTheWorld) {
  // spill-tilt at 3 s: the beaker is tipped 40 degrees about z. Looked at level with the
  // liquid's surface, a horizontal surface is seen edge-on, on the picture's middle row: the
  // top edge of the liquid is that row across the liquid's whole width.
  Scene<Fixed> s(LoadScene("spill-tilt"), 180);
  const ContainerState<Fixed>& c = s.world.container(0);
  ASSERT_GT(Angle_ToDegrees(c.pose.theta), 35.0);
  ASSERT_GT(c.volume_ul, 100000);
  const float surface = static_cast<float>(ToDouble(c.pose.position.y + c.level));
  Camera cam{};
  cam.eye = {0, surface, 40};
  cam.target = {0, surface, 0};
  cam.up = {0, 1, 0};
  cam.fov_y = 0.7f;
  cam.aspect = static_cast<float>(kMaxW) / kMaxH;
  cam.z_near = 1;
  cam.z_far = 500;
  RenderLayers no_glass;
  no_glass.glass = false;
  no_glass.table = false;
  const Shot with = s.Render(kMaxW, kMaxH, no_glass, &cam);
  RenderLayers nothing = no_glass;
  nothing.liquid = false;
  const Shot without = s.Render(kMaxW, kMaxH, nothing, &cam);
  // Where the flat top is, from the liquid mesh: its cap vertices (normal = up) in the world.
  static LiquidSolid solid;
  static LiquidClipScratch scratch;
  static MeshVertex mesh[kRenderLiquidVertices];
  LiquidSolid_Build(ContainerGeom_FromDesc(s.desc.containers[0]), kRenderSectors, &solid);
  const V3 up = Render_ToV3(c.up_local);
  const LiquidClipInfo info = Liquid_Clip(solid, up, static_cast<float>(ToDouble(c.level)),
                                          &scratch, mesh, kRenderLiquidVertices);
  ASSERT_EQ(info.cap_loops, 1u);
  float cap_lo = 1e9f, cap_hi = -1e9f;
  for (uint32_t i = 0; i < info.vertices; ++i) {
    const V3 n{mesh[i].normal[0], mesh[i].normal[1], mesh[i].normal[2]};
    if (V3_Dot(n, up) < 0.999f) continue;
    const V3 p{mesh[i].position[0], mesh[i].position[1], mesh[i].position[2]};
    const V3 world = Render_ToV3(c.pose.position) + Render_ToV3(c.rotation.c0) * p.x +
                     Render_ToV3(c.rotation.c1) * p.y + Render_ToV3(c.rotation.c2) * p.z;
    EXPECT_NEAR(world.y, surface, 1e-3);  // the cap is level in the world
    float px = 0, py = 0;
    ASSERT_TRUE(Camera_Project(cam, world, kMaxW, kMaxH, &px, &py));
    cap_lo = std::min(cap_lo, px), cap_hi = std::max(cap_hi, px);
  }
  ASSERT_GT(cap_hi - cap_lo, 40) << "the flat top should span many columns";
  // In the picture: over the flat top's columns the liquid's top edge is one row, the middle
  // one (where a level plane through the eye is seen).
  std::vector<int> tops;
  for (int x = static_cast<int>(cap_lo) + 2; x < static_cast<int>(cap_hi) - 2; ++x) {
    int top = -1;
    for (int y = 0; y < kMaxH && top < 0; ++y) {
      if (MaxDiff(with.At(x, y), without.At(x, y)) > 16) top = y;
    }
    tops.push_back(top);
  }
  const int lo = *std::min_element(tops.begin(), tops.end());
  const int hi = *std::max_element(tops.begin(), tops.end());
  EXPECT_GE(lo, 0) << "a column over the flat top without liquid";
  EXPECT_LE(hi - lo, 1) << "top edge spans rows " << lo << ".." << hi;
  EXPECT_NEAR((lo + hi) / 2.0, kMaxH / 2.0, 1.5);
  // The container itself is tipped: its glass's top edge is not level.
  RenderLayers glass_only = nothing;
  glass_only.glass = true;
  const Shot glass = s.Render(kMaxW, kMaxH, glass_only, &cam);
  int first = -1, first_top = 0, last_top = 0;
  for (int x = 0; x < kMaxW; ++x) {
    for (int y = 0; y < kMaxH; ++y) {
      if (MaxDiff(glass.At(x, y), without.At(x, y)) > 8) {
        if (first < 0) first = x, first_top = y;
        last_top = y;
        break;
      }
    }
  }
  ASSERT_GE(first, 0);
  EXPECT_GT(std::abs(first_top - last_top), 20) << "the glass should look tipped";
}

TEST_F(RenderTest, AnEmptyContainerShowsNoLiquidAndAFilledOneDoes) {
  const SceneDesc desc = LoadScene("tap-cup");
  RenderLayers no_liquid;
  no_liquid.liquid = false;
  {
    Scene<Fixed> s(desc, 0);  // the cup is empty at the start
    ASSERT_EQ(s.world.container(0).volume_ul, 0);
    const Shot a = s.Render(kMaxW, kMaxH, RenderLayers{});
    const Shot b = s.Render(kMaxW, kMaxH, no_liquid);
    EXPECT_EQ(CountDiff(a, b, 0), 0);
    EXPECT_EQ(a.stats.liquid_vertices, 0u);
  }
  {
    Scene<Fixed> s(desc, 6 * 60);  // 150 mL in it
    ASSERT_GT(s.world.container(0).volume_ul, 100000);
    const Shot a = s.Render(kMaxW, kMaxH, RenderLayers{});
    const Shot b = s.Render(kMaxW, kMaxH, no_liquid);
    EXPECT_GT(CountDiff(a, b, 16), 300);
    EXPECT_GT(a.stats.liquid_vertices, 0u);
  }
}

// With `color`, a container's liquid is drawn in its mean mixture's colour: a glass of
// yellow water with as much blue poured in is green on screen (the palette alone, without
// dyes, draws it in the tap's blue).
TEST_F(RenderTest, AGlassOfYellowAndBlueIsDrawnGreen) {
  const std::string text =
      "[scene]\nname = mix\nstep_hz = 60\ngravity = 0 -980.665 0\nground_y = 0\nseed = 3\n"
      "duration = 5\nfeatures = color\n\n"
      "[container glass]\nshape = cylinder\nradius = 3.5\nheight = 12\nwall = 0.2\n"
      "position = 0 6.2 0\nvolume = 100\ncolor = 1 0.9 0.1 0.4\n\n"
      "[source tap]\nposition = 0 20 0\nrate = 50\nvelocity = 0 0 0\ncolor = 0.1 0.2 1 0.6\n"
      "open = 0-2\n";
  SceneDesc dyed{};
  SceneStatus status{};
  ASSERT_TRUE(Scene_Parse(text.data(), text.size(), "mix.scene", &dyed, &status)) << status.message;
  SceneDesc plain = dyed;
  plain.features &= ~static_cast<uint32_t>(kFeatureColor);
  RenderLayers no_liquid;
  no_liquid.liquid = false;
  auto liquid_mean = [&](const SceneDesc& d, double rgb[3]) {
    Scene<Fixed> s(d, 5 * 60);
    EXPECT_EQ(s.world.container(0).volume_ul, 200000);
    const Shot a = s.Render(kMaxW, kMaxH, RenderLayers{});
    const Shot b = s.Render(kMaxW, kMaxH, no_liquid);
    return MeanWhereDifferent(a, b, rgb);  // the liquid's pixels
  };
  double green[3], blue[3];
  ASSERT_GT(liquid_mean(dyed, green), 300);
  ASSERT_GT(liquid_mean(plain, blue), 300);
  std::printf("liquid pixels' mean: with dyes %.0f %.0f %.0f, without %.0f %.0f %.0f\n", green[0],
              green[1], green[2], blue[0], blue[1], blue[2]);
  EXPECT_GT(green[1], green[0] + 10);
  EXPECT_GT(green[1], green[2] + 10);
  EXPECT_GT(blue[2], blue[1] + 10);  // the palette's tap colour
}

// Falling liquid is drawn in its particles' colour: green water poured from a glass that a
// blue tap filled over yellow (the palette alone draws every stream in the taps' blue).
TEST_F(RenderTest, AStreamOfGreenWaterIsDrawnGreen) {
  const std::string text =
      "[scene]\nname = pour\nstep_hz = 60\ngravity = 0 -980.665 0\nground_y = 0\nseed = 3\n"
      "duration = 6\nfeatures = color\n\n"
      "[container glass]\nshape = cylinder\nradius = 3\nheight = 9\nwall = 0.2\n"
      "position = 0 18 0\nvolume = 80\ncolor = 1 0.9 0.1 0.4\nmovable = yes\n\n"
      "[container bowl]\nshape = box\nsize = 16 5 10\nwall = 0.3\nposition = -6 2.8 0\n"
      "volume = 0\ncolor = 1 1 1 0.3\n\n"
      "[source tap]\nposition = 0 34 0\nrate = 40\nvelocity = 0 0 0\ncolor = 0.1 0.2 1 0.6\n"
      "open = 0-2\n\n"
      "[track glass]\n0 0 18 0 0 0 0\n3 0 18 0 0 0 0\n4 0 18 0 115 0 0\n6 0 18 0 115 0 0\n";
  SceneDesc dyed{};
  SceneStatus status{};
  ASSERT_TRUE(Scene_Parse(text.data(), text.size(), "pour.scene", &dyed, &status))
      << status.message;
  SceneDesc plain = dyed;
  plain.features &= ~static_cast<uint32_t>(kFeatureColor);
  auto falling_mean = [&](const SceneDesc& d, double rgb[3]) {
    Scene<Fixed> s(d, static_cast<int>(3.6 * 60));  // the glass is pouring
    EXPECT_GT(s.world.Ledger().falling_ul, 5000);
    const Shot a = s.Render(kMaxW, kMaxH, RenderLayers{});
    const Shot b = s.Render(kMaxW, kMaxH, Without(&RenderLayers::envelope));
    return MeanWhereDifferent(a, b, rgb);  // the stream's pixels
  };
  double green[3], blue[3];
  ASSERT_GT(falling_mean(dyed, green), 40);
  ASSERT_GT(falling_mean(plain, blue), 40);
  std::printf("stream pixels' mean: with dyes %.0f %.0f %.0f, without %.0f %.0f %.0f\n", green[0],
              green[1], green[2], blue[0], blue[1], blue[2]);
  EXPECT_GT(green[1], green[2] + 10);
  EXPECT_GT(blue[2], blue[1] + 10);
}

// With dyes the spilled puddle is drawn in the mixture that was spilled (the ground's dye
// amounts), not the palette's (the taps' mean, here of a yellow and a blue one): a yellow tap
// running onto the table makes a yellow puddle.
TEST_F(RenderTest, APuddleOfYellowIsDrawnYellow) {
  const std::string text =
      "[scene]\nname = spill\nduration = 3\nfeatures = color\n\n"
      "[container cup]\nshape = cylinder\nradius = 3\nheight = 6\nposition = 12 3.2 0\n"
      "volume = 50\ncolor = 0.2 0.4 1 0.4\n\n"
      "[source tap]\nposition = 0 12 0\nrate = 60\ncolor = 1 0.85 0.1 0.6\nopen = 0-2\n\n"
      "[source ink]\nposition = 12 14 0\nrate = 20\ncolor = 0.2 0.4 1 0.6\nopen = 0-2\n";
  SceneDesc desc{};
  SceneStatus status{};
  ASSERT_TRUE(Scene_Parse(text.data(), text.size(), "spill.scene", &desc, &status))
      << status.message;
  Scene<Fixed> s(desc, 150);
  ASSERT_GT(s.world.ground_ul(), 50000);
  const Shot with = s.Render(kMaxW, kMaxH, Without(&RenderLayers::envelope));
  RenderLayers none = Without(&RenderLayers::envelope);
  none.puddle = false;
  const Shot without = s.Render(kMaxW, kMaxH, none);
  double rgb[3];
  ASSERT_GT(MeanWhereDifferent(with, without, rgb), 40);
  std::printf("puddle pixels' mean: %.0f %.0f %.0f\n", rgb[0], rgb[1], rgb[2]);
  EXPECT_GT(rgb[0], rgb[2] + 30);
  EXPECT_GT(rgb[1], rgb[2] + 20);
}

// ---- dye textures (docs/rendering.md "Dye textures"), from synthetic grids -------------------

// A `color` scene of glasses side by side (x = -spacing ... +spacing about 0), each holding
// `volume` mL of clear-looking water; `shape` is a container's shape lines.
SceneDesc DyeScene(const std::vector<std::string>& shapes, double volume, double spacing) {
  std::string text =
      "[scene]\nname = dyes\nstep_hz = 60\ngravity = 0 -980.665 0\nground_y = 0\nseed = 3\n"
      "duration = 1\nfeatures = color\n";
  for (size_t k = 0; k < shapes.size(); ++k) {
    const double x =
        (static_cast<double>(k) - 0.5 * static_cast<double>(shapes.size() - 1)) * spacing;
    char head[256];
    snprintf(head, sizeof head,
             "\n[container c%zu]\n%s\nwall = 0.2\nposition = %.2f 6.2 0\nvolume = %.1f\n"
             "color = 0.8 0.9 1 0.4\n",
             k, shapes[k].c_str(), x, volume);
    text += head;
  }
  SceneDesc d{};
  SceneStatus status{};
  EXPECT_TRUE(Scene_Parse(text.data(), text.size(), "dyes.scene", &d, &status)) << status.message;
  return d;
}

Rgba TestColour(double r, double g, double b) {
  auto e6 = [](double v) { return Dec{static_cast<int64_t>(v * 1e6 + 0.5)}; };
  return Rgba{e6(r), e6(g), e6(b), e6(1)};
}

// A synthetic dye grid of two dyes (0 blue 0.1 0.2 1, 1 yellow 1 0.9 0.1, each the 1-cm
// transmittance of its own liquid) over a round container of inner radius `radius`: n x n
// columns, the concentrations from `conc(x, z, layer, c)`; columns whose centre is outside
// the radius are dry. Dyes_GridAbsorbance makes the absorbances, as the frame's filling does.
struct TestDyeGrid {
  int n, layers;
  float cell;
  float absorbance[kRenderDyeGridFloats];
  TestDyeGrid(int n_, int layers_, float radius,
              const std::function<void(float x, float z, int layer, float* c)>& conc)
      : n(n_), layers(layers_), cell(2 * radius / static_cast<float>(n_)), absorbance() {
    DyeState dyes{};
    dyes.count = 2;
    dyes.color[0] = TestColour(0.1, 0.2, 1);
    dyes.color[1] = TestColour(1, 0.9, 0.1);
    std::vector<float> c(static_cast<size_t>(n * n * layers * 2), 0.0f);
    std::vector<uint8_t> wet(static_cast<size_t>(n * n), 0);
    for (int j = 0; j < n; ++j) {
      for (int i = 0; i < n; ++i) {
        const float x = (static_cast<float>(i) + 0.5f - 0.5f * static_cast<float>(n)) * cell;
        const float z = (static_cast<float>(j) + 0.5f - 0.5f * static_cast<float>(n)) * cell;
        wet[static_cast<size_t>(j * n + i)] = x * x + z * z <= radius * radius;
        if (!wet[static_cast<size_t>(j * n + i)]) continue;  // a dry column holds no dye
        for (int l = 0; l < layers; ++l) conc(x, z, l, &c[((l * n + j) * n + i) * 2]);
      }
    }
    Dyes_GridAbsorbance(dyes, c.data(), wet.data(), n, layers, absorbance);
  }
  void Apply(RenderContainer* rc, uint32_t version) const {
    rc->dye_absorbance = absorbance;
    rc->dye_n = n;
    rc->dye_layers = layers;
    rc->dye_cell_x = rc->dye_cell_z = cell;
    rc->dye_version = version;
  }
};

// The mean colour of the pixels where a differs from b (by 24 or more: the part b leaves
// out) within columns [x0, x1); how many there are.
int MeanWhereDifferentIn(const Shot& a, const Shot& b, int x0, int x1, int y0, int y1,
                         double rgb[3]) {
  int n = 0;
  rgb[0] = rgb[1] = rgb[2] = 0;
  for (int y = std::max(y0, 0); y < std::min(y1, a.h); ++y) {
    for (int x = std::max(x0, 0); x < std::min(x1, a.w); ++x) {
      if (MaxDiff(a.At(x, y), b.At(x, y)) < 24) continue;
      for (int k = 0; k < 3; ++k) rgb[k] += a.At(x, y)[k];
      ++n;
    }
  }
  for (int k = 0; k < 3; ++k) rgb[k] /= n > 0 ? n : 1;
  return n;
}

// Falling liquid in its particles' colours (docs/rendering.md "Falling liquid in its
// particles' colour"): a yellow tap and a blue tap side by side into one box draw a yellow
// stream on the left and a blue one on the right, in both models. The mean mixture of all
// that is in the air (the frame built without a RenderDyeGrids) draws both in one colour.
TEST_F(RenderTest, TwoStreamsAreDrawnEachInItsOwnColour) {
  const std::string text =
      "[scene]\nname = two-taps\nstep_hz = 60\ngravity = 0 -980.665 0\nground_y = 0\nseed = 3\n"
      "duration = 4\nfeatures = color\n\n"
      "[container box]\nshape = box\nsize = 30 6 12\nwall = 0.3\nposition = 0 3.3 0\n"
      "volume = 0\ncolor = 1 1 1 0.3\n\n"
      "[source yellow]\nposition = -7 30 0\nrate = 40\nvelocity = 0 0 0\n"
      "color = 1 0.9 0.1 0.6\nopen = 0-4\n\n"
      "[source blue]\nposition = 7 30 0\nrate = 40\nvelocity = 0 0 0\ncolor = 0.1 0.2 1 0.6\n"
      "open = 0-4\n";
  SceneDesc desc{};
  SceneStatus status{};
  ASSERT_TRUE(Scene_Parse(text.data(), text.size(), "two-taps.scene", &desc, &status))
      << status.message;
  static RenderDyeGrids grids;
  for (const ModelKind model : {ModelKind::kKey, ModelKind::kConventional}) {
    SceneDesc d = desc;
    d.model = model;
    Scene<Fixed> s(d, 60);  // 1 s: both streams run into the box
    ASSERT_GT(s.world.Ledger().falling_ul, 5000);
    const Camera cam = Render_DefaultCamera(d, kMaxW, kMaxH);
    float mid = 0, py = 0;
    ASSERT_TRUE(Camera_Project(cam, V3{0, 15, 0}, kMaxW, kMaxH, &mid, &py));
    const int split = static_cast<int>(mid);
    // The streams' pixels left and right of the middle, each side's mean colour.
    auto streams = [&](RenderDyeGrids* g, double left[3], double right[3], RenderStats* stats) {
      s.dye_grids = g;
      const Shot a = s.Render(kMaxW, kMaxH, RenderLayers{});
      const Shot b = s.Render(kMaxW, kMaxH, Without(&RenderLayers::envelope));
      *stats = a.stats;
      const int nl = MeanWhereDifferentIn(a, b, 0, split - 2, 0, kMaxH, left);
      const int nr = MeanWhereDifferentIn(a, b, split + 2, kMaxW, 0, kMaxH, right);
      return std::min(nl, nr);
    };
    double left[3], right[3], mean_left[3], mean_right[3];
    RenderStats own{}, mean{};
    ASSERT_GT(streams(&grids, left, right, &own), 30);
    ASSERT_GT(streams(nullptr, mean_left, mean_right, &mean), 30);
    std::printf(
        "%s: streams' pixels left %.0f %.0f %.0f, right %.0f %.0f %.0f; in the mean "
        "mixture left %.0f %.0f %.0f, right %.0f %.0f %.0f\n",
        model == ModelKind::kKey ? "key" : "conventional", left[0], left[1], left[2], right[0],
        right[1], right[2], mean_left[0], mean_left[1], mean_left[2], mean_right[0], mean_right[1],
        mean_right[2]);
    EXPECT_TRUE(own.falling_per_particle);
    EXPECT_FALSE(mean.falling_per_particle);
    EXPECT_EQ(own.draw_calls, mean.draw_calls);  // no draw call added
    // Yellow on the left, blue on the right.
    EXPECT_GT(left[0], left[2] + 30);
    EXPECT_GT(left[1], left[2] + 30);
    EXPECT_GT(right[2], right[0] + 30);
    // One colour for both in the mean: their sides differ by far less than the two colours.
    EXPECT_LT(std::fabs((mean_left[2] - mean_left[0]) - (mean_right[2] - mean_right[0])), 30);
  }
}

TEST(RenderDyes, DryColumnsTakeTheNearestWetColumnsDye) {
  // Blue on the local -x half, yellow on +x: every column, wet or dry, shows the dye of its
  // side (the dry corners copy the nearest wet column), and each layer its own.
  const TestDyeGrid g(8, 2, 3.0f, [](float x, float, int layer, float* c) {
    c[0] = x < 0 ? (layer == 0 ? 1.0f : 0.5f) : 0.0f;
    c[1] = x < 0 ? 0.0f : 1.0f;
  });
  const float blue_r = -std::log(0.1f), yellow_b = -std::log(0.1f);
  for (int j = 0; j < 8; ++j) {
    for (int i = 0; i < 8; ++i) {
      const float* top = &g.absorbance[(j * 8 + i) * 3];
      const float* low = &g.absorbance[(64 + j * 8 + i) * 3];
      if (i < 4) {
        EXPECT_NEAR(top[0], blue_r, 1e-4) << i << " " << j;
        EXPECT_NEAR(top[2], 0.0f, 1e-6);
        EXPECT_NEAR(low[0], 0.5f * blue_r, 1e-4);
      } else {
        EXPECT_NEAR(top[2], yellow_b, 1e-4) << i << " " << j;
        EXPECT_NEAR(top[0], 0.0f, 1e-6);
        EXPECT_NEAR(low[2], yellow_b, 1e-4);
      }
    }
  }
  // Nothing wet: clear.
  DyeState dyes{};
  dyes.count = 1;
  dyes.color[0] = TestColour(0.1, 0.2, 1);
  const float c[4] = {1, 1, 1, 1};
  const uint8_t dry[4] = {0, 0, 0, 0};
  float out[12];
  Dyes_GridAbsorbance(dyes, c, dry, 2, 1, out);
  for (float v : out) EXPECT_EQ(v, 0.0f);
}

TEST_F(RenderTest, ADyeGridIsDrawnWhereItsDyeIs) {
  // A glass whose grid holds blue on its local -x half and yellow on +x: the liquid's pixels
  // left of the axis (the camera looks from +z) are bluer than those right of it.
  const SceneDesc desc = DyeScene({"shape = cylinder\nradius = 3.5\nheight = 12"}, 250, 0);
  Scene<Fixed> s(desc, 0);
  const TestDyeGrid grid(8, 2, 3.5f, [](float x, float, int, float* c) {
    c[0] = x < 0 ? 1.0f : 0.0f;
    c[1] = x < 0 ? 0.0f : 1.0f;
  });
  RenderLayers no_liquid;
  no_liquid.liquid = false;
  const auto with_grid = [&](RenderFrame* f) { grid.Apply(&f->containers[0], 1); };
  const Shot a = s.Render(kMaxW, kMaxH, RenderLayers{}, nullptr, false, with_grid);
  const Shot b = s.Render(kMaxW, kMaxH, no_liquid, nullptr, false, with_grid);
  const Shot plain = s.Render(kMaxW, kMaxH, RenderLayers{});
  EXPECT_EQ(a.stats.dye_grids_drawn, 1);
  EXPECT_EQ(a.stats.texture_uploads, 1);
  EXPECT_EQ(plain.stats.dye_grids_drawn, 0);
  EXPECT_EQ(plain.stats.texture_uploads, 0);
  EXPECT_EQ(a.stats.draw_calls, plain.stats.draw_calls);
  const Camera cam = Render_DefaultCamera(desc, kMaxW, kMaxH);
  float cx = 0, cy = 0;
  ASSERT_TRUE(Camera_Project(cam, V3{0, 6.2f, 0}, kMaxW, kMaxH, &cx, &cy));
  const int mid = static_cast<int>(cx);
  double left[3], right[3];
  ASSERT_GT(MeanWhereDifferentIn(a, b, 0, mid - 3, 0, kMaxH, left), 150);
  ASSERT_GT(MeanWhereDifferentIn(a, b, mid + 3, kMaxW, 0, kMaxH, right), 150);
  std::printf("liquid left of the axis %.0f %.0f %.0f, right %.0f %.0f %.0f\n", left[0], left[1],
              left[2], right[0], right[1], right[2]);
  EXPECT_GT(left[2] - left[0], right[2] - right[0] + 40);  // blue against yellow
  EXPECT_GT(left[2], left[0] + 30);
  EXPECT_GT(right[0], right[2] + 30);
  EXPECT_GT(right[1], right[2] + 20);
}

TEST_F(RenderTest, AUniformGridOfYellowAndBlueIsDrawnGreen) {
  // As AGlassOfYellowAndBlueIsDrawnGreen with the core's grid: half each, every column and
  // layer. Beer-Lambert over the view's path keeps it green (the path is clamped, so that a
  // whole glass of strong dyes is not drawn black).
  const SceneDesc desc = DyeScene({"shape = cylinder\nradius = 3.5\nheight = 12"}, 200, 0);
  Scene<Fixed> s(desc, 0);
  const TestDyeGrid grid(8, 2, 3.5f, [](float, float, int, float* c) { c[0] = c[1] = 0.5f; });
  RenderLayers no_liquid;
  no_liquid.liquid = false;
  const auto with_grid = [&](RenderFrame* f) { grid.Apply(&f->containers[0], 7); };
  const Shot a = s.Render(kMaxW, kMaxH, RenderLayers{}, nullptr, false, with_grid);
  const Shot b = s.Render(kMaxW, kMaxH, no_liquid, nullptr, false, with_grid);
  double green[3];
  ASSERT_GT(MeanWhereDifferent(a, b, green), 300);
  std::printf("liquid pixels' mean %.0f %.0f %.0f\n", green[0], green[1], green[2]);
  EXPECT_GT(green[1], green[0] + 10);
  EXPECT_GT(green[1], green[2] + 10);
}

TEST_F(RenderTest, DyeTexturesAreUploadedOnlyWhenTheirVersionChanges) {
  const std::string glass = "shape = cylinder\nradius = 2.5\nheight = 10";
  const SceneDesc desc = DyeScene({glass, glass, glass}, 120, 7);
  Scene<Fixed> s(desc, 0);
  const TestDyeGrid grid(6, 3, 2.5f, [](float x, float z, int layer, float* c) {
    c[0] = x < 0 ? 1.0f : 0.2f * static_cast<float>(layer);
    c[1] = z < 0 ? 0.5f : 0.0f;
  });
  char error[256];
  Renderer* r = Renderer_Create(desc, RenderConfig_ForRun(desc, RenderRun{}), error, sizeof error);
  ASSERT_NE(r, nullptr) << error;
  *Renderer_Camera(r) = Render_DefaultCamera(desc, kMaxW, kMaxH);
  static RenderFrame f;
  f = RenderFrame{};
  RenderFrame_FromWorld(s.world, nullptr, nullptr, &f);
  f.selected = -1;
  for (int i = 0; i < 3; ++i) grid.Apply(&f.containers[i], 1);
  std::vector<uint8_t> first(kMaxW * kMaxH * 3), again(kMaxW * kMaxH * 3);
  Renderer_Draw(r, f, kMaxW, kMaxH);
  EXPECT_EQ(Renderer_Stats(r).texture_uploads, 3);
  EXPECT_EQ(Renderer_Stats(r).dye_grids_drawn, 3);
  ASSERT_TRUE(Platform_ReadRgb(kMaxW, kMaxH, first.data(), g_scratch));
  Renderer_Draw(r, f, kMaxW, kMaxH);  // the same versions: nothing to upload
  EXPECT_EQ(Renderer_Stats(r).texture_uploads, 0);
  EXPECT_EQ(Renderer_Stats(r).dye_grids_drawn, 3);
  ASSERT_TRUE(Platform_ReadRgb(kMaxW, kMaxH, again.data(), g_scratch));
  EXPECT_EQ(first, again);
  f.containers[1].dye_version = 2;  // one grid changed
  Renderer_Draw(r, f, kMaxW, kMaxH);
  EXPECT_EQ(Renderer_Stats(r).texture_uploads, 1);
  Renderer_Draw(r, f, kMaxW, kMaxH);
  EXPECT_EQ(Renderer_Stats(r).texture_uploads, 0);
  f.containers[0].dye_layers = 2;  // a grid of another size is uploaded too
  Renderer_Draw(r, f, kMaxW, kMaxH);
  EXPECT_EQ(Renderer_Stats(r).texture_uploads, 1);
  f.containers[2].volume_ml = 0;  // no liquid: nothing drawn, nothing uploaded
  f.containers[2].dye_version = 9;
  Renderer_Draw(r, f, kMaxW, kMaxH);
  EXPECT_EQ(Renderer_Stats(r).texture_uploads, 0);
  EXPECT_EQ(Renderer_Stats(r).dye_grids_drawn, 2);
  for (int i = 0; i < 3; ++i) f.containers[i].dye_absorbance = nullptr;  // no grids
  Renderer_Draw(r, f, kMaxW, kMaxH);
  EXPECT_EQ(Renderer_Stats(r).texture_uploads, 0);
  EXPECT_EQ(Renderer_Stats(r).dye_grids_drawn, 0);
  glFinish();
  EXPECT_EQ(Renderer_GlError(), 0u);
  Renderer_Destroy(r);
  // A scene without `color` has no dye textures: a grid in its frame is not drawn.
  SceneDesc plain = desc;
  plain.features &= ~static_cast<uint32_t>(kFeatureColor);
  r = Renderer_Create(plain, RenderConfig_ForRun(plain, RenderRun{}), error, sizeof error);
  ASSERT_NE(r, nullptr) << error;
  for (int i = 0; i < 3; ++i) grid.Apply(&f.containers[i], 1);
  f.containers[2].volume_ml = 1;
  Renderer_Draw(r, f, kMaxW, kMaxH);
  EXPECT_EQ(Renderer_Stats(r).texture_uploads, 0);
  EXPECT_EQ(Renderer_Stats(r).dye_grids_drawn, 0);
  Renderer_Destroy(r);
}

TEST_F(RenderTest, DeeperLiquidAlongTheViewIsDarker) {
  // Two boxes side by side, as wide and as tall, one twice as deep along the view as the
  // other (1.2 and 2.4 cm along z), with the same uniform absorbance: seen from the front, the
  // light crosses twice as much liquid in the deep one, whose front is darker (Beer-Lambert).
  const SceneDesc desc =
      DyeScene({"shape = box\nsize = 6 8 1.2", "shape = box\nsize = 6 8 2.4"}, 0, 9);
  Scene<Fixed> s(desc, 0);
  const TestDyeGrid grid(8, 1, 3.0f, [](float, float, int, float* c) {
    c[0] = 0.5f;
    c[1] = 0.5f;
  });
  Camera cam{};
  cam.eye = {0, 14, 40};  // a little above: the boxes are seen against the table
  cam.target = {0, 5, 0};
  cam.up = {0, 1, 0};
  cam.fov_y = 0.6f;
  cam.aspect = static_cast<float>(kMaxW) / kMaxH;
  cam.z_near = 1;
  cam.z_far = 500;
  RenderLayers no_glass;
  no_glass.glass = false;
  const auto with_grid = [&](RenderFrame* f) {
    for (int i = 0; i < 2; ++i) {
      // Filled to 6 cm of their 8: the level is 1 cm below C, whatever the core holds.
      f->containers[i].volume_ml = 1;
      f->containers[i].level = 1.0f;
      grid.Apply(&f->containers[i], 1);
      f->containers[i].dye_cell_z = 0.3f;  // the boxes' grid spans their depth
    }
  };
  RenderLayers nothing = no_glass;
  nothing.liquid = false;
  const Shot a = s.Render(kMaxW, kMaxH, no_glass, &cam, false, with_grid);
  const Shot b = s.Render(kMaxW, kMaxH, nothing, &cam, false, with_grid);
  EXPECT_EQ(a.stats.dye_grids_drawn, 2);
  double lum[2];
  for (int k = 0; k < 2; ++k) {
    // The middle of each box's front face, on the picture.
    float px = 0, py = 0;
    ASSERT_TRUE(Camera_Project(cam, V3{k == 0 ? -4.5f : 4.5f, 4.5f, 1.2f}, kMaxW, kMaxH, &px, &py));
    double rgb[3];
    const int x = static_cast<int>(px), y = static_cast<int>(py);
    ASSERT_GT(MeanWhereDifferentIn(a, b, x - 6, x + 6, y - 6, y + 6, rgb), 100);
    lum[k] = rgb[0] + rgb[1] + rgb[2];
    std::printf("box %d (%.1f cm deep): front's mean %.0f %.0f %.0f\n", k, k == 0 ? 1.2 : 2.4,
                rgb[0], rgb[1], rgb[2]);
  }
  EXPECT_LT(lum[1], lum[0] * 0.85) << "the deeper box should be darker";
}

#ifdef SHIZUKU_HAVE_DYE_FIELD
// The core's own grids (World::dye_field) through RenderFrame_FromWorld: a glass of yellow
// water that a blue tap ran into is drawn from its grid, which the frame holds as the
// absorbances of the field's concentrations, and is green.
TEST_F(RenderTest, TheCoresDyeGridsAreDrawnFromTheWorld) {
  const std::string text =
      "[scene]\nname = mix\nstep_hz = 60\ngravity = 0 -980.665 0\nground_y = 0\nseed = 3\n"
      "duration = 5\nfeatures = color\n\n"
      "[container glass]\nshape = cylinder\nradius = 3.5\nheight = 12\nwall = 0.2\n"
      "position = 0 6.2 0\nvolume = 100\ncolor = 1 0.9 0.1 0.4\n\n"
      "[source tap]\nposition = 0 20 0\nrate = 50\nvelocity = 0 0 0\ncolor = 0.1 0.2 1 0.6\n"
      "open = 0-2\n";
  SceneDesc desc{};
  SceneStatus status{};
  ASSERT_TRUE(Scene_Parse(text.data(), text.size(), "mix.scene", &desc, &status)) << status.message;
  Scene<Fixed> s(desc, 5 * 60);
  const DyeField<Fixed>* field = s.world.dye_field(0);
  ASSERT_NE(field, nullptr);
  static RenderDyeGrids grids;
  memset(static_cast<void*>(&grids), 0, sizeof grids);
  s.dye_grids = &grids;
  RenderLayers no_liquid;
  no_liquid.liquid = false;
  const Shot a = s.Render(kMaxW, kMaxH, RenderLayers{}, nullptr, false, [&](RenderFrame* f) {
    const RenderContainer& c = f->containers[0];
    ASSERT_EQ(c.dye_absorbance, grids.absorbance[0]);
    EXPECT_EQ(c.dye_n, field->n);
    EXPECT_EQ(c.dye_layers, field->layers);
    EXPECT_EQ(c.dye_version, field->version);
    static float expect[kRenderDyeGridFloats];
    Dyes_GridAbsorbance(*s.world.dyes(), field->c, field->wet, field->n, field->layers, expect);
    for (int k = 0; k < field->n * field->n * field->layers * 3; ++k) {
      EXPECT_EQ(c.dye_absorbance[k], expect[k]) << k;
    }
  });
  EXPECT_EQ(a.stats.dye_grids_drawn, 1);
  EXPECT_EQ(a.stats.texture_uploads, 1);
  const Shot b = s.Render(kMaxW, kMaxH, no_liquid);
  double green[3];
  ASSERT_GT(MeanWhereDifferent(a, b, green), 300);
  std::printf("liquid pixels' mean from the core's grid %.0f %.0f %.0f\n", green[0], green[1],
              green[2]);
  EXPECT_GT(green[1], green[0] + 5);
  EXPECT_GT(green[1], green[2] + 5);
}
#endif

// ---- Indicators (`chemistry`): every liquid in its indicators' colour at its own pH ---------

int ContainerIndex(const World<Fixed>& w, const char* name) {
  for (int i = 0; i < w.container_count(); ++i) {
    if (strcmp(w.container(i).name, name) == 0) return i;
  }
  ADD_FAILURE() << "no container " << name;
  return 0;
}

// The mean colour of container `name`'s liquid and how many pixels it covers: the pixels that
// change when that container's liquid alone is drawn.
int LiquidMean(Scene<Fixed>* s, const char* name, double rgb[3]) {
  const int i = ContainerIndex(s->world, name);
  const Shot a = s->Render(kMaxW, kMaxH, RenderLayers{}, nullptr, false, [i](RenderFrame* f) {
    for (int k = 0; k < f->container_count; ++k) {
      if (k != i) f->containers[k].volume_ml = 0;
    }
  });
  const Shot b = s->Render(kMaxW, kMaxH, Without(&RenderLayers::liquid));
  const int n = MeanWhereDifferent(a, b, rgb);
  std::printf("%s's liquid: %d pixels, mean %.0f %.0f %.0f\n", name, n, rgb[0], rgb[1], rgb[2]);
  return n;
}

// ph-lab's water is clear: its colours are the indicators' alone. At 1.5 s the acid beaker is
// yellow (BTB at pH 1), the base beaker blue (pH 13), the titrand colourless
// (phenolphthalein at pH 3); at the end the acid beaker has taken the base and is blue, the
// titrand is past its equivalence point and pink.
TEST_F(RenderTest, PhLabsLiquidsAreDrawnInTheirIndicatorsColours) {
  const SceneDesc desc = LoadScene("ph-lab");
  static RenderDyeGrids grids;
  double rgb[3];
  {
    Scene<Fixed> s(desc, 90);
    s.dye_grids = &grids;
    ASSERT_GT(LiquidMean(&s, "acid", rgb), 200);
    EXPECT_GT(rgb[0], rgb[2] + 40) << "yellow";
    EXPECT_GT(rgb[1], rgb[2] + 30) << "yellow";
    ASSERT_GT(LiquidMean(&s, "base", rgb), 200);
    EXPECT_GT(rgb[2], rgb[0] + 30) << "blue";
    ASSERT_GT(LiquidMean(&s, "titrand", rgb), 100);
    const double hi = std::max({rgb[0], rgb[1], rgb[2]}), lo = std::min({rgb[0], rgb[1], rgb[2]});
    EXPECT_LT(hi - lo, 16) << "colourless";
  }
  {
    Scene<Fixed> s(desc, 32 * 60);
    s.dye_grids = &grids;
    ASSERT_GT(LiquidMean(&s, "acid", rgb), 200);
    EXPECT_GT(rgb[2], rgb[0] + 30) << "blue";
    ASSERT_GT(LiquidMean(&s, "titrand", rgb), 100);
    EXPECT_GT(rgb[0], rgb[1] + 30) << "pink";
    EXPECT_GT(rgb[2], rgb[1] + 20) << "pink";
  }
}

// Falling liquid takes its own particles' pH: the base poured into the acid beaker (4.9 s)
// is drawn blue while the beaker below is still yellow, in the colour of each particle
// (falling_per_particle) and in the mean of what is in the air.
TEST_F(RenderTest, PhLabsPouredBaseIsDrawnBlueOverTheYellowAcid) {
  const SceneDesc desc = LoadScene("ph-lab");
  static RenderDyeGrids grids;
  for (bool per_particle : {true, false}) {
    Scene<Fixed> s(desc, static_cast<int>(4.9 * 60));
    ASSERT_GT(s.world.Ledger().falling_ul, 10000);
    s.dye_grids = per_particle ? &grids : nullptr;
    const Shot a = s.Render(kMaxW, kMaxH, RenderLayers{});
    const Shot b = s.Render(kMaxW, kMaxH, Without(&RenderLayers::envelope));
    EXPECT_EQ(a.stats.falling_per_particle, per_particle);
    double rgb[3];
    ASSERT_GT(MeanWhereDifferent(a, b, rgb), 200);
    std::printf("the pour's pixels (%s): %.0f %.0f %.0f\n", per_particle ? "each particle" : "mean",
                rgb[0], rgb[1], rgb[2]);
    EXPECT_GT(rgb[2], rgb[0] + 30) << "blue";
    if (per_particle) {
      ASSERT_GT(LiquidMean(&s, "acid", rgb), 200);
      EXPECT_GT(rgb[0], rgb[2] + 40) << "still yellow";
    }
  }
}

// A tap of 0.1 M NaOH with BTB running onto the table: the stream (both models) and the
// puddle (its pH solved from what was spilled) are blue, though the palette's colour is
// clear water.
TEST_F(RenderTest, ABaseWithBtbSpilledIsDrawnBlue) {
  const std::string text =
      "[scene]\nname = spill\nduration = 3\nfeatures = chemistry\n\n"
      "[source tap]\nposition = 0 12 0\nrate = 60\ncolor = 1 1 1 0.6\nopen = 0-2\n"
      "solution = NaOH 0.1, BTB 0.0002\n";
  SceneDesc desc{};
  SceneStatus status{};
  ASSERT_TRUE(Scene_Parse(text.data(), text.size(), "spill.scene", &desc, &status))
      << status.message;
  static RenderDyeGrids grids;
  for (ModelKind model : {ModelKind::kKey, ModelKind::kConventional}) {
    desc.model = model;
    Scene<Fixed> s(desc, 90);
    ASSERT_GT(s.world.ground_ul(), 20000);
    s.dye_grids = &grids;
    double rgb[3];
    const Shot a = s.Render(kMaxW, kMaxH, RenderLayers{});
    const Shot b = s.Render(kMaxW, kMaxH, Without(&RenderLayers::envelope));
    ASSERT_GT(MeanWhereDifferent(a, b, rgb), 40);
    std::printf("stream (%s): %.0f %.0f %.0f\n", model == ModelKind::kKey ? "key" : "conventional",
                rgb[0], rgb[1], rgb[2]);
    EXPECT_GT(rgb[2], rgb[0] + 30) << "a blue stream";
    const Shot c = s.Render(kMaxW, kMaxH, Without(&RenderLayers::envelope));
    RenderLayers none = Without(&RenderLayers::envelope);
    none.puddle = false;
    const Shot d = s.Render(kMaxW, kMaxH, none);
    ASSERT_GT(MeanWhereDifferent(c, d, rgb), 40);
    std::printf("puddle: %.0f %.0f %.0f\n", rgb[0], rgb[1], rgb[2]);
    EXPECT_GT(rgb[2], rgb[0] + 20) << "a blue puddle";
  }
}

// With dyes and indicators in one glass (tests/data/indicator-dye.scene: a yellow dye and a
// red/blue indicator), the liquid is drawn from its dye grid with the indicators' absorbance
// added uniformly: red-orange in acid, then blue-grey once the tap's base has passed the
// equivalence point; the same hue as the mean mixture drawn without the grid.
TEST_F(RenderTest, AnIndicatorIsAddedToADyeGrid) {
  const std::string path = std::string(SHIZUKU_SOURCE_DIR) + "/tests/data/indicator-dye.scene";
  const std::string text = Test_ReadFile(path);
  SceneDesc desc{};
  SceneStatus status{};
  ASSERT_TRUE(Scene_Parse(text.data(), text.size(), "indicator-dye.scene", &desc, &status))
      << status.message;
  static RenderDyeGrids grids;
  for (int steps : {12, 180}) {
    double with[3], without[3];
    Scene<Fixed> s(desc, steps);
    ASSERT_NE(s.world.dye_field(0), nullptr);
    s.dye_grids = &grids;
    memset(static_cast<void*>(&grids), 0, sizeof grids);
    const Shot a = s.Render(kMaxW, kMaxH, RenderLayers{}, nullptr, false, [&](RenderFrame* f) {
      EXPECT_GT(f->containers[0].indicator_absorbance[1], 0.5f);  // both forms absorb green
    });
    EXPECT_EQ(a.stats.dye_grids_drawn, 1);
    ASSERT_GT(LiquidMean(&s, "glass", with), 200);
    s.dye_grids = nullptr;
    ASSERT_GT(LiquidMean(&s, "glass", without), 200);
    if (steps == 12) {
      EXPECT_GT(with[0], with[1] + 40) << "red-orange";
      EXPECT_GT(with[0], with[2] + 40) << "red-orange";
      EXPECT_GT(without[0], without[2] + 40);
    } else {
      EXPECT_GT(with[2], with[0] + 20) << "blue";
      EXPECT_GT(without[2], without[0] + 20);
    }
  }
}

TEST_F(RenderTest, BothModelsDrawWithEveryScalarType) {
  for (ModelKind model : {ModelKind::kKey, ModelKind::kConventional}) {
    SceneDesc desc = LoadScene("lab");
    desc.model = model;
    Scene<Fixed> fixed(desc, 60);
    Scene<float> single(desc, 60);
    Scene<double> dbl(desc, 60);
    const Shot a = fixed.Render(kMaxW, kMaxH, RenderLayers{});
    const Shot b = single.Render(kMaxW, kMaxH, RenderLayers{});
    const Shot c = dbl.Render(kMaxW, kMaxH, RenderLayers{});
    const Shot none = dbl.Render(kMaxW, kMaxH, Without(&RenderLayers::envelope));
    for (const Shot* s : {&a, &b, &c}) {
      EXPECT_GT(s->stats.envelope_vertices, 0u);
      EXPECT_EQ(s->stats.envelope_segments_dropped, 0u);
      EXPECT_EQ(s->stats.liquid_overflow, 0);
      EXPECT_GE(s->stats.draw_calls, 5);
      EXPECT_LE(s->stats.draw_calls, 40);  // few draw calls, whatever the stream does
    }
    // The falling liquid is in the picture...
    EXPECT_GT(CountDiff(c, none, 24), 100);
    // ...and the three scalar types simulate the same scene: the pictures agree closely.
    EXPECT_LT(CountDiff(a, c, 48), kMaxW * kMaxH / 100);
    EXPECT_LT(CountDiff(b, c, 48), kMaxW * kMaxH / 100);
  }
}

TEST_F(RenderTest, TheFallingPassIsTimedOnlyWhenAskedAndDrawsTheSame) {
  // --compare-models times the falling liquid's pass between two glFinish; the timing must
  // not change the picture, and must be 0 when off or when nothing falls.
  for (ModelKind model : {ModelKind::kKey, ModelKind::kConventional}) {
    SceneDesc desc = LoadScene("lab");
    desc.model = model;
    Scene<Fixed> falling(desc, 60), still(desc, 0);
    const Shot plain = falling.Render(kMaxW, kMaxH, RenderLayers{});
    const Shot timed = falling.Render(kMaxW, kMaxH, RenderLayers{}, nullptr, true);
    const Shot nothing = still.Render(kMaxW, kMaxH, RenderLayers{}, nullptr, true);
    EXPECT_EQ(plain.stats.falling_pass_ns, 0);
    EXPECT_GT(timed.stats.falling_pass_ns, 0);
    EXPECT_EQ(nothing.stats.envelope_vertices, 0u);
    EXPECT_EQ(nothing.stats.falling_pass_ns, 0);
    EXPECT_EQ(CountDiff(plain, timed, 0), 0);
  }
}

TEST_F(RenderTest, TheTableAsABackgroundGivesTheSamePicture) {
  // Seen from above with nothing under its top, the table goes without the depth test;
  // every other case takes the depth test. Either way the picture is the depth-tested one.
  RenderLayers depth;
  depth.table_background = false;
  SceneDesc lab = LoadScene("lab");
  for (int steps : {0, 60, 480}) {
    Scene<Fixed> s(lab, steps);
    const Shot fast = s.Render(kMaxW, kMaxH, RenderLayers{});
    const Shot slow = s.Render(kMaxW, kMaxH, depth);
    EXPECT_TRUE(fast.stats.table_as_background) << steps;
    EXPECT_FALSE(slow.stats.table_as_background);
    EXPECT_EQ(CountDiff(fast, slow, 0), 0) << steps;
  }
  // A cup sunk 2 cm into the table: the table must hide its foot, so it is depth-tested.
  SceneDesc sunk = LoadScene("tap-cup");
  sunk.containers[0].position.y.e6 -= 2000000;
  Scene<Fixed> s(sunk, 30);
  const Shot a = s.Render(kMaxW, kMaxH, RenderLayers{});
  const Shot b = s.Render(kMaxW, kMaxH, depth);
  EXPECT_FALSE(a.stats.table_as_background);
  EXPECT_EQ(CountDiff(a, b, 0), 0);
  // An eye below the table top sees its underside, which hides what stands on it.
  Scene<Fixed> lab60(lab, 60);
  Camera below = Render_DefaultCamera(lab, kMaxW, kMaxH);
  below.eye.y = static_cast<float>(lab.ground_y.e6) / 1e6f - 5.0f;
  const Shot c = lab60.Render(kMaxW, kMaxH, RenderLayers{}, &below);
  EXPECT_FALSE(c.stats.table_as_background);
}

TEST_F(RenderTest, EveryConventionalParticleIsDrawnAtThePeak) {
  // The falling liquid's buffer is sized from the scene: lab at 40 particles/mL, at the step
  // with the most particles in the air (the pour), draws every one of them.
  SceneDesc desc = LoadScene("lab");
  desc.model = ModelKind::kConventional;
  desc.particles_per_ml = 40;
  int peak_step = 0, peak = 0;
  {
    Scene<Fixed> probe(desc, 0);
    for (int i = 1; i <= 720; ++i) {
      probe.world.Step();
      if (probe.world.grains().count() > peak) peak = probe.world.grains().count(), peak_step = i;
    }
  }
  ASSERT_GT(peak, 4096);  // more quads than the minimum buffer (16384 vertices) holds
  Scene<Fixed> s(desc, peak_step);
  const Shot shot = s.Render(kMaxW, kMaxH, RenderLayers{});
  EXPECT_EQ(shot.stats.envelope_segments_dropped, 0u);
  EXPECT_EQ(shot.stats.envelope_vertices, 4u * static_cast<uint32_t>(peak));
}

TEST_F(RenderTest, TheLiquidMeshHoldsTheCoresVolume) {
  // The drawn liquid body (the clipped inner solid) encloses the volume the core keeps.
  int checked = 0;
  for (const char* name : {"spill-tilt", "dunk-scoop", "lab"}) {
    Scene<double> s(LoadScene(name), 150);
    static LiquidSolid solid;
    static LiquidClipScratch scratch;
    static MeshVertex out[kRenderLiquidVertices];
    for (int i = 0; i < s.world.container_count(); ++i) {
      const ContainerState<double>& c = s.world.container(i);
      if (c.volume_ul < 20000) continue;
      const ContainerGeom g = ContainerGeom_FromDesc(s.desc.containers[i]);
      LiquidSolid_Build(g, kRenderSectors, &solid);
      const V3 up{static_cast<float>(c.up_local.x), static_cast<float>(c.up_local.y),
                  static_cast<float>(c.up_local.z)};
      const LiquidClipInfo info =
          Liquid_Clip(solid, up, static_cast<float>(c.level), &scratch, out, kRenderLiquidVertices);
      ASSERT_FALSE(info.overflow);
      EXPECT_EQ(info.cap_loops, 1u);
      const double ml = Mesh_SoupVolume(out, info.vertices);
      const double core = static_cast<double>(c.volume_ul + c.displaced_ul) / 1000.0;
      EXPECT_NEAR(ml, core, 0.02 * core + 0.5) << name << " " << c.name;
      ++checked;
    }
  }
  EXPECT_GE(checked, 3);
}

TEST(RenderGeometry, GlassIsAClosedSolidOfTheRightVolume) {
  static MeshVertex v[1 << 15];
  static uint16_t idx[1 << 17];
  for (const char* name : {"lab", "dunk-scoop"}) {
    const SceneDesc desc = LoadScene(name);
    for (int i = 0; i < desc.container_count; ++i) {
      GeomBuilder b{v, idx, 1u << 15, 1u << 17, 0, 0, false};
      const ContainerGeom g = ContainerGeom_FromDesc(desc.containers[i]);
      const GlassRanges r = Geom_Glass(g, kRenderSectors, &b);
      ASSERT_FALSE(b.overflow);
      const double glass = Mesh_IndexedVolume(v, idx, 0, b.index_count);
      const ContainerShape<double> shape = ContainerShape_FromDesc<double>(desc.containers[i]);
      const Vec3<double> up{0, 1, 0};
      const double outer = Container_OuterVolume(shape, up, shape.half_height);
      const double inner = Container_Volume(shape, up, shape.half_height);
      EXPECT_NEAR(glass, outer - inner, 0.02 * (outer - inner)) << desc.containers[i].name;
      EXPECT_GT(r.outer_count, 0u);
      EXPECT_GT(r.inner_count, 0u);
      EXPECT_GT(r.rim_count, 0u);
    }
  }
}

// ---- The liquid's surface and the rods -----------------------------------------------------

V3 ToWorld(const RenderContainer& c, const MeshVertex& v) {
  return c.position + c.axis_x * v.position[0] + c.axis_y * v.position[1] +
         c.axis_z * v.position[2];
}

// A synthetic surface for the mesh tests: a tilted plane through (cx, cz) and a round bump.
struct TestField {
  float cx, cz, ax, az;  // cm; slopes
  float bump, bx, bz, width;
};
float TestHeight(const void* p, float x, float z) {
  const TestField& f = *static_cast<const TestField*>(p);
  const float dx = x - f.bx, dz = z - f.bz;
  return f.ax * (x - f.cx) + f.az * (z - f.cz) +
         f.bump * std::exp(-(dx * dx + dz * dz) / (f.width * f.width));
}

// A container of `desc` at C = (0, 10, 0), tilted `theta` degrees about z, holding liquid to
// `level` above C.
RenderContainer TiltedContainer(float theta_deg, float level) {
  const float t = theta_deg * 3.14159265f / 180;
  RenderContainer c{};
  c.position = {0, 10, 0};
  c.axis_x = {std::cos(t), std::sin(t), 0};
  c.axis_y = {-std::sin(t), std::cos(t), 0};
  c.axis_z = {0, 0, 1};
  c.up_local = {c.axis_x.y, c.axis_y.y, c.axis_z.y};  // world up in the container's frame
  c.level = level;
  c.volume_ml = 1;
  return c;
}

// Every edge of a triangle soup is used exactly twice, once each way (a closed, consistently
// wound surface: no hole between the walls and the top, no crack inside the top).
bool IsClosed(const MeshVertex* v, uint32_t count, std::string* why) {
  std::map<std::vector<float>, int> ids;
  auto id = [&](const MeshVertex& m) {
    const std::vector<float> key(m.position, m.position + 3);
    return ids.emplace(key, static_cast<int>(ids.size())).first->second;
  };
  std::map<std::pair<int, int>, int> directed;
  for (uint32_t t = 0; t + 2 < count; t += 3) {
    const int a = id(v[t]), b = id(v[t + 1]), c = id(v[t + 2]);
    if (a == b || b == c || a == c) continue;  // a degenerate sliver closes nothing
    ++directed[{a, b}], ++directed[{b, c}], ++directed[{c, a}];
  }
  for (const auto& e : directed) {
    const auto back = directed.find({e.first.second, e.first.first});
    if (e.second != 1 || back == directed.end() || back->second != 1) {
      *why = "edge " + std::to_string(e.first.first) + "-" + std::to_string(e.first.second) +
             " used " + std::to_string(e.second) + " times, back " +
             std::to_string(back == directed.end() ? 0 : back->second);
      return false;
    }
  }
  return true;
}

// Whether a local point lies within the container's inner space (with `eps` cm to spare).
bool InsideInner(const ContainerGeom& g, const MeshVertex& m, float eps) {
  const float x = m.position[0], y = m.position[1], z = m.position[2];
  if (y < g.y[0] - eps && g.shape != Shape::kBox) return false;
  if (g.shape == Shape::kBox) {
    return std::fabs(x) <= g.half.x + eps && std::fabs(z) <= g.half.z + eps &&
           std::fabs(y) <= g.half.y + eps;
  }
  if (y > g.y[g.count - 1] + eps) return false;
  float r = g.r[g.count - 1];
  for (int i = 0; i + 1 < g.count; ++i) {
    if (y <= g.y[i + 1]) {
      const float f = std::fmax(0.0f, (y - g.y[i]) / (g.y[i + 1] - g.y[i]));
      r = g.r[i] + (g.r[i + 1] - g.r[i]) * f;
      break;
    }
  }
  const double a = 2 * 3.14159265358979 / kRenderSectors;
  const float k = static_cast<float>(std::sqrt(a / std::sin(a)));  // the 40-gon's corner scale
  return std::sqrt(x * x + z * z) <= r * k + eps;
}

TEST(RenderSurface, WithoutAFieldTheMeshIsExactlyTheFlatOne) {
  static LiquidSolid solid;
  static LiquidClipScratch scratch;
  static SurfaceScratch surface;
  static MeshVertex flat[kRenderLiquidVertices], none[kRenderLiquidVertices];
  const SceneDesc lab = LoadScene("lab");
  for (int i = 0; i < lab.container_count; ++i) {
    LiquidSolid_Build(ContainerGeom_FromDesc(lab.containers[i]), kRenderSectors, &solid);
    for (float theta : {0.0f, 35.0f}) {
      const RenderContainer c = TiltedContainer(theta, -1.0f);
      const SurfaceParams p =
          SurfaceParams_For(SurfaceField{}, c.position, c.axis_x, c.axis_y, c.axis_z);
      const LiquidClipInfo a =
          Liquid_Clip(solid, c.up_local, c.level, &scratch, flat, kRenderLiquidVertices);
      const LiquidClipInfo b = Liquid_ClipSurface(solid, c.up_local, c.level, p, &scratch, &surface,
                                                  none, kRenderLiquidVertices);
      ASSERT_GT(a.vertices, 0u);
      ASSERT_EQ(a.vertices, b.vertices);
      EXPECT_EQ(a.cap_first, b.cap_first);
      EXPECT_EQ(memcmp(flat, none, a.vertices * sizeof(MeshVertex)), 0);
    }
  }
}

TEST(RenderSurface, TheTopFollowsTheFieldStaysInsideAndCloses) {
  // A cylinder, a frustum and a box (its walls in columns, as drawn with waves), upright and
  // tipped 30 degrees, under a tilted plane with a bump: every vertex of the top is on the
  // surface, inside the inner space; the body and its top close; and a plane through the
  // middle adds its integral over the section to the volume.
  static LiquidSolid solid;
  static LiquidClipScratch scratch;
  static SurfaceScratch surface;
  static MeshVertex flat[kRenderLiquidVertices], out[kRenderLiquidVertices];
  const SceneDesc lab = LoadScene("lab");
  for (int i = 0; i < lab.container_count; ++i) {
    const ContainerGeom g = ContainerGeom_FromDesc(lab.containers[i]);
    LiquidSolid_Build(g, kRenderSectors, &solid, g.shape == Shape::kBox ? 1.0f : 0.0f);
    for (float theta : {0.0f, 30.0f}) {
      for (float bump : {0.0f, 0.4f}) {
        const std::string what = std::string(lab.containers[i].name) + " at " +
                                 std::to_string(theta) + " deg, bump " + std::to_string(bump);
        const RenderContainer c = TiltedContainer(theta, -0.5f);
        // The resting plane's centre on the axis: C + axis * level / (axis . up).
        const float along = c.level / c.axis_y.y;
        const V3 centre = c.position + c.axis_y * along;
        TestField tf{centre.x, centre.z, 0.04f, -0.03f, bump, centre.x + 1, centre.z - 0.5f, 1.2f};
        SurfaceParams p = SurfaceParams_For(SurfaceField{&tf, &TestHeight, 0.5f}, c.position,
                                            c.axis_x, c.axis_y, c.axis_z);
        const LiquidClipInfo flat_info =
            Liquid_Clip(solid, c.up_local, c.level, &scratch, flat, kRenderLiquidVertices);
        const LiquidClipInfo info = Liquid_ClipSurface(solid, c.up_local, c.level, p, &scratch,
                                                       &surface, out, kRenderLiquidVertices);
        ASSERT_FALSE(info.overflow) << what;
        ASSERT_EQ(info.cap_loops, 1u) << what;
        ASSERT_GT(info.vertices - info.cap_first, 3 * flat_info.cap_loops * 40) << what;
        const float rest = c.position.y + c.level;
        float worst = 0;
        int outside = 0;
        for (uint32_t k = info.cap_first; k < info.vertices; ++k) {
          const V3 w = ToWorld(c, out[k]);
          worst = std::fmax(worst, std::fabs(w.y - (rest + TestHeight(&tf, w.x, w.z))));
          outside += !InsideInner(g, out[k], 2e-3f);
        }
        EXPECT_LT(worst, 2e-3f) << what << ": a top vertex off the surface (cm)";
        EXPECT_EQ(outside, 0) << what << ": top vertices outside the inner space";
        std::string why;
        EXPECT_TRUE(IsClosed(out, info.vertices, &why)) << what << ": " << why;
        if (bump == 0) {
          // The plane's integral over the flat top (exact per triangle for a linear field).
          double added = 0;
          for (uint32_t k = flat_info.cap_first; k + 2 < flat_info.vertices; k += 3) {
            const V3 a = ToWorld(c, flat[k]), b = ToWorld(c, flat[k + 1]);
            const V3 d = ToWorld(c, flat[k + 2]);
            const double area =
                0.5 * std::fabs((b.x - a.x) * (d.z - a.z) - (d.x - a.x) * (b.z - a.z));
            added += area * TestHeight(&tf, (a.x + b.x + d.x) / 3, (a.z + b.z + d.z) / 3);
          }
          const double v0 = Mesh_SoupVolume(flat, flat_info.vertices);
          const double v1 = Mesh_SoupVolume(out, info.vertices);
          EXPECT_NEAR(v1, v0 + added, 0.004 * v0 + 0.05) << what;
        }
      }
    }
  }
}

// The top's mesh of container i of a stepped world, as Renderer_Draw builds it.
template <class R>
LiquidClipInfo SurfaceMeshOf(const Scene<R>& s, int i, RenderContainer* c, MeshVertex* out) {
  static LiquidSolid solid;
  static LiquidClipScratch scratch;
  static SurfaceScratch surface;
  static RenderFrame f;
  f = RenderFrame{};
  RenderFrame_FromWorld(s.world, nullptr, nullptr, &f);
  *c = f.containers[i];
  const ContainerGeom g = ContainerGeom_FromDesc(s.desc.containers[i]);
  LiquidSolid_Build(g, kRenderSectors, &solid);
  EXPECT_NE(c->surface.field, nullptr);
  const SurfaceParams p =
      SurfaceParams_For(c->surface, c->position, c->axis_x, c->axis_y, c->axis_z);
  return Liquid_ClipSurface(solid, c->up_local, c->level, p, &scratch, &surface, out,
                            kRenderLiquidVertices);
}

TEST(RenderSurface, TheSloshAndTheVortexAreTheCoresSurface) {
  // Every vertex of the drawn top is at the resting plane plus WaveField_HeightAt there; the
  // slosh tilts the top by centimetres, the stirred vortex dips its middle.
  static MeshVertex out[kRenderLiquidVertices];
  for (const char* name : {"slosh", "stir"}) {
    Scene<Fixed> s(LoadScene(name), strcmp(name, "slosh") == 0 ? 90 : 300);
    RenderContainer c{};
    const LiquidClipInfo info = SurfaceMeshOf(s, 0, &c, &out[0]);
    ASSERT_FALSE(info.overflow);
    const WaveField<Fixed>& field = *s.world.surface(0);
    const double rest = ToDouble(field.centre.y);
    double worst = 0, lo = 1e9, hi = -1e9, middle = 0, nearest = 1e9;
    for (uint32_t k = info.cap_first; k < info.vertices; ++k) {
      const V3 w = ToWorld(c, out[k]);
      const double h = ToDouble(WaveField_HeightAt(field, Lit<Fixed>(w.x), Lit<Fixed>(w.z))) *
                       kSurfaceDisplayScale;
      worst = std::fmax(worst, std::fabs(w.y - (rest + h)));
      lo = std::fmin(lo, w.y), hi = std::fmax(hi, w.y);
      const double r = std::hypot(w.x - c.position.x, w.z - c.position.z);
      if (r < nearest) nearest = r, middle = w.y;
    }
    EXPECT_LT(worst, 2e-3) << name << ": a top vertex off the core's surface (cm)";
    std::string why;
    EXPECT_TRUE(IsClosed(out, info.vertices, &why)) << name << ": " << why;
    if (strcmp(name, "slosh") == 0) {
      EXPECT_GT(hi - lo, 0.5) << "the slosh should tilt the top by more than 5 mm";
    } else {
      EXPECT_LT(middle, hi - 0.2) << "the vortex should dip the middle of the top";
    }
  }
}

TEST_F(RenderTest, TheSurfaceIsDrawnOnlyWithAFieldAndInsideTheGlass) {
  // slosh at 1.5 s against the same frame with a flat top: the picture changes, only within
  // the glass, with one more draw call; a scene without waves draws no surface.
  Scene<Fixed> s(LoadScene("slosh"), 90);
  const Shot waves = s.Render(kMaxW, kMaxH, RenderLayers{});
  const Shot flat = s.Render(kMaxW, kMaxH, RenderLayers{}, nullptr, false, [](RenderFrame* f) {
    for (int i = 0; i < f->container_count; ++i) f->containers[i].surface = SurfaceField{};
  });
  EXPECT_GT(waves.stats.surface_vertices, 0u);
  EXPECT_EQ(flat.stats.surface_vertices, 0u);
  EXPECT_EQ(waves.stats.draw_calls, flat.stats.draw_calls + 1);
  EXPECT_EQ(waves.stats.liquid_overflow, 0);
  EXPECT_GT(CountDiff(waves, flat, 24), 300);
  // The glass's box on the picture: every corner of the box about its outer surface.
  const Camera cam = Render_DefaultCamera(s.desc, kMaxW, kMaxH);
  const V3 at = Render_ToV3(s.world.container(0).pose.position);
  const ContainerGeom g = ContainerGeom_FromDesc(s.desc.containers[0]);
  const float r = (g.r[0] + g.wall) * 1.01f, bottom = g.y[0] - g.wall, top = g.half_height;
  float x0 = 1e9f, x1 = -1e9f, y0 = 1e9f, y1 = -1e9f;
  for (int k = 0; k < 8; ++k) {
    const V3 p = at + V3{(k & 1) ? r : -r, (k & 2) ? top : bottom, (k & 4) ? r : -r};
    float px = 0, py = 0;
    ASSERT_TRUE(Camera_Project(cam, p, kMaxW, kMaxH, &px, &py));
    x0 = std::fmin(x0, px), x1 = std::fmax(x1, px), y0 = std::fmin(y0, py), y1 = std::fmax(y1, py);
  }
  int outside = 0;
  for (int y = 0; y < kMaxH; ++y) {
    for (int x = 0; x < kMaxW; ++x) {
      const float fx = static_cast<float>(x), fy = static_cast<float>(y);
      if (fx >= x0 - 1 && fx <= x1 + 1 && fy >= y0 - 1 && fy <= y1 + 1) continue;
      outside += MaxDiff(waves.At(x, y), flat.At(x, y)) > 8;
    }
  }
  EXPECT_EQ(outside, 0) << "the surface changed pixels outside the glass";
  Scene<Fixed> cup(LoadScene("tap-cup"), 240);
  EXPECT_EQ(cup.Render(kMaxW, kMaxH, RenderLayers{}).stats.surface_vertices, 0u);
  // At rest (before the shaking starts) the field is level: the flat mesh, no samples, but
  // lit as a surface (so that the look does not jump when the waves wake or fall asleep).
  Scene<Fixed> still(LoadScene("slosh"), 0);
  const Shot rest = still.Render(kMaxW, kMaxH, RenderLayers{});
  const Shot plain = still.Render(kMaxW, kMaxH, RenderLayers{}, nullptr, false, [](RenderFrame* f) {
    EXPECT_NE(f->containers[0].surface.field, nullptr);
    EXPECT_EQ(f->containers[0].surface.height_at, nullptr);
    f->containers[0].surface = SurfaceField{};
  });
  EXPECT_EQ(rest.stats.liquid_vertices, plain.stats.liquid_vertices);
  EXPECT_GT(rest.stats.surface_vertices, 0u);
  EXPECT_EQ(rest.stats.draw_calls, plain.stats.draw_calls + 1);
}

TEST_F(RenderTest, RodsAreDrawnAsTheirOwnCylinders) {
  // stir at 5 s: along the rod's axis above the glass the rod covers the picture, in its own
  // (amber) colour; the default camera shows it whole.
  Scene<Fixed> s(LoadScene("stir"), 300);
  ASSERT_EQ(s.world.rod_count(), 1);
  const Shot with = s.Render(kMaxW, kMaxH, RenderLayers{});
  const Shot without = s.Render(kMaxW, kMaxH, Without(&RenderLayers::rods));
  EXPECT_EQ(with.stats.draw_calls, without.stats.draw_calls + 1);
  const RodState<Fixed>& rod = s.world.rod(0);
  const V3 centre = Render_ToV3(rod.pose.position), axis = Render_ToV3(rod.rotation.c1);
  const float half = static_cast<float>(ToDouble(rod.length)) / 2;
  const Camera cam = Render_DefaultCamera(s.desc, kMaxW, kMaxH);
  int seen = 0, amber = 0, samples = 0;
  for (float t = -1; t <= 1.001f; t += 0.1f) {
    const V3 p = centre + axis * (half * t);
    float px = 0, py = 0;
    ASSERT_TRUE(Camera_Project(cam, p, kMaxW, kMaxH, &px, &py));
    EXPECT_TRUE(px >= 0 && px < kMaxW && py >= 0 && py < kMaxH) << "rod point " << t;
    if (p.y < 13.5f || t > 0.95f) continue;  // in the glass, or at its very end
    ++samples;
    const int x = static_cast<int>(px), y = static_cast<int>(py);
    seen += MaxDiff(with.At(x, y), without.At(x, y)) > 24;
    const uint8_t* rgb = with.At(x, y);
    amber += rgb[0] > rgb[1] + 20 && rgb[1] > rgb[2];
  }
  EXPECT_GE(samples, 3);
  EXPECT_EQ(seen, samples);
  EXPECT_EQ(amber, samples);
}

// ---- Golden images -------------------------------------------------------------------------

// Scenes whose golden image must exist; other built-in scenes are compared when theirs does.
bool IsPinned(const char* name) {
  for (const char* p : {"lab", "tap-cup", "spill-tilt", "dunk-scoop", "pause-tap", "trickle",
                        "slosh", "stir", "dye-mix", "ph-lab", "flask-pour"}) {
    if (strcmp(p, name) == 0) return true;
  }
  return false;
}

// When a scene's golden image is taken: 40 % into its duration (streams running, containers
// on their way), except where the picture is about the surface: the slosh in mid-swing
// (1.5 s, just after the shaking stops), the stirred vortex while the rod turns (5 s), and
// dye-mix's blue plume spreading on the yellow where the stream lands (1.2 s; its pour into
// the third glass is a second image, dye-mix-pour, at 8.5 s). ph-lab's image at 40 % (12.8 s:
// the acid beaker blue, the titrand still colourless) has three more (kExtraGoldens).
// flask-pour's is mid-pour (3.5 s: the liquid in the cone, the wall flow along the neck and
// the stream leaving the rim into the beaker); flask-pour-side has it laid on its side.
int GoldenSteps(const SceneDesc& desc) {
  const std::map<std::string, double> moments = {
      {"slosh", 1.5}, {"stir", 5.0}, {"dye-mix", 1.2}, {"flask-pour", 3.5}};
  const auto at = moments.find(desc.name);
  if (at != moments.end()) return static_cast<int>(at->second * desc.step_hz + 0.5);
  return static_cast<int>(static_cast<double>(desc.duration.e6) / 1e6 * 0.4 * desc.step_hz);
}

// SHIZUKU_UPDATE_GOLDEN: unset or "0" compares; "1" rewrites every scene's image; a list of
// names ("slosh,stir") rewrites only those and compares the others.
bool UpdateGolden(const char* name) {
  const char* e = getenv("SHIZUKU_UPDATE_GOLDEN");
  if (e == nullptr || strcmp(e, "0") == 0 || e[0] == 0) return false;
  if (strcmp(e, "1") == 0) return true;
  const std::string list = std::string(",") + e + ",";
  return list.find(std::string(",") + name + ",") != std::string::npos;
}

// Images of a scene at other moments than GoldenSteps': each pinned (it must exist).
struct ExtraGolden {
  const char* image;
  const char* scene;
  double seconds;
};
constexpr ExtraGolden kExtraGoldens[] = {
    {"dye-mix-pour", "dye-mix", 8.5},        // the green poured into the third glass
    {"ph-lab-early", "ph-lab", 1.5},         // yellow acid, blue base, colourless titrand
    {"ph-lab-pour", "ph-lab", 4.9},          // the blue base poured into the yellow acid
    {"ph-lab-end", "ph-lab", 32.0},          // blue acid beaker, pink titrand
    {"flask-pour-side", "flask-pour", 9.0},  // on its side: the cone keeps what is below the sill
};

const ExtraGolden* FindExtraGolden(const std::string& image) {
  for (const ExtraGolden& e : kExtraGoldens) {
    if (image == e.image) return &e;
  }
  return nullptr;
}

TEST_F(RenderTest, GoldenImagesOfTheBuiltinScenes) {
  constexpr int w = 160, h = 120;
  static uint8_t golden[w * h * 3];
  // Every built-in scene at its moment, then each extra image after its scene's.
  std::vector<std::pair<std::string, int>> shots;
  for (int k = 0; k < Scene_BuiltinCount(); ++k) {
    const char* scene = Scene_BuiltinName(k);
    const SceneDesc desc = LoadScene(scene);
    shots.emplace_back(scene, GoldenSteps(desc));
    for (const ExtraGolden& e : kExtraGoldens) {
      if (strcmp(scene, e.scene) == 0) {
        shots.emplace_back(e.image, static_cast<int>(e.seconds * desc.step_hz + 0.5));
      }
    }
  }
  for (const auto& [image, steps] : shots) {
    const char* name = image.c_str();
    const ExtraGolden* extra = FindExtraGolden(image);
    const SceneDesc desc = LoadScene(extra != nullptr ? extra->scene : name);
    Scene<Fixed> s(desc, steps);
    static RenderDyeGrids grids;  // the dye grids are drawn (scenes with `color`)
    s.dye_grids = &grids;
    const Shot shot = s.Render(w, h, RenderLayers{});
    const std::string path = std::string(SHIZUKU_SOURCE_DIR) + "/tests/golden/" + name + ".png";
    char error[512];
    if (UpdateGolden(name)) {
      ASSERT_TRUE(Png_WriteRgb(path.c_str(), shot.rgb.data(), w, h, error, sizeof error)) << error;
      printf("wrote %s\n", path.c_str());
      continue;
    }
    int gw = 0, gh = 0;
    const bool pinned = IsPinned(name) || extra != nullptr;
    if (!pinned && access(path.c_str(), R_OK) != 0) {
      // A built-in scene added after these images were made: reported, not failed.
      printf(
          "no golden image for the built-in scene '%s' (SHIZUKU_UPDATE_GOLDEN=1 ctest -R "
          "Render writes it)\n",
          name);
      continue;
    }
    ASSERT_TRUE(Png_ReadRgb(path.c_str(), golden, sizeof golden, &gw, &gh, error, sizeof error))
        << error << " (SHIZUKU_UPDATE_GOLDEN=1 ctest -R Render writes it)";
    ASSERT_EQ(gw, w);
    ASSERT_EQ(gh, h);
    int off = 0;
    double sum = 0;
    for (int i = 0; i < w * h; ++i) {
      const int d = MaxDiff(&shot.rgb[i * 3], &golden[i * 3]);
      off += d > 40;
      sum += d;
    }
    // Tolerance: another Mesa or CPU may round a little differently at edges.
    EXPECT_LT(off, w * h / 100) << name << ": " << off << " pixels differ by more than 40";
    EXPECT_LT(sum / (w * h), 3.0) << name << ": mean difference " << sum / (w * h);
    if (off >= w * h / 100) {
      const std::string got = std::string(SHIZUKU_BINARY_DIR) + "/golden-" + name + ".png";
      Png_WriteRgb(got.c_str(), shot.rgb.data(), w, h, error, sizeof error);
      ADD_FAILURE() << "this run's picture: " << got;
    }
  }
}

// ---- shizuku-demo in a window under Xvfb --------------------------------------------------------

#if SHIZUKU_TEST_XTEST  // the window tests' helpers: unused (-Werror) in a build without XTest
std::string TempPath(const char* name) {
  return std::string("/tmp/shizuku_render_") + std::to_string(getpid()) + "_" + name;
}

std::string Field(const std::string& out, const char* key) {
  const size_t at = out.find(key);
  if (at == std::string::npos) return "";
  const size_t end = out.find('\n', at);
  return out.substr(at + strlen(key), end - at - strlen(key));
}

// Runs shizuku-demo with `args`, stdout into `out_path`; returns the child's pid.
pid_t Spawn(const std::vector<std::string>& args, const std::string& out_path) {
  const pid_t pid = fork();
  if (pid == 0) {
    FILE* out = freopen(out_path.c_str(), "w", stdout);
    (void)out;
    std::vector<char*> argv;
    argv.push_back(const_cast<char*>(SHIZUKU_DEMO_PATH));
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execv(SHIZUKU_DEMO_PATH, argv.data());
    _exit(127);
  }
  return pid;
}

int WaitExit(pid_t pid, int seconds) {
  for (int i = 0; i < seconds * 20; ++i) {
    int status = 0;
    if (waitpid(pid, &status, WNOHANG) == pid) return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    usleep(50000);
  }
  kill(pid, SIGKILL);
  waitpid(pid, nullptr, 0);
  return -2;
}

// The top-level window whose title contains `title`, waiting up to 10 s for it; 0 if none.
Window WaitForWindow(Display* dpy, const char* title) {
  for (int i = 0; i < 200; ++i) {
    Window win = 0, root_ret, parent, *children = nullptr;
    unsigned n = 0;
    XQueryTree(dpy, DefaultRootWindow(dpy), &root_ret, &parent, &children, &n);
    for (unsigned k = 0; k < n && win == 0; ++k) {
      char* name = nullptr;
      if (XFetchName(dpy, children[k], &name) && name != nullptr) {
        if (strstr(name, title) != nullptr) win = children[k];
        XFree(name);
      }
    }
    if (children != nullptr) XFree(children);
    if (win != 0) return win;
    usleep(50000);
  }
  return 0;
}
#endif

TEST(RenderWindow, TheDemoOpensAWindowAndFollowsTheMouse) {
#if !SHIZUKU_TEST_XTEST
  GTEST_SKIP() << "built without XTest (libxtst-dev)";
#else
  const char* display_name = getenv("DISPLAY");
  if (getenv("SHIZUKU_WINDOW_TEST") == nullptr || display_name == nullptr) {
    GTEST_SKIP() << "needs an X server: ctest -R RenderWindow runs it under xvfb-run";
  }
  Display* dpy = XOpenDisplay(nullptr);
  ASSERT_NE(dpy, nullptr) << "cannot open display " << display_name;
  int ev = 0, er = 0, major = 0, minor = 0;
  ASSERT_TRUE(XTestQueryExtension(dpy, &ev, &er, &major, &minor)) << "no XTEST extension";

  // A scene with one movable cup and nothing scripted, so that only the mouse moves it.
  const std::string scene = TempPath("cup.scene");
  FILE* f = fopen(scene.c_str(), "w");
  ASSERT_NE(f, nullptr);
  fputs(
      "[scene]\nname = mouse-cup\nduration = 60\n"
      "[container cup]\nshape = cylinder\nradius = 3\nheight = 8\nwall = 0.2\n"
      "position = 0 4.2 0\nvolume = 150\nmovable = yes\n"
      "[container tray]\nshape = box\nsize = 30 2 10\nwall = 0.3\nposition = 12 2.3 -20\n",
      f);
  fclose(f);
  SceneDesc desc;
  {
    std::string text = Test_ReadFile(scene);
    ASSERT_TRUE(Scene_Parse(text.data(), text.size(), scene.c_str(), &desc, nullptr));
  }
  const std::string log = TempPath("mouse.log"), out = TempPath("live.txt");
  const pid_t pid = Spawn({scene, "--platform", "x11", "--size", "640x480", "--record", log}, out);

  const Window win = WaitForWindow(dpy, "shizuku-demo: mouse-cup");
  ASSERT_NE(win, 0u) << "no shizuku-demo window appeared";
  usleep(500000);  // a few frames

  const Camera cam = Render_DefaultCamera(desc, 640, 480);
  float cx = 0, cy = 0, rx = 0, ry = 0;
  ASSERT_TRUE(Camera_Project(cam, V3{0, 4.2f, 0}, 640, 480, &cx, &cy));
  ASSERT_TRUE(Camera_Project(cam, V3{12, 9.2f, 0}, 640, 480, &rx, &ry));
  int ox = 0, oy = 0;
  Window child;
  XTranslateCoordinates(dpy, win, DefaultRootWindow(dpy), 0, 0, &ox, &oy, &child);
  auto move = [&](float x, float y) {
    XTestFakeMotionEvent(dpy, -1, ox + static_cast<int>(x), oy + static_cast<int>(y), CurrentTime);
    XFlush(dpy);
    usleep(30000);
  };
  // The frame is on the screen: not one flat colour.
  {
    XWindowAttributes wa;
    XGetWindowAttributes(dpy, win, &wa);
    XImage* img = XGetImage(dpy, win, 0, 0, static_cast<unsigned>(wa.width),
                            static_cast<unsigned>(wa.height), AllPlanes, ZPixmap);
    ASSERT_NE(img, nullptr);
    const unsigned long first = XGetPixel(img, 0, wa.height - 1);
    int different = 0;
    for (int y = 0; y < wa.height; y += 7) {
      for (int x = 0; x < wa.width; x += 7) different += XGetPixel(img, x, y) != first;
    }
    XDestroyImage(img);
    EXPECT_GT(different, 100);
  }
  // Drag the cup 12 cm right and 5 cm up, then tip it with the wheel; quit with q.
  move(cx, cy);
  XTestFakeButtonEvent(dpy, 1, True, CurrentTime);
  XFlush(dpy);
  usleep(50000);
  for (int i = 1; i <= 20; ++i) {
    const float t = static_cast<float>(i) / 20.0f;
    move(cx + (rx - cx) * t, cy + (ry - cy) * t);
  }
  XTestFakeButtonEvent(dpy, 1, False, CurrentTime);
  for (int i = 0; i < 4; ++i) {
    XTestFakeButtonEvent(dpy, 4, True, CurrentTime);
    XTestFakeButtonEvent(dpy, 4, False, CurrentTime);
    XFlush(dpy);
    usleep(30000);
  }
  usleep(300000);
  XSetInputFocus(dpy, win, RevertToParent, CurrentTime);
  const KeyCode q = XKeysymToKeycode(dpy, XK_q);
  XTestFakeKeyEvent(dpy, q, True, CurrentTime);
  XTestFakeKeyEvent(dpy, q, False, CurrentTime);
  XFlush(dpy);
  const int rc = WaitExit(pid, 30);
  XCloseDisplay(dpy);
  ASSERT_EQ(rc, 0) << Test_ReadFile(out);
  const std::string live = Test_ReadFile(out);

  // The cup followed the mouse.
  double x = 0, y = 0, z = 0, ml = 0;
  ASSERT_EQ(
      sscanf(Field(live, "container cup: ").c_str(), "%lf mL at %lf %lf %lf", &ml, &x, &y, &z), 4)
      << live;
  EXPECT_NEAR(x, 12, 1.5) << live;
  EXPECT_NEAR(y, 9.2, 1.5) << live;
  const std::string log_text = Test_ReadFile(log);
  EXPECT_NE(log_text.find(" pose 0 "), std::string::npos) << log_text;
  EXPECT_NE(log_text.find(" end"), std::string::npos);
  // Tipped by the wheel: 4 notches of 5 degrees.
  EXPECT_NE(log_text.find(" 20.000000 0.000000 0.000000\n"), std::string::npos) << log_text;

  // Replaying the log headless gives the very same state.
  const std::string replay_out = TempPath("replay.txt");
  const pid_t rp =
      Spawn({scene, "--headless", "--bench", "--size", "64x48", "--input", log}, replay_out);
  ASSERT_EQ(WaitExit(rp, 120), 0) << Test_ReadFile(replay_out);
  const std::string replay = Test_ReadFile(replay_out);
  EXPECT_FALSE(Field(live, "state_hash ").empty());
  EXPECT_EQ(Field(replay, "state_hash "), Field(live, "state_hash ")) << live << replay;
  EXPECT_EQ(Field(replay, "container cup: "), Field(live, "container cup: "));
  unlink(scene.c_str());
  unlink(log.c_str());
  unlink(out.c_str());
  unlink(replay_out.c_str());
#endif
}

TEST(RenderWindow, TheKeysAndTheRightButtonDoWhatTheControlsSay) {
#if !SHIZUKU_TEST_XTEST
  GTEST_SKIP() << "built without XTest (libxtst-dev)";
#else
  if (getenv("SHIZUKU_WINDOW_TEST") == nullptr || getenv("DISPLAY") == nullptr) {
    GTEST_SKIP() << "needs an X server: ctest -R RenderWindow runs it under xvfb-run";
  }
  Display* dpy = XOpenDisplay(nullptr);
  ASSERT_NE(dpy, nullptr);
  // Two movable cups and a tap with no schedule (only the keys open it).
  const std::string scene = TempPath("keys.scene");
  FILE* f = fopen(scene.c_str(), "w");
  ASSERT_NE(f, nullptr);
  fputs(
      "[scene]\nname = keys-cups\nduration = 60\n"
      "[container left]\nshape = cylinder\nradius = 3\nheight = 8\nposition = -8 4.2 0\n"
      "movable = yes\n"
      "[container right]\nshape = cylinder\nradius = 3\nheight = 8\nposition = 8 4.2 0\n"
      "movable = yes\n"
      "[source tap]\nposition = -8 20 0\nrate = 50\n",
      f);
  fclose(f);
  const std::string log = TempPath("keys.log"), out = TempPath("keys.txt");
  const pid_t pid = Spawn({scene, "--platform", "x11", "--size", "640x480", "--record", log}, out);
  const Window win = WaitForWindow(dpy, "shizuku-demo: keys-cups");
  ASSERT_NE(win, 0u) << "no shizuku-demo window appeared";
  usleep(500000);
  XSetInputFocus(dpy, win, RevertToParent, CurrentTime);
  int ox = 0, oy = 0;
  Window child;
  XTranslateCoordinates(dpy, win, DefaultRootWindow(dpy), 0, 0, &ox, &oy, &child);
  auto key = [&](KeySym sym) {
    const KeyCode k = XKeysymToKeycode(dpy, sym);
    XTestFakeKeyEvent(dpy, k, True, CurrentTime);
    XTestFakeKeyEvent(dpy, k, False, CurrentTime);
    XFlush(dpy);
    usleep(150000);
  };
  auto wheel = [&]() {
    XTestFakeButtonEvent(dpy, 4, True, CurrentTime);
    XTestFakeButtonEvent(dpy, 4, False, CurrentTime);
    XFlush(dpy);
    usleep(150000);
  };
  auto hud_pixels = [&]() {
    XImage* img = XGetImage(dpy, win, 0, 0, 200, 60, AllPlanes, ZPixmap);
    std::vector<unsigned long> px;
    if (img == nullptr) return px;
    for (int y = 0; y < 60; y += 2) {
      for (int x = 0; x < 200; x += 2) px.push_back(XGetPixel(img, x, y));
    }
    XDestroyImage(img);
    return px;
  };
  key(XK_o);  // the tap opens
  usleep(400000);
  key(XK_o);  // and closes
  wheel();    // tips the selected cup (the first)
  key(XK_Tab);
  wheel();  // now the second
  // Right-drag tilts the selected cup too.
  XTestFakeMotionEvent(dpy, -1, ox + 320, oy + 240, CurrentTime);
  XTestFakeButtonEvent(dpy, 3, True, CurrentTime);
  for (int i = 1; i <= 10; ++i) {
    XTestFakeMotionEvent(dpy, -1, ox + 320 + 4 * i, oy + 240, CurrentTime);
    XFlush(dpy);
    usleep(30000);
  }
  XTestFakeButtonEvent(dpy, 3, False, CurrentTime);
  XFlush(dpy);
  usleep(150000);
  const std::vector<unsigned long> with_hud = hud_pixels();
  key(XK_h);  // the heads-up text goes away
  usleep(200000);
  const std::vector<unsigned long> without_hud = hud_pixels();
  key(XK_s);  // splashes on from the next reset
  key(XK_m);  // the conventional model (the scene restarts)
  key(XK_r);  // reset
  usleep(300000);
  key(XK_q);
  const int rc = WaitExit(pid, 30);
  XCloseDisplay(dpy);
  ASSERT_EQ(rc, 0) << Test_ReadFile(out);
  ASSERT_FALSE(with_hud.empty());
  EXPECT_NE(with_hud, without_hud) << "h did not hide the heads-up text";
  const std::string text = Test_ReadFile(log);
  const size_t open = text.find(" tap 0 open\n"), closed = text.find(" tap 0 closed\n");
  EXPECT_NE(open, std::string::npos) << text;
  EXPECT_NE(closed, std::string::npos) << text;
  EXPECT_LT(open, closed);
  // The poses sent: the wheel tipped cup 0 by 5 degrees, then (after Tab) cup 1; then the
  // right-drag to the right tipped cup 1's top towards +x (theta below the wheel's 5).
  bool wheel0 = false, wheel1 = false, tipped_right = false;
  for (size_t at = text.find(" pose "); at != std::string::npos; at = text.find(" pose ", at + 1)) {
    int index = -1;
    double x, y, z, theta, phi, psi;
    if (sscanf(text.c_str() + at, " pose %d %lf %lf %lf %lf %lf %lf", &index, &x, &y, &z, &theta,
               &phi, &psi) != 7) {
      continue;
    }
    wheel0 |= index == 0 && theta == 5.0 && x == -8.0;
    wheel1 |= index == 1 && theta == 5.0 && x == 8.0;
    tipped_right |= index == 1 && theta < 4.0;
  }
  EXPECT_TRUE(wheel0) << text;
  EXPECT_TRUE(wheel1) << text;
  EXPECT_TRUE(tipped_right) << text;
  EXPECT_NE(text.find(" splash on\n"), std::string::npos) << text;
  EXPECT_NE(text.find(" model conventional\n"), std::string::npos) << text;
  EXPECT_NE(text.find(" reset\n"), std::string::npos) << text;
  EXPECT_NE(Test_ReadFile(out).find("conventional model"), std::string::npos) << Test_ReadFile(out);
  unlink(scene.c_str());
  unlink(log.c_str());
  unlink(out.c_str());
#endif
}

}  // namespace
}  // namespace test_render
}  // namespace shizuku

#endif  // SHIZUKU_TEST_RENDER
