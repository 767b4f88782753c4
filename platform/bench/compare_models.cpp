#include "platform/bench/compare_models.h"

#include <algorithm>
#include <cstdio>
#include <memory>

#include "shizuku/world.h"

namespace shizuku {
namespace {

constexpr const char* kNames[kCompareVariants] = {"key, no splashes",    "key, splashes",
                                                  "conventional",        "marching cubes",
                                                  "key, marching cubes", "key, group splashes"};
constexpr int kMarchingCubes = 3, kKeyMarchingCubes = 4, kGroupSplashes = 5;
// Per round: every variant untimed (full frames), then every variant with the pass timed.
constexpr int kRunsPerRound = 2 * kCompareVariants;

double MedianOfRounds(double* v) {
  std::sort(v, v + kCompareRounds);
  return v[kCompareRounds / 2];
}

}  // namespace

namespace {

bool Fits(SceneDesc* conventional, int per_ml, size_t world_bytes) {
  conventional->particles_per_ml = per_ml;
  return World<Fixed>::BufferBytes(*conventional) <= world_bytes &&
         World<float>::BufferBytes(*conventional) <= world_bytes &&
         World<double>::BufferBytes(*conventional) <= world_bytes &&
         World_DefaultCapacity(*conventional).grains <= kRenderEnvelopeMaxVertices / 4;
}

}  // namespace

int CompareModels_LargestPerMl(const SceneDesc& scene, size_t world_bytes) {
  // A SceneDesc is tens of KiB: the copy goes on the heap. Both needs grow with N.
  std::unique_ptr<SceneDesc> conventional(new SceneDesc(scene));
  conventional->model = ModelKind::kConventional;
  int lo = 0, hi = 1000;  // Fits(lo) (or lo = 0); the answer is in lo..hi
  if (Fits(conventional.get(), hi, world_bytes)) return hi;
  while (hi - lo > 1) {
    const int mid = (lo + hi) / 2;
    if (Fits(conventional.get(), mid, world_bytes)) {
      lo = mid;
    } else {
      hi = mid;
    }
  }
  return lo;
}

void CompareModels_Begin(CompareModels* c, int per_ml, const SceneDesc& scene) {
  *c = CompareModels{};
  c->per_ml = per_ml;
  c->features = scene.features;
  c->model = scene.model;
  c->scene_per_ml = scene.particles_per_ml;
}

bool CompareModels_Next(CompareModels* c, SceneDesc* scene, Renderer* renderer) {
  if (c->next == kCompareRounds * kRunsPerRound) {
    Renderer_TimeFallingPass(renderer, false);
    c->metaballs = false;
    scene->features = c->features;
    scene->model = c->model;
    scene->particles_per_ml = c->scene_per_ml;
    return false;
  }
  const int i = c->next++;
  c->round = i / kRunsPerRound;
  c->timed = i % kRunsPerRound >= kCompareVariants;
  c->variant = (i % kCompareVariants + c->round) % kCompareVariants;
  Renderer_TimeFallingPass(renderer, c->timed);
  const uint32_t no_splash =
      c->features & ~static_cast<uint32_t>(kFeatureSplash | kFeatureSplashGroups);
  scene->features = c->variant == 1 ? no_splash | kFeatureSplash
                    : c->variant == kGroupSplashes
                        ? no_splash | kFeatureSplash | kFeatureSplashGroups
                        : no_splash;
  const bool conventional = c->variant == 2 || c->variant == kMarchingCubes;
  scene->model = conventional ? ModelKind::kConventional : ModelKind::kKey;
  c->metaballs = c->variant == kMarchingCubes || c->variant == kKeyMarchingCubes;
  scene->particles_per_ml = c->per_ml;
  return true;
}

bool CompareModels_Record(CompareModels* c, const CompareRun& run, uint32_t quads) {
  const int v = c->variant, r = c->round;
  if (run.volume_error_ul != 0) {
    fprintf(stderr, "shizuku-demo: %s: volume error %lld uL\n", kNames[v],
            static_cast<long long>(run.volume_error_ul));
    return false;
  }
  if (run.frames_dropping > 0) {
    fprintf(stderr,
            "shizuku-demo: %s: falling liquid not all drawn in %lld frames (more than %u quads "
            "in the air at once): the comparison needs a smaller N\n",
            kNames[v], static_cast<long long>(run.frames_dropping), quads);
    return false;
  }
  const double frames = static_cast<double>(run.frames > 0 ? run.frames : 1);
  if (c->timed) {
    for (int k = 0; k < 3; ++k)
      c->falling[v][k + 1][r] = static_cast<double>(run.falling_ns[k]) / 1e3 / frames;
    c->falling[v][0][r] = c->falling[v][1][r] + c->falling[v][2][r] + c->falling[v][3][r];
  } else {
    c->frame_median[v][r] = run.frame_median_ms;
    c->frame_mean[v][r] = run.frame_mean_ms;
  }
  return true;
}

void CompareModels_Print(CompareModels* c, const SceneDesc& scene, const Platform& display) {
  double med[kCompareVariants], mean[kCompareVariants], fall[kCompareVariants][4];
  for (int v = 0; v < kCompareVariants; ++v) {
    med[v] = MedianOfRounds(c->frame_median[v]);
    mean[v] = MedianOfRounds(c->frame_mean[v]);
    for (int k = 0; k < 4; ++k) fall[v][k] = MedianOfRounds(c->falling[v][k]);
  }
  printf("compare-models %s %dx%d (%s), conventional at N = %d/mL: %d rounds, in turn\n",
         scene.name, display.width, display.height, display.name, c->per_ml, kCompareRounds);
  printf("  %-19s %12s %11s %7s   %s\n", "", "frame median", "frame mean", "fps",
         "falling liquid, us per frame = steps + geometry + pass");
  for (int v = 0; v < kCompareVariants; ++v) {
    printf("  %-19s %9.3f ms %8.3f ms %7.1f   %6.1f = %5.1f + %5.1f + %5.1f\n", kNames[v], med[v],
           mean[v], mean[v] > 0 ? 1000.0 / mean[v] : 0.0, fall[v][0], fall[v][1], fall[v][2],
           fall[v][3]);
  }
  for (int v : {0, 1, kGroupSplashes}) {
    printf("  conventional / %-19s full frame %.2fx (median) %.2fx (mean); falling liquid %.2fx\n",
           kNames[v], med[v] > 0 ? med[2] / med[v] : 0.0, mean[v] > 0 ? mean[2] / mean[v] : 0.0,
           fall[v][0] > 0 ? fall[2][0] / fall[v][0] : 0.0);
  }
  printf("  marching cubes / key, no splashes: full frame %.2fx (median); falling liquid %.2fx\n",
         med[0] > 0 ? med[kMarchingCubes] / med[0] : 0.0,
         fall[0][0] > 0 ? fall[kMarchingCubes][0] / fall[0][0] : 0.0);
  printf(
      "  group splashes / per-droplet splashes: full frame %.2fx (median); falling liquid %.2fx\n",
      med[1] > 0 ? med[kGroupSplashes] / med[1] : 0.0,
      fall[1][0] > 0 ? fall[kGroupSplashes][0] / fall[1][0] : 0.0);
}

}  // namespace shizuku
