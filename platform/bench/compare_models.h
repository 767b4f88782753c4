// --compare-models N (shizuku-demo): the thesis's comparison (its table 4.1: the
// conventional model, key particles without splashes, key particles with splashes; and its
// reference [20], the conventional particles drawn as metaballs by marching cubes, with key
// particles so drawn beside it; and its ch. 3.5.1's splashes as groups, the scene's `groups`)
// in one process, in turn, the order rotating by round. Two figures
// per run:
//  * the full frame (steps + mesh + draw + glFinish, one frame per step), median and mean;
//  * the falling liquid's own cost per frame: the steps, building its geometry (envelope
//    meshes and droplets, or the particle quads) and its pass on the GPU (upload + draw,
//    between two glFinish), summed over the run and divided by the frames. This is what the
//    thesis compared ("the processing speed of the liquid in the falling state"); a separate
//    run, because the two glFinish stall the pipeline and would distort the full frame.
//
// The demo runs the scene; this file says which run comes next, keeps the figures and prints
// the table. Each call is quick: the runs go frame by frame through the demo's app loop.
#pragma once

#include <cstddef>
#include <cstdint>

#include "platform/display/display.h"
#include "render_gles/renderer.h"
#include "shizuku/scene.h"

namespace shizuku {

constexpr int kCompareRounds = 5;
/// key without splashes, key with, conventional, conventional and key by marching cubes, key
/// with splashes as groups
constexpr int kCompareVariants = 6;

/// One run's figures, as the demo measured them.
struct CompareRun {
  int64_t frames;
  double frame_median_ms, frame_mean_ms;
  int64_t falling_ns[3];  ///< steps, the falling geometry, its GPU pass: sums over the run
  int64_t volume_error_ul;
  int64_t frames_dropping;  ///< frames whose falling liquid did not all fit the buffer
};

struct CompareModels {
  int per_ml;   ///< the conventional model's N
  int next;     ///< runs started so far
  int variant;  ///< the run in progress
  int round;
  bool timed;      ///< this run times the falling pass
  bool metaballs;  ///< this run draws its falling liquid by marching cubes
  uint32_t features;
  ModelKind model;
  int scene_per_ml;  ///< the scene's own, restored at the end
  double frame_median[kCompareVariants][kCompareRounds];
  double frame_mean[kCompareVariants][kCompareRounds];
  double falling[kCompareVariants][4][kCompareRounds];  ///< total, steps, geometry, pass
};

/// The largest N (1..1000) the comparison can run `scene` at, 0 if none: the conventional
/// run's world fits `world_bytes` in every scalar type (World<R>::BufferBytes), and every
/// particle its pool may hold fits the renderer's largest falling-liquid buffer
/// (kRenderEnvelopeMaxVertices / 4 quads: a particle left undrawn spoils the run).
int CompareModels_LargestPerMl(const SceneDesc& scene, size_t world_bytes);
void CompareModels_Begin(CompareModels* c, int per_ml, const SceneDesc& scene);
/// Sets up the next run: the scene the world is built from (splashes, model, N) and whether
/// the renderer times the falling pass. False when every run is done: the scene and the
/// renderer are then as they were.
bool CompareModels_Next(CompareModels* c, SceneDesc* scene, Renderer* renderer);
/// The figures of the run just finished. False, with one line on stderr, when the run does
/// not count: a volume error, or falling liquid left undrawn (`quads` the buffer holds).
bool CompareModels_Record(CompareModels* c, const CompareRun& run, uint32_t quads);
/// The table: each variant's medians over the rounds, and the conventional model's ratios.
void CompareModels_Print(CompareModels* c, const SceneDesc& scene, const Platform& display);

}  // namespace shizuku
