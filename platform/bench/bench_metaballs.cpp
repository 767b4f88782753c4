// `shizuku-bench metaballs`: the marching-cubes envelope (metaballs.h, the thesis's reference
// [20]) at several cell sizes beside the model's own geometry, in one run.
//
// lab and heavy-pour run headless in the chosen scalar type, with the conventional model at
// N = 40/mL and with key particles (the scene as it is). Every sampled step with liquid in
// the air, each variant builds its mesh in turn: the model's own (the envelope tubes, or the
// particle quads), then marching cubes at each cell size. Per variant: the geometry's cost
// (µs per mesh, median and p90 over the samples), triangles and vertices (mean), the bricks
// sampled (mean), and the error: the mesh's enclosed volume over the liquid it stands for
// (the balls' volumes; the envelope's: key particles and droplets), median over the samples.
// The grid may span 1000 cells per axis (the default 512), so that every cell size is the one
// asked for; the bricks scale with the cell's volume from the default's 4096 at 1 mm.
#include "platform/bench/bench_metaballs.h"

#include <algorithm>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "platform/bench/bench_common.h"
#include "shizuku/metaballs.h"

namespace shizuku {
namespace bench {
namespace {

constexpr int32_t kCellsUm[] = {750, 1000, 2000};
constexpr int kVariants = 1 + static_cast<int>(sizeof kCellsUm / sizeof kCellsUm[0]);

struct Figures {
  std::vector<double> us, volume_ratio;
  double triangles = 0, vertices = 0, bricks = 0, dropped = 0;
  int32_t widest_cell_um = 0;  // the largest cell used (a grid wider than max_cells coarsens)
  int samples = 0;
};

template <class R>
void Sample(const World<R>& w, const std::vector<MetaballDesc>& descs,
            std::vector<std::vector<unsigned char>>* scratch, Figures* f) {
  MeshBuffer& mesh = SharedMesh();
  const bool conventional = w.model() == ModelKind::kConventional;
  for (int v = 0; v < kVariants; ++v) {
    double ratio = 0;
    uint32_t bricks = 0;
    int64_t t0 = 0, t1 = 0;
    if (v == 0) {
      t0 = MonotonicNs();
      BuildDrawMesh(w, &mesh);
      t1 = MonotonicNs();
      if (!conventional && !MeshVolumeRatio(w, &ratio)) ratio = 0;
      if (!conventional) BuildDrawMesh(w, &mesh);  // the counts of the mesh a frame draws
    } else {
      const MetaballDesc& d = descs[v - 1];
      std::vector<unsigned char>& s = (*scratch)[v - 1];
      t0 = MonotonicNs();
      const MetaballStats st = Metaballs_BuildMesh(w, d, s.data(), s.size(), &mesh);
      t1 = MonotonicNs();
      bricks = st.bricks;
      f[v].widest_cell_um = std::max(f[v].widest_cell_um, st.cell_um);
      const int64_t ul = Metaballs_LiquidUl(w, d.sources);
      if (ul > 0) ratio = Mesh_EnclosedVolume(mesh) / (static_cast<double>(ul) / 1000.0);
    }
    Figures& x = f[v];
    x.us.push_back(static_cast<double>(t1 - t0) / 1e3);
    if (ratio > 0) x.volume_ratio.push_back(ratio);
    x.triangles += mesh.index_count / 3;
    x.vertices += mesh.vertex_count;
    x.bricks += bricks;
    x.dropped += mesh.segments_dropped;
    ++x.samples;
  }
}

template <class R>
void RunScene(const char* scene, bool conventional, const Options& o, Table* table, FILE* csv) {
  std::unique_ptr<SceneDesc> desc = LoadBuiltin(scene);
  if (conventional) {
    desc->model = ModelKind::kConventional;
    desc->particles_per_ml = 40;
  }
  std::unique_ptr<WorldBox<R>> box(new WorldBox<R>());
  box->Init(*desc);
  std::vector<MetaballDesc> descs;
  std::vector<std::vector<unsigned char>> scratch;
  for (int32_t cell : kCellsUm) {
    MetaballDesc d = Metaballs_DefaultDesc();
    d.cell_um = cell;
    d.max_cells = kMetaballMaxCells;  // 75 cm at 0.75 mm: no run here coarsens its cell
    // Bricks for the same volume as the default's at 1 mm (8x as many at 0.5 mm).
    const int64_t bricks = static_cast<int64_t>(d.max_bricks) * 1000 * 1000 * 1000 /
                           (static_cast<int64_t>(cell) * cell * cell);
    if (bricks > d.max_bricks)
      d.max_bricks = static_cast<uint16_t>(std::min<int64_t>(bricks, 65535));
    descs.push_back(d);
    scratch.emplace_back(Metaballs_ScratchBytes<R>(d));
  }
  Figures f[kVariants];
  const int64_t steps = SceneSteps(*desc);
  const int every = o.quick ? 30 : 6;
  for (int64_t s = 1; s <= steps; ++s) {
    box->world.Step();
    const VolumeLedger l = box->world.Ledger();
    if (s % every != 0 || l.falling_ul + l.droplets_ul <= 0) continue;
    Sample(box->world, descs, &scratch, f);
  }
  const char* model = conventional ? "conventional N=40" : "key";
  for (int v = 0; v < kVariants; ++v) {
    Figures& x = f[v];
    const double n = x.samples > 0 ? x.samples : 1;
    const std::string variant =
        v == 0 ? (conventional ? "quads" : "envelope") : Fmt("mc %g mm", kCellsUm[v - 1] / 1e3);
    const std::string ratio = x.volume_ratio.empty() ? "-" : Fmt("%.3f", Median(x.volume_ratio));
    const std::string kib =
        v == 0 ? "-" : Fmt("%.0f", static_cast<double>(scratch[v - 1].size()) / 1024.0);
    const std::string used = v == 0 ? "-" : Fmt("%g", x.widest_cell_um / 1e3);
    table->Add({scene, model, variant, used, Fmt("%d", x.samples), Fmt("%.1f", Median(x.us)),
                Fmt("%.1f", Quantile(x.us, 0.9)), Fmt("%.0f", x.triangles / n),
                Fmt("%.0f", x.vertices / n), v == 0 ? "-" : Fmt("%.1f", x.bricks / n), ratio,
                Fmt("%.0f", x.dropped), kib});
    if (csv != nullptr) {
      fprintf(csv, "%s,%s,%s,%s,%d,%.2f,%.2f,%.1f,%.1f,%.2f,%s,%.0f,%s\n", scene, model,
              variant.c_str(), used.c_str(), x.samples, Median(x.us), Quantile(x.us, 0.9),
              x.triangles / n, x.vertices / n, x.bricks / n, ratio.c_str(), x.dropped, kib.c_str());
    }
  }
}

template <class R>
int RunAs(const Options& o) {
  Table table({"scene", "model", "geometry", "widest cell mm", "samples", "us median", "us p90",
               "triangles", "vertices", "bricks", "volume / liquid", "dropped", "scratch KiB"});
  FILE* csv = nullptr;
  if (o.csv != nullptr) {
    csv = fopen(o.csv, "w");
    if (csv == nullptr) {
      fprintf(stderr, "shizuku-bench: cannot write %s\n", o.csv);
      return 1;
    }
    fprintf(csv,
            "# %s\nscene,model,geometry,widest_cell_mm,samples,us_median,us_p90,triangles,vertices,"
            "bricks,volume_ratio,dropped,scratch_kib\n",
            MachineLine().c_str());
  }
  for (const char* scene : {"lab", "heavy-pour"}) {
    for (bool conventional : {true, false}) RunScene<R>(scene, conventional, o, &table, csv);
  }
  if (csv != nullptr) fclose(csv);
  printf(
      "metaballs (%s): the model's own geometry and marching cubes at %d cell sizes, built in "
      "turn each sampled step\n%s\n%s",
      RealText(o.real), kVariants - 1, MachineLine().c_str(), table.Markdown().c_str());
  return 0;
}

}  // namespace

int RunMetaballs(int argc, char** argv) {
  Options o;
  ParseOptions(argc, argv, "--csv --real --quick", "metaballs",
               "usage: shizuku-bench metaballs [--csv FILE] [--real fixed|float|double] "
               "[--quick]\n",
               &o);
  switch (o.real) {
    case Real::kFloat:
      return RunAs<float>(o);
    case Real::kDouble:
      return RunAs<double>(o);
    default:
      return RunAs<Fixed>(o);
  }
}

}  // namespace bench
}  // namespace shizuku
