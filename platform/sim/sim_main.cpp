// shizuku-sim: runs a scene headless for its duration and prints a report (CONTRACT.md).
// Links the core only: no GL, no platform backend.
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "platform/common/cli.h"
#include "platform/common/scene_load.h"
#include "platform/common/stats.h"
#include "platform/sim/report_json.h"
#include "platform/sim/sim_options.h"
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

template <class R>
void FillReport(const World<R>& w, RunReport* r) {
  const VolumeLedger l = w.Ledger();
  r->steps = w.steps();
  r->seconds = static_cast<double>(w.time_us()) / 1e6;
  r->step_hz = w.step_hz();
  r->emitted_ul = l.emitted_ul;
  r->initial_ul = l.initial_ul;
  r->flows_ul = l.flows_ul;
  r->falling_ul = l.falling_ul;
  r->droplets_ul = l.droplets_ul;
  r->ground_ul = l.ground_ul;
  r->error_ul = l.error_ul;
  r->container_count = w.container_count();
  for (int i = 0; i < w.container_count(); ++i) {
    const ContainerState<R>& c = w.container(i);
    ContainerReport& cr = r->containers[i];
    snprintf(cr.name, sizeof cr.name, "%s", c.name);
    cr.volume_ul = c.volume_ul;
    cr.level_cm = ToDouble(c.level);
    cr.max_volume_ul = c.max_volume_ul;
    cr.outflow_point[0] = ToDouble(c.outflow_world.x);
    cr.outflow_point[1] = ToDouble(c.outflow_world.y);
    cr.outflow_point[2] = ToDouble(c.outflow_world.z);
  }
  r->peak_key_particles = w.particles().peak();
  r->peak_segments = w.segments().peak();
  r->peak_droplets = w.droplets().peak();
  r->droplets_created = w.droplets_created();
  const DegradeCounters d = w.degrade();
  r->particle_pool_full = d.particle_pool_full;
  r->segment_pool_full = d.segment_pool_full;
  r->droplet_pool_full = d.droplet_pool_full;
  r->memory_world_bytes = w.memory_bytes();
  r->state_hash = w.StateHash();
  r->step_us_median = g_step_ns.median() / 1000.0;
  r->step_us_p99 = g_step_ns.p99() / 1000.0;
  r->envelope_steps = g_envelope.steps;
  r->envelope_ratio_mean =
      g_envelope.steps > 0 ? g_envelope.sum / static_cast<double>(g_envelope.steps) : 0.0;
  r->envelope_ratio_min = g_envelope.steps > 0 ? g_envelope.min : 0.0;
  r->envelope_ratio_max = g_envelope.max;
}

template <class R>
void WriteTraceHeader(FILE* f, const World<R>& w) {
  fputs("step,time_s", f);
  for (int i = 0; i < w.container_count(); ++i) fprintf(f, ",%s_ul", w.container(i).name);
  fputs(",falling_ul,droplets_ul,flows_ul,ground_ul,emitted_ul,error_ul,key_particles,segments\n",
        f);
}

template <class R>
void WriteTraceRow(FILE* f, const World<R>& w) {
  const VolumeLedger l = w.Ledger();
  fprintf(f, "%lld,%.6f", static_cast<long long>(w.steps()),
          static_cast<double>(w.time_us()) / 1e6);
  for (int i = 0; i < w.container_count(); ++i) {
    fprintf(f, ",%lld", static_cast<long long>(w.container(i).volume_ul));
  }
  fprintf(f, ",%lld,%lld,%lld,%lld,%lld,%lld,%d,%d\n", static_cast<long long>(l.falling_ul),
          static_cast<long long>(l.droplets_ul), static_cast<long long>(l.flows_ul),
          static_cast<long long>(l.ground_ul), static_cast<long long>(l.emitted_ul),
          static_cast<long long>(l.error_ul), w.particles().count(), w.segments().count());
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
    WriteTraceHeader(trace, world);
    WriteTraceRow(trace, world);
  }
  const double seconds = o.seconds >= 0 ? o.seconds : static_cast<double>(desc.duration.e6) / 1e6;
  const int64_t steps = static_cast<int64_t>(seconds * desc.step_hz + 0.5);
  for (int64_t s = 0; s < steps; ++s) {
    const int64_t t0 = MonotonicNs();
    world.Step();
    g_step_ns.Add(static_cast<double>(MonotonicNs() - t0));
    MeasureEnvelope(world);
    if (trace != nullptr) WriteTraceRow(trace, world);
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
