// shizuku_render: draws one scene with OpenGL ES 2.0 (WebGL 1 compatible: buffer objects
// only, no extensions). It draws what the core produced and computes no physics.
//
// What is drawn, in order (docs/rendering.md):
//   opaque:       the table, the taps (a pipe per source, its knob green when open), the
//                 stirring rods
//   translucent:  the spilled puddle; the falling liquid (the core's envelope meshes, or the
//                 conventional model's camera-facing particle quads; with dyes each
//                 particle in its own mixture's colour where the frame gives one); then
//                 the containers from the farthest to the nearest, each as the liquid body
//                 (its inner solid below the level plane, with the flat top; with surface
//                 waves below the displaced surface, whose mesh is lit on its own; coloured
//                 by its dye grid where the frame has one; a concave container's parts each
//                 below its own level, with the flows between them as tubes), glass back
//                 faces (depth-tested against the liquid: those behind it are not shaded;
//                 RenderLayers::glass_after_liquid off draws them before the liquid), glass
//                 front faces and the rim highlight
//   overlay:      the heads-up text (built-in 5x7 font)
//
// GPU memory is fixed at Renderer_Create: one static vertex/index buffer pair for all the
// scene's fixed geometry, one dynamic pair for the envelope meshes, one dynamic vertex
// buffer for the liquid bodies and one for the text; with `color`, a dye texture per
// container (updated only when its grid's version changes) and a dynamic buffer of the
// envelope meshes' vertex colours. Nothing is allocated per frame.
#pragma once

#include <cstddef>
#include <cstdint>

#include "render_gles/render_math.h"
#include "render_gles/render_surface.h"
#include "shizuku/envelope.h"
#include "shizuku/scene.h"
#include "shizuku/world.h"

