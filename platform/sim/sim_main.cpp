// shizuku-sim: runs a scene headless for its duration and prints a report (CONTRACT.md).
// Links the core only: no GL, no platform backend.
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "platform/common/cli.h"
#include "platform/common/scene_load.h"
#include "platform/common/stats.h"
#include "platform/sim/report_json.h"
#include "platform/sim/report_world.h"
#include "platform/sim/sim_options.h"
#include "platform/sim/sim_trace.h"
#include "shizuku/envelope.h"
#include "shizuku/world.h"

namespace shizuku {
namespace {

[[noreturn]] void Fail(const char* fmt, const char* a, const char* b = "") {
  fputs("shizuku-sim: ", stderr);
  fprintf(stderr, fmt, a, b);
  fputc('\n', stderr);
  exit(2);
}

// One world buffer for any scene this build accepts: a key-particle world needs a few tens of
// KiB; the conventional model at 40 particles per mL can take a few MiB.
alignas(16) unsigned char g_world_buffer[8 << 20];
// Step times in ns: every step of a run up to 2^18 steps (an hour at 60 Hz), a fair sample
// of them beyond.
SampleSet g_step_ns(1 << 18);

// The envelope mesh, built after each step (outside the timed part) to measure how much
// of the falling volume its surface encloses.
constexpr uint32_t kMeshVertices = 65536, kMeshIndices = 6 * 16 * 4096;
MeshVertex g_vertices[kMeshVertices];
uint16_t g_indices[kMeshIndices];
struct EnvelopeStats {
  int64_t steps = 0;
  double sum = 0, min = 1e300, max = 0;
} g_envelope;

template <class R>
void MeasureEnvelope(const World<R>& w) {
  const VolumeLedger l = w.Ledger();
  const int64_t falling = l.falling_ul + l.droplets_ul;  // the mesh holds droplets too
  if (falling <= 0) return;
  MeshBuffer mesh{g_vertices, g_indices, kMeshVertices, kMeshIndices, 0, 0, 0, 0, 0};
  Envelope_BuildMesh(w, &mesh, false);
  if (mesh.segments_dropped != 0) return;
  const double ratio = Mesh_EnclosedVolume(mesh) / (static_cast<double>(falling) / 1000.0);
  ++g_envelope.steps;
  g_envelope.sum += ratio;
  if (ratio < g_envelope.min) g_envelope.min = ratio;
  if (ratio > g_envelope.max) g_envelope.max = ratio;
}

// The world's figures, then what this program measured (step times, the envelope).
template <class R>
void FillReport(const World<R>& w, RunReport* r) {
  Report_FromWorld(w, r);
  r->step_us_median = g_step_ns.median() / 1000.0;
  r->step_us_p99 = g_step_ns.p99() / 1000.0;
  r->envelope_steps = g_envelope.steps;
  r->envelope_ratio_mean =
      g_envelope.steps > 0 ? g_envelope.sum / static_cast<double>(g_envelope.steps) : 0.0;
  r->envelope_ratio_min = g_envelope.steps > 0 ? g_envelope.min : 0.0;
  r->envelope_ratio_max = g_envelope.max;
}

template <class R>
int Run(const SceneDesc& desc, const SimOptions& o, RunReport* report) {
  static World<R> world;
  const WorldError e = world.Init(desc, g_world_buffer, sizeof g_world_buffer);
  if (e != WorldError::kOk) Fail("%s: %s", o.scene, WorldError_Text(e));
  if (o.loop) {
    if (desc.duration.e6 <= 0) Fail("%s: --loop needs a scene duration above 0%s", o.scene);
    world.SetLoop(desc.duration.e6);
  }
  FILE* trace = nullptr;
  if (o.trace != nullptr) {
    trace = fopen(o.trace, "w");
    if (trace == nullptr) Fail("--trace: cannot write '%s': %s", o.trace, strerror(errno));
    Trace_WriteHeader(trace, world);
    Trace_WriteRow(trace, world);
  }
  const double seconds = o.seconds >= 0 ? o.seconds : static_cast<double>(desc.duration.e6) / 1e6;
  const int64_t steps = static_cast<int64_t>(seconds * desc.step_hz + 0.5);
  for (int64_t s = 0; s < steps; ++s) {
    const int64_t t0 = MonotonicNs();
    world.Step();
    g_step_ns.Add(static_cast<double>(MonotonicNs() - t0));
    MeasureEnvelope(world);
    if (trace != nullptr) Trace_WriteRow(trace, world);
  }
  if (trace != nullptr && fclose(trace) != 0) Fail("--trace: cannot write '%s'", o.trace);
  FillReport(world, report);
  return report->error_ul == 0 ? 0 : 1;
}

}  // namespace
}  // namespace shizuku

int main(int argc, char** argv) {
  using namespace shizuku;
  const SimOptions o = Sim_ParseArgs(argc, argv);
  static SceneDesc desc;
  char message[512];
  if (!Scene_LoadArg(o.scene, &desc, message, sizeof message)) {
    fprintf(stderr, "shizuku-sim: %s\n", message);
    return 2;
  }
  if (o.model != nullptr) {
    desc.model = strcmp(o.model, "conventional") == 0 ? ModelKind::kConventional : ModelKind::kKey;
  }
  if (o.per_ml > 0) desc.particles_per_ml = o.per_ml;
  if (o.stream_shed >= 0) {
    if ((desc.features & kFeatureSplash) == 0) {
      fprintf(stderr, "shizuku-sim: --stream-shed: scene '%s' has no splash feature\n", desc.name);
      return 2;
    }
    desc.stream_shed.e6 = llround(o.stream_shed * 1e6);
  }
  static RunReport report;
  snprintf(report.scene, sizeof report.scene, "%s", desc.name);
  report.model = desc.model == ModelKind::kConventional ? "conventional" : "key";
  report.real = o.real;
  int rc;
  if (strcmp(o.real, "float") == 0) {
    rc = Run<float>(desc, o, &report);
  } else if (strcmp(o.real, "double") == 0) {
    rc = Run<double>(desc, o, &report);
  } else {
    rc = Run<Fixed>(desc, o, &report);
  }
  if (o.json) {
    Report_WriteJson(stdout, report);
  } else {
    Report_WriteText(stdout, report);
  }
  if (rc != 0)
    fprintf(stderr, "shizuku-sim: volume not conserved: error %lld uL\n",
            static_cast<long long>(report.error_ul));
  return rc;
}
