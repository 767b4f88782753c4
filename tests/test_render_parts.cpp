// The renderer's side of concave containers (render_parts.h): each convex part's liquid below
// its own level, the flows between parts as tubes, and flask-pour's pictures (an Erlenmeyer
// poured into a beaker, then laid on its side). Headless, as test_render.cpp.
#if SHIZUKU_TEST_RENDER

#include <GLES2/gl2.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "platform/common/png_write.h"
#include "platform/demo/demo_hud.h"
#include "platform/display/display.h"
#include "render_gles/render_frame.h"
#include "render_gles/render_geometry.h"
#include "render_gles/render_parts.h"
#include "render_gles/renderer.h"
#include "shizuku/scene.h"
#include "shizuku/world.h"

namespace shizuku {
namespace test_render_parts {
namespace {

SceneDesc Load(const char* name) {
  SceneDesc d;
  EXPECT_TRUE(Scene_LoadBuiltin(name, &d, nullptr)) << name;
  return d;
}

// A world of `desc` after `steps` steps (its memory kept with it).
template <class R>
struct PartsRun {
  SceneDesc desc;
  World<R> world;
  std::vector<unsigned char> buffer;
  PartsRun(const SceneDesc& d, int steps)
      : desc(d), world(), buffer(World<R>::BufferBytes(d) + 64) {
    EXPECT_EQ(world.Init(desc, buffer.data(), buffer.size()), WorldError::kOk);
    for (int i = 0; i < steps; ++i) world.Step();
  }
};

int Steps(const SceneDesc& d, double seconds) {
  return static_cast<int>(seconds * d.step_hz + 0.5);
}

int FlaskIndex(const World<double>& w) {
  for (int i = 0; i < w.container_count(); ++i) {
    if (w.parts(i) != nullptr) return i;
  }
  return -1;
}

TEST(RenderParts, AConvexContainerIsOnePartAndAConcaveOneItsCoresParts) {
  const SceneDesc desc = Load("flask-pour");
  for (int i = 0; i < desc.container_count; ++i) {
    const ContainerDesc& d = desc.containers[i];
    const ContainerGeom g = ContainerGeom_FromDesc(d);
    ContainerGeom parts[kMaxParts];
    const int n = ContainerGeom_Parts(d, g, parts);
    int starts[kMaxParts + 1];
    EXPECT_EQ(n, Container_SplitProfile(d, starts)) << d.name;
    if (n == 1) {
      EXPECT_EQ(parts[0].count, g.count);
      continue;
    }
    // The parts follow each other along the axis, from the bottom to the rim.
    EXPECT_FLOAT_EQ(parts[0].y[0], g.y[0]);
    EXPECT_FLOAT_EQ(parts[n - 1].y[parts[n - 1].count - 1], g.y[g.count - 1]);
    for (int k = 0; k + 1 < n; ++k) {
      EXPECT_FLOAT_EQ(parts[k].y[parts[k].count - 1], parts[k + 1].y[0]);
      EXPECT_FLOAT_EQ(parts[k].r[parts[k].count - 1], parts[k + 1].r[0]);
    }
  }
}

// Every part's drawn liquid (its solid clipped by its own level) holds the core's volume of
// that part, upright, tipped over the beaker and laid on the side.
TEST(RenderParts, EachPartsLiquidHoldsTheCoresVolumeOfThatPart) {
  const SceneDesc desc = Load("flask-pour");
  static LiquidSolid solid;
  static LiquidClipScratch scratch;
  static MeshVertex out[kRenderLiquidVertices];
  int checked = 0;
  for (double t : {0.5, 3.2, 3.5, 9.0, 11.5}) {
    PartsRun<double> run(desc, Steps(desc, t));
    const int i = FlaskIndex(run.world);
    ASSERT_GE(i, 0);
    const ContainerParts<double>& ps = *run.world.parts(i);
    const ContainerState<double>& c = run.world.container(i);
    ContainerGeom parts[kMaxParts];
    ASSERT_EQ(
        ContainerGeom_Parts(desc.containers[i], ContainerGeom_FromDesc(desc.containers[i]), parts),
        ps.count);
    for (int k = 0; k < ps.count; ++k) {
      const double core = static_cast<double>(ps.part[k].volume_ul) / 1000.0;
      if (core < 2) continue;
      LiquidSolid_Build(parts[k], kRenderSectors, &solid);
      const LiquidClipInfo info =
          Liquid_Clip(solid, Render_ToV3(c.up_local), static_cast<float>(ps.part[k].level),
                      &scratch, out, kRenderLiquidVertices);
      ASSERT_FALSE(info.overflow);
      const double ml = Mesh_SoupVolume(out, info.vertices);
      EXPECT_NEAR(ml, core, 0.02 * core + 0.3) << "t " << t << " part " << k;
      ++checked;
    }
  }
  EXPECT_GE(checked, 5);
}

// A bottle filled into its neck, upright and tipped: where the body's and the neck's liquids
// meet through the opening, its disc is drawn from neither side (below their lower level),
// and the parts' meshes together still hold both parts' volumes.
TEST(RenderParts, WhereTwoPartsLiquidsMeetTheOpeningIsNotDrawn) {
  for (const char* tilt : {"0 0", "35 0"}) {
    const std::string text = std::string(
                                 "[container bottle]\nshape = profile\nprofile = bottle\n"
                                 "position = 0 8 0\nvolume = 545\ntilt = ") +
                             tilt + "\n";
    SceneDesc desc;
    ASSERT_TRUE(Scene_Parse(text.data(), text.size(), "bottle.scene", &desc, nullptr)) << text;
    PartsRun<double> run(desc, 240);  // settled
    const ContainerParts<double>& ps = *run.world.parts(0);
    ASSERT_EQ(ps.count, 2);
    ASSERT_GT(ps.part[1].volume_ul, 2000) << "the neck holds liquid";
    const ContainerState<double>& c = run.world.container(0);
    const V3 up = Render_ToV3(c.up_local);
    ContainerGeom parts[kMaxParts];
    ASSERT_EQ(
        ContainerGeom_Parts(desc.containers[0], ContainerGeom_FromDesc(desc.containers[0]), parts),
        2);
    const float y_open = parts[0].y[parts[0].count - 1];
    const float meet = static_cast<float>(std::min(ps.part[0].level, ps.part[1].level));
    static LiquidSolid solid;
    static LiquidClipScratch scratch;
    static MeshVertex out[kRenderLiquidVertices];
    double drawn = 0, core = 0;
    for (int k = 0; k < 2; ++k) {
      LiquidSolid_Build(parts[k], kRenderSectors, &solid);
      const LiquidClipInfo info = Liquid_Clip(solid, up, static_cast<float>(ps.part[k].level),
                                              &scratch, out, kRenderLiquidVertices);
      ASSERT_FALSE(info.overflow);
      int before = 0;
      for (uint32_t t = 0; t < info.vertices; t += 3) {
        before += std::fabs(out[t].position[1] - y_open) < 1e-4f &&
                  std::fabs(out[t + 1].position[1] - y_open) < 1e-4f &&
                  std::fabs(out[t + 2].position[1] - y_open) < 1e-4f;
      }
      EXPECT_GT(before, 10) << tilt << ": part " << k << " has its face on the opening";
      const uint32_t n =
          Liquid_DropOpening(out, info.vertices, kRenderLiquidVertices, y_open, up, meet);
      for (uint32_t t = 0; t < n; t += 3) {
        bool on = true;
        V3 centre{0, 0, 0};
        for (int m = 0; m < 3; ++m) {
          on = on && std::fabs(out[t + m].position[1] - y_open) < 1e-4f;
          centre =
              centre + V3{out[t + m].position[0], out[t + m].position[1], out[t + m].position[2]} *
                           (1.0f / 3);
        }
        if (on) {
          EXPECT_GE(V3_Dot(centre, up), meet - 1e-3f) << tilt << ": part " << k;
        }
      }
      // The two faces dropped are one disc's region seen from both sides: their volumes cancel.
      drawn += Mesh_SoupVolume(out, n);
      core += static_cast<double>(ps.part[k].volume_ul) / 1000.0;
    }
    EXPECT_NEAR(drawn, core, 0.02 * core) << tilt;
  }
}

TEST(RenderParts, AFlowTubeIsAClosedTubeOfItsRadiusAndReach) {
  static MeshVertex v[1024];
  RenderFlow f{};
  f.start = {1.4f, 2.0f, 0};
  f.direction = {0, 1, 0};
  f.reach = 4.0f;
  f.radius = 0.3f;
  const double round = 3.14159265 * 0.3 * 0.3 * 4.0;
  // A falling flow: a round tube (a 12-gon's area: 0.955 of the circle's).
  f.wall = false;
  uint32_t n = Geom_FlowTube(f, kRenderFlowSectors, v, 1024);
  ASSERT_GT(n, 0u);
  EXPECT_NEAR(Mesh_SoupVolume(v, n), round, 0.06 * round);
  // A wall flow up a neck of radius 1.4: a half-round section's volume, in the neck's trough
  // on the +x side (no point farther from the axis than the wall, none past the axis), along
  // its reach.
  f.wall = true;
  n = Geom_FlowTube(f, kRenderFlowSectors, v, 1024);
  ASSERT_GT(n, 0u);
  EXPECT_NEAR(Mesh_SoupVolume(v, n), round / 2, 0.06 * round / 2);
  float deepest = 1e9f;
  for (uint32_t k = 0; k < n; ++k) {
    const float x = v[k].position[0], y = v[k].position[1], z = v[k].position[2];
    EXPECT_LE(std::sqrt(x * x + z * z), 1.4f + 1e-4f);
    EXPECT_GT(x, 0.0f);
    EXPECT_GE(y, 2.0f - 1e-4f);
    EXPECT_LE(y, 6.0f + 1e-4f);
    deepest = std::min(deepest, x);
  }
  // Its free side (the chord) is shallower than a half-round rivulet of its radius would be.
  EXPECT_GT(deepest, 1.4f - 0.3f);
  // Along a cone's wall (widening from 1.4 to 4.3 cm over 7 cm) the section keeps its area.
  f.start = {1.4f, 2.0f, 0};
  f.direction = V3_Normalize(V3{2.9f, -7.0f, 0});
  f.reach = 7.6f;
  n = Geom_FlowTube(f, kRenderFlowSectors, v, 1024);
  ASSERT_GT(n, 0u);
  const double cone = 3.14159265 * 0.3 * 0.3 / 2 * 7.6;
  EXPECT_NEAR(Mesh_SoupVolume(v, n), cone, 0.06 * cone);
  f.start = {1.4f, 2.0f, 0};
  f.direction = {0, 1, 0};
  // Not started, or no room: nothing.
  f.reach = 0;
  EXPECT_EQ(Geom_FlowTube(f, kRenderFlowSectors, v, 1024), 0u);
  f.reach = 4;
  EXPECT_EQ(Geom_FlowTube(f, kRenderFlowSectors, v, 20), 0u);
}

// The frame carries the core's parts and flows; a convex container has none.
TEST(RenderParts, TheFrameCarriesThePartsAndTheFlows) {
  const SceneDesc desc = Load("flask-pour");
  PartsRun<Fixed> run(desc, Steps(desc, 3.5));
  static RenderFrame f;
  f = RenderFrame{};
  RenderFrame_FromWorld(run.world, nullptr, nullptr, &f);
  int concave = 0, flows = 0;
  for (int i = 0; i < run.world.container_count(); ++i) {
    const ContainerParts<Fixed>* ps = run.world.parts(i);
    const RenderContainer& rc = f.containers[i];
    if (ps == nullptr) {
      EXPECT_EQ(rc.part_count, 0);
      continue;
    }
    ++concave;
    ASSERT_EQ(rc.part_count, ps->count);
    for (int k = 0; k < ps->count; ++k) {
      EXPECT_NEAR(rc.parts[k].level, ToDouble(ps->part[k].level), 1e-4);
      EXPECT_NEAR(rc.parts[k].volume_ml, static_cast<double>(ps->part[k].volume_ul) / 1000, 1e-3);
    }
    for (int j = 0; j + 1 < ps->count; ++j) {
      if (!(rc.flows[j].reach > 0)) continue;
      ++flows;
      EXPECT_NEAR(rc.flows[j].reach, ToDouble(ps->flow[j].reach), 1e-4);
      EXPECT_NEAR(rc.flows[j].radius, ToDouble(ps->flow[j].radius), 1e-4);
      EXPECT_EQ(rc.flows[j].wall, ps->flow[j].kind == FlowKind::kWall);
    }
  }
  EXPECT_EQ(concave, 1);
  EXPECT_GE(flows, 1) << "at 3.5 s the flask pours: its neck runs";
}

// The heads-up text gives a concave container's parts and, with `flows`, what runs inside.
TEST(RenderParts, TheHeadsUpTextGivesEachPartsVolume) {
  const SceneDesc desc = Load("flask-pour");
  PartsRun<Fixed> run(desc, Steps(desc, 3.5));
  const ContainerParts<Fixed>& ps = *run.world.parts(0);
  HudText hud;
  const HudFacts facts{"flask-pour", true, false, 210, 60, 0, 0, 0, -1, 2};
  const std::string text = Hud_Build(&hud, facts, run.world);
  char want[96];
  snprintf(want, sizeof want, "flask      %7.1f mL  parts %.1f | %.1f\n",
           static_cast<double>(run.world.container(0).volume_ul) / 1000.0,
           static_cast<double>(ps.part[0].volume_ul) / 1000.0,
           static_cast<double>(ps.part[1].volume_ul) / 1000.0);
  EXPECT_NE(text.find(want), std::string::npos) << text;
  snprintf(want, sizeof want, "  flows %.1f mL",
           static_cast<double>(run.world.Ledger().flows_ul) / 1000.0);
  EXPECT_NE(text.find(want), std::string::npos) << text;
  const size_t beaker = text.find("beaker");
  ASSERT_NE(beaker, std::string::npos) << text;
  const std::string line = text.substr(beaker, text.find('\n', beaker) - beaker);
  EXPECT_EQ(line.find("parts"), std::string::npos) << "a convex container has none: " << line;
}

// ---- flask-pour's pictures (headless EGL) ---------------------------------------------------

constexpr int kW = 640, kH = 480;

class RenderPartsGl : public ::testing::Test {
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
bool RenderPartsGl::ok_ = false;
Platform RenderPartsGl::platform_;

struct Picture {
  std::vector<uint8_t> rgb = std::vector<uint8_t>(kW * kH * 3);
  const uint8_t* At(int x, int y) const { return &rgb[(static_cast<size_t>(y) * kW + x) * 3]; }
};

// flask-pour's world drawn by the default camera; `edit` may change the frame first.
template <class Edit>
Picture Draw(PartsRun<Fixed>& run, const RenderLayers& layers, Edit edit, Camera* camera_out,
             const Camera* camera_in = nullptr) {
  char error[256];
  Renderer* r =
      Renderer_Create(run.desc, RenderConfig_ForRun(run.desc, RenderRun{}), error, sizeof error);
  Picture p;
  EXPECT_NE(r, nullptr) << error;
  if (r == nullptr) return p;
  *Renderer_Layers(r) = layers;
  *Renderer_Camera(r) = camera_in != nullptr ? *camera_in : Render_DefaultCamera(run.desc, kW, kH);
  if (camera_out != nullptr) *camera_out = *Renderer_Camera(r);
  MeshBuffer mesh = Renderer_EnvelopeBuffer(r);
  static RenderFrame f;
  static RenderDyeGrids grids;
  f = RenderFrame{};
  PuddleState puddle;
  PuddleState_Init(&puddle, run.desc);
  RenderFrame_FromWorld(run.world, &mesh, &puddle, &f, Renderer_Camera(r), &grids);
  f.selected = -1;
  f.hud = nullptr;
  edit(&f);
  Renderer_Draw(r, f, kW, kH);
  glFinish();
  EXPECT_EQ(Renderer_GlError(), 0u);
  static uint8_t scratch[kW * kH * 4];
  EXPECT_TRUE(Platform_ReadRgb(kW, kH, p.rgb.data(), scratch));
  Renderer_Destroy(r);
  return p;
}

int Diff(const uint8_t* a, const uint8_t* b) {
  int m = 0;
  for (int k = 0; k < 3; ++k) m = std::max(m, std::abs(static_cast<int>(a[k]) - b[k]));
  return m;
}

// Where a and b differ by more than 24: how many pixels, their mean colour in a, and their
// bounding box (x0, y0, x1, y1).
struct Changed {
  int n = 0;
  double rgb[3] = {0, 0, 0};
  int box[4] = {kW, kH, -1, -1};
};
Changed WhereDifferent(const Picture& a, const Picture& b) {
  Changed c;
  for (int y = 0; y < kH; ++y) {
    for (int x = 0; x < kW; ++x) {
      if (Diff(a.At(x, y), b.At(x, y)) <= 24) continue;
      ++c.n;
      for (int k = 0; k < 3; ++k) c.rgb[k] += a.At(x, y)[k];
      c.box[0] = std::min(c.box[0], x), c.box[1] = std::min(c.box[1], y);
      c.box[2] = std::max(c.box[2], x), c.box[3] = std::max(c.box[3], y);
    }
  }
  for (double& v : c.rgb) v /= c.n > 0 ? c.n : 1;
  return c;
}

// A point of container i's frame on the picture.
bool Project(const Camera& cam, const ContainerState<Fixed>& c, V3 local, float* px, float* py) {
  const V3 world = Render_ToV3(c.pose.position) + Render_ToV3(c.rotation.c0) * local.x +
                   Render_ToV3(c.rotation.c1) * local.y + Render_ToV3(c.rotation.c2) * local.z;
  return Camera_Project(cam, world, kW, kH, px, py);
}

void NoEdit(RenderFrame*) {}

// Mid-pour (3.5 s): the flow along the neck is drawn, blue, inside the neck's part of the
// picture; the cone's liquid is blue; the stream leaves the rim.
TEST_F(RenderPartsGl, FlaskPoursItsConeThroughTheNeckIntoTheBeaker) {
  const SceneDesc desc = Load("flask-pour");
  PartsRun<Fixed> run(desc, Steps(desc, 3.5));
  const ContainerParts<Fixed>& ps = *run.world.parts(0);
  ASSERT_EQ(ps.flow[0].kind, FlowKind::kWall);
  ASSERT_GT(ToDouble(ps.flow[0].reach), 3.0);
  Camera cam;
  const Picture all = Draw(run, RenderLayers{}, NoEdit, &cam);
  const Picture no_flow = Draw(
      run, RenderLayers{}, [](RenderFrame* f) { f->containers[0].flows[0].reach = 0; }, nullptr);
  const Changed flow = WhereDifferent(all, no_flow);
  EXPECT_GT(flow.n, 40) << "the neck's flow covers pixels";
  EXPECT_GT(flow.rgb[2], flow.rgb[0] + 40) << "and is drawn blue";
  // Inside the picture of the neck: the box of its inner space's corners, with a margin.
  const ContainerState<Fixed>& c = run.world.container(0);
  float box[4] = {1e9f, 1e9f, -1e9f, -1e9f};
  for (int k = 0; k < 8; ++k) {
    const V3 corner{(k & 1) ? 1.4f : -1.4f, (k & 2) ? 6.75f : 2.25f, (k & 4) ? 1.4f : -1.4f};
    float x, y;
    ASSERT_TRUE(Project(cam, c, corner, &x, &y));
    box[0] = std::min(box[0], x), box[1] = std::min(box[1], y);
    box[2] = std::max(box[2], x), box[3] = std::max(box[3], y);
  }
  const float margin = 3;
  EXPECT_GE(flow.box[0], box[0] - margin);
  EXPECT_GE(flow.box[1], box[1] - margin);
  EXPECT_LE(flow.box[2], box[2] + margin);
  EXPECT_LE(flow.box[3], box[3] + margin);
  // The cone's liquid: blue where the liquid layer draws, over many pixels.
  RenderLayers no_liquid;
  no_liquid.liquid = false;
  const Changed liquid = WhereDifferent(all, Draw(run, no_liquid, NoEdit, nullptr));
  EXPECT_GT(liquid.n, 500);
  EXPECT_GT(liquid.rgb[2], liquid.rgb[0] + 40);
  // The stream leaving the rim: the falling liquid is drawn just below the rim.
  RenderLayers no_falling;
  no_falling.envelope = false;
  const Picture dry = Draw(run, no_falling, NoEdit, nullptr);
  float rx, ry;
  ASSERT_TRUE(Project(cam, c, {0, 6.75f, 0}, &rx, &ry));
  int below_rim = 0;
  for (int y = static_cast<int>(ry); y < static_cast<int>(ry) + 20 && y < kH; ++y) {
    for (int x = static_cast<int>(rx) - 10; x <= static_cast<int>(rx) + 10; ++x) {
      if (x >= 0 && x < kW) below_rim += Diff(all.At(x, y), dry.At(x, y)) > 24;
    }
  }
  EXPECT_GT(below_rim, 20) << "the stream leaving the rim";
}

// Closer, level with the pour (3.4 s): the stream runs unbroken from just below the rim
// down into the beaker. The picture is written next to the build
// (render-flask-pour-closeup.png; docs/images/flask-pour-closeup-3.4s.png is one).
TEST_F(RenderPartsGl, TheStreamLeavesTheRimIntoTheBeaker) {
  const SceneDesc desc = Load("flask-pour");
  PartsRun<Fixed> run(desc, Steps(desc, 3.4));
  Camera cam = Render_DefaultCamera(desc, kW, kH);
  cam.target = {8, 12, 0};
  cam.eye = Camera_OrbitEye(cam.target, 30, 0, 5 * 3.14159265f / 180);
  cam.z_near = 1;
  cam.z_far = 500;
  const Picture all = Draw(run, RenderLayers{}, NoEdit, nullptr, &cam);
  char error[256];
  const std::string path = std::string(SHIZUKU_BINARY_DIR) + "/render-flask-pour-closeup.png";
  EXPECT_TRUE(Png_WriteRgb(path.c_str(), all.rgb.data(), kW, kH, error, sizeof error)) << error;
  RenderLayers no_falling;
  no_falling.envelope = false;
  const Picture dry = Draw(run, no_falling, NoEdit, nullptr, &cam);
  const ContainerState<Fixed>& c = run.world.container(0);
  float rx, ry, bx, by;
  // The rim's lowest point (tipped towards the flask's local +x, the neck pointing down),
  // where the stream leaves it, and the beaker's rim.
  ASSERT_LT(ToDouble(c.up_local.x), -0.9);
  ASSERT_TRUE(Project(cam, c, {1.4f, 6.75f, 0}, &rx, &ry));
  ASSERT_TRUE(Camera_Project(cam, {10, 9.2f, 0}, kW, kH, &bx, &by));
  ASSERT_GT(by, ry + 60);
  int rows = 0, wet = 0;
  for (int y = static_cast<int>(ry) + 3; y < static_cast<int>(by); ++y, ++rows) {
    bool any = false;
    for (int x = static_cast<int>(std::min(rx, bx)) - 40;
         x <= static_cast<int>(std::max(rx, bx)) + 40; ++x) {
      if (x >= 0 && x < kW && Diff(all.At(x, y), dry.At(x, y)) > 24) any = true;
    }
    wet += any;
  }
  EXPECT_EQ(wet, rows) << "every row between the rim and the beaker crosses the stream";
}

// Laid on its side (9 s): the cone keeps its liquid below the neck's sill, drawn blue; the
// neck, which holds none, shows none at its middle.
TEST_F(RenderPartsGl, FlaskLaidOnItsSideKeepsTheConesLiquid) {
  const SceneDesc desc = Load("flask-pour");
  PartsRun<Fixed> run(desc, Steps(desc, 9.0));
  const ContainerParts<Fixed>& ps = *run.world.parts(0);
  ASSERT_GT(ps.part[0].volume_ul, 50000);
  ASSERT_EQ(ps.part[1].volume_ul, 0);
  Camera cam;
  const Picture all = Draw(run, RenderLayers{}, NoEdit, &cam);
  RenderLayers no_liquid;
  no_liquid.liquid = false;
  const Picture dry = Draw(run, no_liquid, NoEdit, nullptr);
  const ContainerState<Fixed>& c = run.world.container(0);
  // The cone's liquid about the bottom's lower edge (container frame: world up is +x there,
  // the liquid below the level, near the bottom), blue.
  float bx, by;
  ASSERT_TRUE(
      Project(cam, c, {static_cast<float>(ToDouble(ps.part[0].level)) - 1.5f, -5.0f, 0}, &bx, &by));
  const uint8_t* p = all.At(static_cast<int>(bx), static_cast<int>(by));
  EXPECT_GT(Diff(p, dry.At(static_cast<int>(bx), static_cast<int>(by))), 24);
  EXPECT_GT(p[2], p[0] + 40);
  // The neck's middle (on its axis): no liquid drawn there.
  float nx, ny;
  ASSERT_TRUE(Project(cam, c, {0, 4.5f, 0}, &nx, &ny));
  EXPECT_LE(Diff(all.At(static_cast<int>(nx), static_cast<int>(ny)),
                 dry.At(static_cast<int>(nx), static_cast<int>(ny))),
            8);
}

}  // namespace
}  // namespace test_render_parts
}  // namespace shizuku

#endif  // SHIZUKU_TEST_RENDER