namespace shizuku {

/// The falling liquid's mesh: at least this many vertices (key-particle envelopes and
/// droplets), more for a run whose conventional model needs them (RenderConfig_ForRun).
constexpr uint32_t kRenderEnvelopeVertices = 16384;
/// 16-bit indices: one draw call addresses at most this many vertices.
constexpr uint32_t kRenderEnvelopeMaxVertices = 65536;
constexpr uint32_t kRenderLiquidVertices = 65536;  ///< all liquid bodies of one frame
constexpr int kRenderHudChars = 2048;              ///< characters of heads-up text

/// Dye grids (a container's DyeField, docs/rendering.md "Dye textures"): at most this many
/// columns per side and layers (the core's kDyeGridMax and kDyeLayersMax), and the floats
/// of one container's absorbances (RGB per column and layer).
constexpr int kRenderDyeGridMax = 16;
constexpr int kRenderDyeLayersMax = 4;
constexpr int kRenderDyeGridFloats =
    kRenderDyeGridMax * kRenderDyeGridMax * kRenderDyeLayersMax * 3;
/// 1/cm: the largest absorbance a dye texture holds (texel = A / this, 8 bits; larger
/// clamps). e^-4 = 1.8 % of the light is left after 1 cm of it.
constexpr float kRenderDyeAbsorbanceMax = 4.0f;

/// One convex part of a concave container (parts.h) as the core left it.
struct RenderPart {
  float level;      ///< cm above C along world up (container frame), as RenderContainer::level
  float volume_ml;  ///< liquid resting in it; 0 draws none
};

/// The liquid running through the opening at the top of part j (between parts j and j + 1):
/// drawn from `start` along `direction` for `reach` cm, a wall flow as a rivulet in the
/// wall's trough of a half-round section's area, a falling flow as a round stream of `radius`
/// (Geom_FlowTube). reach 0: none.
struct RenderFlow {
  bool wall;     ///< along the wall (FlowKind::kWall); false: falling straight down
  V3 start;      ///< cm, container frame: where it leaves the opening
  V3 direction;  ///< unit, container frame
  float reach;   ///< cm: how far its front has got
  float radius;  ///< cm: the stream's (a wall flow's: of its half-round section)
};

/// One container as the core left it after a step.
struct RenderContainer {
  V3 position;                ///< C, cm, world
  V3 axis_x, axis_y, axis_z;  ///< rotation columns: the container's axes in the world
  V3 up_local;                ///< world up in container coordinates
  float level;                ///< cm: the liquid's level above C (world height)
  float volume_ml;            ///< liquid inside; 0 draws no liquid
  SurfaceField surface;       ///< the core's surface waves; field null: a flat top
  /// With dyes or solutes (`color`, `chemistry`): the liquid is drawn in `mix`, not the
  /// palette's colour.
  bool dyed;
  float mix[3];  ///< the mean mixture's 1-cm transmittance, dyes and indicators (render_dyes.h)
  /// With `chemistry`: the indicators' 1-cm absorbance at the mean mixture's pH (-ln T per
  /// channel, 1/cm). A dye grid holds the dyes alone; this is added to it uniformly, as if
  /// the indicators were mixed evenly (the solutes have no grid of their own).
  float indicator_absorbance[3];
  /// With a dye grid (`dyed` too): each column's and layer's 1-cm absorbance, -ln T per
  /// channel, 1/cm: [((layer * n*n) + j * n + i) * 3 + channel], dry columns filled from
  /// the nearest wet one. Null: the liquid is drawn in `mix` alone.
  const float* dye_absorbance;
  int dye_n;                     ///< columns per side, 1..kRenderDyeGridMax
  int dye_layers;                ///< slices of each column's depth, layer 0 at the surface
  float dye_cell_x, dye_cell_z;  ///< cm, a column's sides (local x and z, grid centred on the axis)
  uint32_t dye_version;          ///< changes whenever the absorbances change (uploaded then)
  /// A concave container's convex parts (World::parts): each part's liquid is its own solid
  /// below its own level, and the flows between them are drawn; 0 (a convex container): one
  /// solid below `level`. A count other than the renderer's split of the scene's profile
  /// draws the one solid too.
  int part_count;
  RenderPart parts[kMaxParts];
  RenderFlow flows[kMaxParts - 1];  ///< flows[j]: between parts j and j + 1
};

/// A stirring rod: a solid cylinder along its local +y about its centre (the scene gives
/// its radius and length).
struct RenderRod {
  V3 position;                ///< cm, world: the centre of its axis
  V3 axis_x, axis_y, axis_z;  ///< rotation columns: its axes in the world
};

/// Everything that changes from frame to frame.
struct RenderFrame {
  int container_count;
  RenderContainer containers[kMaxContainers];
  int source_count;
  bool source_open[kMaxSources];
  int rod_count;
  RenderRod rods[kMaxRods];
  float ground_ml;             ///< spilled on the table (the puddle's volume)
  float puddle_x, puddle_z;    ///< cm, where the puddle is centred
  bool puddle_dyed;            ///< with `color`: the puddle is drawn in `puddle_mix`
  float puddle_mix[3];         ///< 1-cm transmittance of what was spilled (its dye amounts)
  const MeshBuffer* envelope;  ///< the falling liquid (Envelope_BuildMesh), or null
  bool falling_dyed;           ///< with `color` and liquid in the air: drawn in `falling_mix`
  float falling_mix[3];        ///< 1-cm transmittance of all the liquid in the air (mean)
  /// With `color`: each of `envelope`'s vertices' colour, RGBA8 (its particle's mixture as
  /// Render_LiquidColour draws it; A unused), which then replaces `falling_mix`; null: none.
  const uint8_t* falling_rgba;
  bool conventional;  ///< `envelope` holds the conventional model's particle quads
  int selected;       ///< container drawn with a highlighted rim; -1: none
  const char* hud;    ///< heads-up text, lines split by '\n'; null: none
};

/// What to draw (tests turn parts off to find the pixels each part covers).
struct RenderLayers {
  bool table = true;
  bool taps = true;
  bool rods = true;
  bool puddle = true;
  bool envelope = true;
  bool glass = true;
  bool liquid = true;
  bool hud = true;
  /// Draw the table as a background (no depth test) when nothing reaches below its top and
  /// the eye is above it: the same picture, and a third of the table's cost on a software
  /// rasteriser. False: always with the depth test (the tests compare the two).
  bool table_background = true;
  /// Each container's liquid before its glass's back faces: the liquid's depth then hides
  /// the back faces behind it, which are not shaded (seen through the liquid, that far wall
  /// is no longer drawn: a few levels of colour). False: back faces, liquid, front faces.
  bool glass_after_liquid = true;
};

/// Counters of the last Renderer_Draw.
struct RenderStats {
  int draw_calls;
  uint32_t envelope_vertices;
  uint32_t envelope_segments_dropped;  ///< left out by Envelope_BuildMesh (buffer full)
  uint32_t liquid_vertices;
  uint32_t surface_vertices;  ///< of liquid_vertices, those of displaced surfaces (3 a triangle)
  int liquid_overflow;        ///< containers whose liquid did not fit (not drawn)
  int texture_uploads;        ///< dye grids uploaded (only those whose version changed)
  int dye_grids_drawn;        ///< containers whose liquid took its colour from a dye texture
  bool table_as_background;   ///< the table went without the depth test this frame
  bool falling_per_particle;  ///< the falling liquid took each vertex's colour (falling_rgba)
  /// With Renderer_TimeFallingPass on: the falling liquid's pass (upload + draw), from a
  /// glFinish before it to a glFinish after it, nanoseconds; 0 otherwise.
  int64_t falling_pass_ns;
};

/// Colours derived from the scene (RGBA 0..1): each container's glass and liquid, the
/// falling liquid, the puddle.
struct RenderPalette {
  float glass[kMaxContainers][4];
  float liquid[kMaxContainers][4];
  float stream[4];
};
RenderPalette Render_Palette(const SceneDesc& scene);
/// The colour liquid of 1-cm transmittance c (RGBA) is drawn in: denser and more saturated
/// than c, so that pale water does not look grey against the table.
void Render_LiquidColour(const float* c, float* out);

/// The default view of a scene: from the front (+z), somewhat above, everything that the
/// scene places (containers, rods, their tracks, taps) in the picture.
Camera Render_DefaultCamera(const SceneDesc& scene, int width, int height);

struct Renderer;

/// The run a renderer is drawn for: what decides how big its per-frame buffers must be.
/// Zero-initialised means "the scene as it is": both models may run (the demo's `m` switches
/// at run time), the scene's N, the world's default pools.
struct RenderRun {
  bool key_only;         ///< only the key-particle model runs (no particle quads)
  int particles_per_ml;  ///< the conventional model's N; 0: the scene's
  /// The conventional world's pools (World::Init's capacity profile): one quad a grain;
  /// null: World_DefaultCapacity at the run's N.
  const WorldCapacity* conventional_pools;
};

/// Sizes of the renderer's buffers, fixed at Renderer_Create (RenderConfig_ForRun fills it).
struct RenderConfig {
  /// The falling liquid's mesh, vertices: kRenderEnvelopeVertices (the key-particle model's
  /// envelopes and droplets), or a quad for every particle the conventional model's pool
  /// holds, at most kRenderEnvelopeMaxVertices (16384 quads; beyond that quads are dropped
  /// and counted).
  uint32_t falling_vertices;
  uint32_t falling_indices;  ///< 16-bit; at least 6 per quad
};
RenderConfig RenderConfig_ForRun(const SceneDesc& scene, const RenderRun& run);

/// Needs a current GLES 2.0 context. Builds the scene's fixed geometry and every buffer, the
/// per-frame ones as `config` says. Null on failure, with a one-line reason in `error`.
Renderer* Renderer_Create(const SceneDesc& scene, const RenderConfig& config, char* error,
                          size_t error_size);
void Renderer_Destroy(Renderer* r);

/// Draws one frame into the current framebuffer (width x height pixels).
void Renderer_Draw(Renderer* r, const RenderFrame& frame, int width, int height);

/// An empty mesh over the renderer's own CPU buffer for the falling liquid (sized by the
/// RenderConfig at Renderer_Create): build into it, then pass it in the frame.
MeshBuffer Renderer_EnvelopeBuffer(Renderer* r);

Camera* Renderer_Camera(Renderer* r);
RenderLayers* Renderer_Layers(Renderer* r);
RenderStats Renderer_Stats(const Renderer* r);
/// The passes of a frame, in the order Renderer_Draw begins them (the containers' three
/// interleave: each container's back faces, liquid and front faces in turn).
enum class RenderPass : uint8_t {
  kClear,       ///< state and the clear
  kTable,       ///< the table (opaque)
  kTaps,        ///< the taps (opaque)
  kRods,        ///< the stirring rods (opaque)
  kPuddle,      ///< the spilled puddle
  kFalling,     ///< the falling liquid (upload and draw)
  kUpload,      ///< the containers' liquid meshes built on the CPU and uploaded
  kGlassBack,   ///< a container's glass seen from inside (its far side)
  kLiquid,      ///< a container's liquid body and surface
  kGlassFront,  ///< a container's glass front faces and rim
  kHud,         ///< the heads-up text
  kEnd,         ///< the frame is done (the hook's last call of a frame)
};
constexpr int kRenderPassCount = static_cast<int>(RenderPass::kEnd);
/// The pass's name as the benchmarks print it ("glass back").
const char* RenderPass_Name(RenderPass p);
/// Called by Renderer_Draw as each pass begins (the last call: kEnd), with `user`; a
/// benchmark's glFinish and clock there time each pass, or its stencil set-up counts one
/// pass's fragments. Null (the default): no call.
using RenderPassHook = void (*)(void* user, RenderPass pass);
void Renderer_SetPassHook(Renderer* r, RenderPassHook hook, void* user);

/// Benchmarks: time the falling liquid's pass on its own (RenderStats::falling_pass_ns).
/// Costs two glFinish a frame, which stall the pipeline: off for frame-rate figures.
void Renderer_TimeFallingPass(Renderer* r, bool on);
/// The first GL error since the last call (0: none), as glGetError gives it.
unsigned Renderer_GlError();

}  // namespace shizuku
