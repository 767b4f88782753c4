// Shared pieces of the model benchmarks (`shizuku-bench models|scalars|knobs|memory|all`):
// clocks and quantiles, scene loading, world storage, mesh buffers, command-line options,
// CSV and Markdown output. Platform code: it may use the heap and the C++ library; the core
// it drives never does.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "platform/bench/bench_output.h"
#include "platform/common/stats.h"
#include "shizuku/envelope.h"
#include "shizuku/scene.h"
#include "shizuku/world.h"

namespace shizuku {
namespace bench {

// ---- Clocks and statistics ----------------------------------------------------------------

// The clock (MonotonicNs) and Quantile, Median and Mean are common/stats.h's.

/// Rounds of the same deterministic run (each a vector of per-step times): the median of each
/// step over the rounds. A step does the same work in every round, so this keeps the work's
/// cost and drops what the machine did to one round (a preemption lands on different steps).
std::vector<double> StepwiseMedian(const std::vector<std::vector<double>>& rounds);

// ---- Scalar types -------------------------------------------------------------------------

enum class Real : uint8_t { kFixed, kFloat, kDouble };
const char* RealText(Real r);
/// "fixed", "float" or "double"; false for anything else.
bool ParseReal(const char* text, Real* out);
template <class R>
constexpr Real RealOf();
template <>
constexpr Real RealOf<Fixed>() {
  return Real::kFixed;
}
template <>
constexpr Real RealOf<float>() {
  return Real::kFloat;
}
template <>
constexpr Real RealOf<double>() {
  return Real::kDouble;
}

/// A double as R (rounded to nearest for Fixed).
template <class R>
R FromDouble(double v) {
  return static_cast<R>(v);
}
template <>
inline Fixed FromDouble<Fixed>(double v) {
  return Fixed::FromDouble(v);
}

// ---- Scenes and worlds --------------------------------------------------------------------

/// A parsed scene on the heap (a SceneDesc is tens of KiB).
std::unique_ptr<SceneDesc> LoadBuiltin(const char* name);
/// A scene from text; exits with status 2 and a message if the text does not parse (the
/// benchmarks' own scenes always do).
std::unique_ptr<SceneDesc> ParseScene(const std::string& text, const char* name);

/// A world and the buffer it lives in.
template <class R>
struct WorldBox {
  World<R> world;
  std::vector<std::max_align_t> buffer;

  /// Builds the world of `desc` (capacities: the scene's defaults unless `capacity`); exits
  /// with status 1 on failure (a benchmark of a world that does not build means nothing).
  void Init(const SceneDesc& desc, const WorldCapacity* capacity = nullptr);
};

/// Bytes of the Envelope_BuildMesh / Conventional_BuildQuads output buffers below.
constexpr uint32_t kMeshVertices = 65536;
constexpr uint32_t kMeshIndices = 6 * 16 * 4096;
/// One static mesh buffer (the benchmarks build one mesh at a time).
MeshBuffer& SharedMesh();
/// The camera of the conventional model's quads: looking along -z.
extern const float kCameraRight[3];
extern const float kCameraUp[3];
constexpr float kQuadHalfSize = 0.15f;  ///< cm

/// Builds what a frame draws: the envelope (key model) or the quads (conventional).
template <class R>
void BuildDrawMesh(const World<R>& w, MeshBuffer* mesh) {
  if (w.model() == ModelKind::kConventional) {
    Conventional_BuildQuads(w, kCameraRight, kCameraUp, kQuadHalfSize, mesh);
  } else {
    Envelope_BuildMesh(w, mesh, true);
  }
}

/// Steps of a scene's headless run: duration x step_hz, rounded.
int64_t SceneSteps(const SceneDesc& desc);

/// Enclosed volume of the envelope (tubes alone, fronts not held) over the falling volume
/// (key particles + droplets); false when nothing falls or a segment did not fit.
template <class R>
bool MeshVolumeRatio(const World<R>& w, double* ratio) {
  const VolumeLedger l = w.Ledger();
  const int64_t falling = l.falling_ul + l.droplets_ul;
  if (falling <= 0) return false;
  MeshBuffer& mesh = SharedMesh();
  Envelope_BuildMesh(w, &mesh, false);
  if (mesh.segments_dropped != 0) return false;
  *ratio = Mesh_EnclosedVolume(mesh) / (static_cast<double>(falling) / 1000.0);
  return true;
}

// ---- Options ------------------------------------------------------------------------------

/// The options every model benchmark understands.
struct Options {
  const char* csv = nullptr;  ///< --csv FILE
  const char* svg = nullptr;  ///< --svg FILE (knobs)
  const char* out = nullptr;  ///< --out DIR (all)
  Real real = Real::kFixed;   ///< --real fixed|float|double
  bool quick = false;         ///< --quick: fewer rounds and samples (CI)
  int rounds = 7;             ///< --rounds N: interleaved rounds of every timed variant
};

/// Parses argv (the options after the subcommand) for the flags in `allowed` (a string of
/// flag names separated by spaces, such as "--csv --real --quick --rounds"). Prints
/// `usage` and exits with status 0 on --help; anything else is a one-line error and exit
/// status 2 (common/cli.h).
void ParseOptions(int argc, char** argv, const char* allowed, const char* command,
                  const char* usage, Options* o);

// ---- Output -------------------------------------------------------------------------------

/// printf into a std::string.
std::string Fmt(const char* fmt, ...) __attribute__((format(printf, 1, 2)));
/// A signed figure to 3 digits ("+1.23"), "none" for NaN.
std::string Signed(double v);
/// A scene's features as its `features` line names them ("splash waves color"; "none").
std::string FeaturesText(uint32_t features);
/// Creates a directory and its parents (like mkdir -p); false on failure.
bool MakeDirs(const std::string& dir);

/// A Markdown table built row by row, printed with aligned columns.
class Table {
 public:
  explicit Table(std::vector<std::string> header) : header_(std::move(header)) {}
  void Add(std::vector<std::string> row) { rows_.push_back(std::move(row)); }
  std::string Markdown() const;

 private:
  std::vector<std::string> header_;
  std::vector<std::vector<std::string>> rows_;
};

/// "Intel(R) Xeon(R) Processor, 2 cores, g++ 12.2.0" (for headers and CSV comments).
std::string MachineLine();

}  // namespace bench
}  // namespace shizuku
