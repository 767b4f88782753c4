// Shared pieces of the model benchmarks (bench_common.h).
#include "platform/bench/bench_common.h"

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdarg>
#include <cstdlib>
#include <cstring>
#include <ctime>

#include "platform/common/cli.h"
#include "shizuku/scene.h"

namespace shizuku {
namespace bench {

std::vector<double> StepwiseMedian(const std::vector<std::vector<double>>& rounds) {
  std::vector<double> out;
  if (rounds.empty()) return out;
  size_t steps = rounds[0].size();
  for (const auto& r : rounds) steps = std::min(steps, r.size());
  std::vector<double> column(rounds.size());
  for (size_t s = 0; s < steps; ++s) {
    for (size_t r = 0; r < rounds.size(); ++r) column[r] = rounds[r][s];
    out.push_back(Median(column));
  }
  return out;
}

const char* RealText(Real r) {
  switch (r) {
    case Real::kFixed:
      return "fixed";
    case Real::kFloat:
      return "float";
    case Real::kDouble:
      return "double";
  }
  return "?";
}

bool ParseReal(const char* text, Real* out) {
  if (std::strcmp(text, "fixed") == 0) {
    *out = Real::kFixed;
  } else if (std::strcmp(text, "float") == 0) {
    *out = Real::kFloat;
  } else if (std::strcmp(text, "double") == 0) {
    *out = Real::kDouble;
  } else {
    return false;
  }
  return true;
}

std::unique_ptr<SceneDesc> LoadBuiltin(const char* name) {
  std::unique_ptr<SceneDesc> d(new SceneDesc());
  SceneStatus status{};
  if (!Scene_LoadBuiltin(name, d.get(), &status)) {
    std::fprintf(stderr, "shizuku-bench: %s\n", status.message);
    std::exit(2);
  }
  return d;
}

std::unique_ptr<SceneDesc> ParseScene(const std::string& text, const char* name) {
  std::unique_ptr<SceneDesc> d(new SceneDesc());
  SceneStatus status{};
  if (!Scene_Parse(text.data(), text.size(), name, d.get(), &status)) {
    std::fprintf(stderr, "shizuku-bench: benchmark scene %s: %s\n", name, status.message);
    std::exit(2);
  }
  return d;
}

template <class R>
void WorldBox<R>::Init(const SceneDesc& desc, const WorldCapacity* capacity) {
  const size_t bytes = World<R>::BufferBytes(desc, capacity);
  const size_t units = (bytes + sizeof(std::max_align_t) - 1) / sizeof(std::max_align_t);
  if (buffer.size() < units) buffer.assign(units, std::max_align_t{});
  const WorldError e =
      world.Init(desc, buffer.data(), buffer.size() * sizeof(std::max_align_t), capacity);
  if (e != WorldError::kOk) {
    std::fprintf(stderr, "shizuku-bench: scene %s: %s\n", desc.name, WorldError_Text(e));
    std::exit(1);
  }
}
template struct WorldBox<Fixed>;
template struct WorldBox<float>;
template struct WorldBox<double>;

MeshBuffer& SharedMesh() {
  static std::vector<MeshVertex> vertices(kMeshVertices);
  static std::vector<uint16_t> indices(kMeshIndices);
  static MeshBuffer mesh{
      vertices.data(), indices.data(), kMeshVertices, kMeshIndices, 0, 0, 0, 0, 0};
  return mesh;
}

const float kCameraRight[3] = {1, 0, 0};
const float kCameraUp[3] = {0, 1, 0};

int64_t SceneSteps(const SceneDesc& desc) {
  return (desc.duration.e6 * desc.step_hz + 500000) / 1000000;
}

void ParseOptions(int argc, char** argv, const char* allowed, const char* command,
                  const char* usage, Options* o) {
  enum : int { kCsv = 256, kSvg, kOut, kReal, kRounds, kQuick };
  static const option kAll[] = {
      {"csv", required_argument, nullptr, kCsv},       {"svg", required_argument, nullptr, kSvg},
      {"out", required_argument, nullptr, kOut},       {"real", required_argument, nullptr, kReal},
      {"rounds", required_argument, nullptr, kRounds}, {"quick", no_argument, nullptr, kQuick}};
  // The rows `allowed` names, --help, and the zero row.
  std::vector<option> options;
  for (const option& row : kAll) {
    const std::string flag = std::string("--") + row.name;
    const std::string list = std::string(" ") + allowed + " ";
    if (list.find(" " + flag + " ") != std::string::npos) options.push_back(row);
  }
  options.push_back({"help", no_argument, nullptr, 'h'});
  options.push_back({nullptr, 0, nullptr, 0});
  const std::string program = std::string("shizuku-bench ") + command;
  static const char* const kReals[] = {"fixed", "float", "double", nullptr};
  CommandLine cl(program.c_str(), argc, argv, options.data());
  for (int c; (c = cl.Next()) != -1;) {
    switch (c) {
      case kCsv:
        o->csv = cl.value();
        break;
      case kSvg:
        o->svg = cl.value();
        break;
      case kOut:
        o->out = cl.value();
        break;
      case kReal:
        ParseReal(kReals[cl.Word(kReals)], &o->real);
        break;
      case kRounds:
        o->rounds = static_cast<int>(cl.Long(1, 99));
        break;
      case kQuick:
        o->quick = true;
        break;
      default:  // 'h'
        std::printf("usage: shizuku-bench %s\n", usage);
        std::exit(0);
    }
  }
  if (cl.operand_count() > 0) cl.Fail("unexpected argument '%s'", cl.operand(0));
}

std::string Signed(double v) {
  return std::isnan(v) ? std::string("none") : Fmt("%+.3g", v);
}

std::string FeaturesText(uint32_t f) {
  const struct {
    uint32_t bit;
    const char* name;
  } names[] = {{kFeatureSplash, "splash"},      {kFeatureWaves, "waves"},
               {kFeatureColor, "color"},        {kFeatureVortex, "vortex"},
               {kFeatureFlows, "flows"},        {kFeatureChemistry, "chemistry"},
               {kFeatureSplashGroups, "groups"}};
  std::string s;
  for (const auto& n : names) {
    if ((f & n.bit) != 0) s += (s.empty() ? "" : " ") + std::string(n.name);
  }
  return s.empty() ? "none" : s;
}

std::string Fmt(const char* fmt, ...) {
  char buf[512];
  va_list ap;
  va_start(ap, fmt);
  const int n = std::vsnprintf(buf, sizeof buf, fmt, ap);
  va_end(ap);
  if (n < 0) return std::string();
  if (static_cast<size_t>(n) < sizeof buf) return std::string(buf, static_cast<size_t>(n));
  std::string s(static_cast<size_t>(n) + 1, '\0');
  va_start(ap, fmt);
  std::vsnprintf(&s[0], s.size(), fmt, ap);
  va_end(ap);
  s.resize(static_cast<size_t>(n));
  return s;
}

bool MakeDirs(const std::string& dir) {
  if (dir.empty()) return true;
  for (size_t i = 1; i <= dir.size(); ++i) {
    if (i == dir.size() || dir[i] == '/') {
      const std::string part = dir.substr(0, i);
      if (mkdir(part.c_str(), 0755) != 0 && errno != EEXIST) return false;
    }
  }
  return true;
}

bool OutputPathOk(const char* path, char* why, size_t n) {
  const char* slash = strrchr(path, '/');
  const std::string dir = slash == nullptr ? "." : slash == path ? "/" : std::string(path, slash);
  struct stat st;
  if (path[0] == 0 || (slash != nullptr && slash[1] == 0)) {
    snprintf(why, n, "no file name");
  } else if (stat(dir.c_str(), &st) != 0) {
    snprintf(why, n, "no directory '%s' (%s)", dir.c_str(), std::strerror(errno));
  } else if (!S_ISDIR(st.st_mode)) {
    snprintf(why, n, "'%s' is not a directory", dir.c_str());
  } else if (stat(path, &st) == 0 && S_ISDIR(st.st_mode)) {
    snprintf(why, n, "it is a directory");
  } else {
    return true;
  }
  return false;
}

void CheckOutputPath(const char* program, const char* flag, const char* path) {
  char why[512];
  if (path == nullptr || OutputPathOk(path, why, sizeof why)) return;
  std::fprintf(stderr, "%s: %s: cannot write '%s': %s\n", program, flag, path, why);
  std::exit(2);
}

bool WriteFile(const char* path, const std::string& text) {
  FILE* f = std::fopen(path, "w");
  if (f == nullptr) {
    std::fprintf(stderr, "shizuku-bench: cannot write '%s': %s\n", path, std::strerror(errno));
    return false;
  }
  const bool ok = std::fwrite(text.data(), 1, text.size(), f) == text.size();
  if (std::fclose(f) != 0 || !ok) {
    std::fprintf(stderr, "shizuku-bench: cannot write '%s'\n", path);
    return false;
  }
  return true;
}

std::string Table::Markdown() const {
  std::vector<size_t> width(header_.size(), 3);
  auto widen = [&](const std::vector<std::string>& row) {
    for (size_t i = 0; i < row.size() && i < width.size(); ++i)
      width[i] = std::max(width[i], row[i].size());
  };
  widen(header_);
  for (const auto& r : rows_) widen(r);
  auto line = [&](const std::vector<std::string>& row) {
    std::string s = "|";
    for (size_t i = 0; i < width.size(); ++i) {
      const std::string cell = i < row.size() ? row[i] : std::string();
      s += " " + cell + std::string(width[i] - cell.size(), ' ') + " |";
    }
    return s + "\n";
  };
  std::string out = line(header_);
  std::string rule = "|";
  for (size_t w : width) rule += std::string(w + 2, '-') + "|";
  out += rule + "\n";
  for (const auto& r : rows_) out += line(r);
  return out;
}

std::string MachineLine() {
  std::string model = "unknown CPU";
  if (FILE* f = std::fopen("/proc/cpuinfo", "r")) {
    char line[512];
    while (std::fgets(line, sizeof line, f) != nullptr) {
      if (std::strncmp(line, "model name", 10) == 0) {
        const char* colon = std::strchr(line, ':');
        if (colon != nullptr) {
          model = colon + 1;
          while (!model.empty() && (model.front() == ' ' || model.front() == '\t'))
            model.erase(0, 1);
          while (!model.empty() && (model.back() == '\n' || model.back() == ' ')) model.pop_back();
        }
        break;
      }
    }
    std::fclose(f);
  }
  const long cores = sysconf(_SC_NPROCESSORS_ONLN);
#if defined(__clang__)
  const std::string compiler = std::string("clang ") + __clang_version__;
#elif defined(__GNUC__)
  const std::string compiler = std::string("g++ ") + __VERSION__;
#else
  const std::string compiler = "unknown compiler";
#endif
  return model + Fmt(", %ld cores, ", cores) + compiler;
}

}  // namespace bench
}  // namespace shizuku
