// platform/common: the command-line helpers (cli.h), the statistics (stats.h) and PNG files
// (png_write.h; tests/png_check.py decodes what these tests write with Python's zlib); and the
// programs' shared report code: shizuku-sim's report (platform/sim/report_json.h,
// report_world.h) and trace (sim_trace.h) with the surface and rod fields of CONTRACT.md.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "platform/common/cli.h"
#include "platform/common/png_write.h"
#include "platform/common/scene_load.h"
#include "platform/common/stats.h"
#include "platform/sim/report_json.h"
#include "platform/sim/report_world.h"
#include "platform/sim/sim_trace.h"
#include "shizuku/waves.h"
#include "shizuku/world.h"

namespace shizuku {
namespace test_common {
namespace {

TEST(Cli, ParsesWholeNumbersDecimalsAndSizesAndNothingElse) {
  long n = 0;
  EXPECT_TRUE(Cli_ParseLong("40", 1, 1000, &n));
  EXPECT_EQ(n, 40);
  EXPECT_TRUE(Cli_ParseLong("-3", -5, 5, &n));
  EXPECT_EQ(n, -3);
  for (const char* bad : {"", " 4", "4 ", "4x", "0", "1001", "1e2", "99999999999999999999"}) {
    EXPECT_FALSE(Cli_ParseLong(bad, 1, 1000, &n)) << "'" << bad << "'";
  }
  EXPECT_FALSE(Cli_ParseLong(nullptr, 1, 1000, &n));
  double d = 0;
  EXPECT_TRUE(Cli_ParseDouble("2.5", 0, 86400, &d));
  EXPECT_EQ(d, 2.5);
  EXPECT_TRUE(Cli_ParseDouble("1e3", 0, 86400, &d));
  EXPECT_EQ(d, 1000);
  EXPECT_TRUE(Cli_ParseDouble(".5", 0, 86400, &d));
  EXPECT_EQ(d, 0.5);
  EXPECT_TRUE(Cli_ParseDouble("+5.", 0, 86400, &d));
  EXPECT_EQ(d, 5);
  // Decimals only: strtod's hex forms, spaces, nan, inf and numbers beyond a double are not.
  for (const char* bad :
       {"",     " 1",    "1 ",    "-3", "86401", "nan", "inf",      "1e999", "two",
        "0x10", "0X10",  "0x1p3", " 5", "\t5",   "5\n", "infinity", "-nan",  "1e-999",
        "1,5",  "1.5.2", "e5",    ".",  "1e",    "1e+", "--1",      "5s"}) {
    EXPECT_FALSE(Cli_ParseDouble(bad, 0, 86400, &d)) << "'" << bad << "'";
  }
  int w = 0, h = 0;
  EXPECT_TRUE(Cli_ParseSize("160x120", 16, 8192, &w, &h));
  EXPECT_EQ(w, 160);
  EXPECT_EQ(h, 120);
  for (const char* bad : {"12", "160x", "x120", "160x120x", "15x120", "160x8193", "+160x120",
                          "160 x120", "160x-120", "99999999999999999999x16"}) {
    EXPECT_FALSE(Cli_ParseSize(bad, 16, 8192, &w, &h)) << "'" << bad << "'";
  }
}

enum : int { kSeconds = 256, kJson, kSize, kReal };
const option kOptions[] = {{"seconds", required_argument, nullptr, kSeconds},
                           {"json", no_argument, nullptr, kJson},
                           {"size", required_argument, nullptr, kSize},
                           {"real", required_argument, nullptr, kReal},
                           {"help", no_argument, nullptr, 'h'},
                           {nullptr, 0, nullptr, 0}};

// Runs a command line through CommandLine and says what it saw, one word a line.
std::string Parse(std::vector<std::string> args) {
  args.insert(args.begin(), "prog");
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(&a[0]);
  argv.push_back(nullptr);
  CommandLine cl("prog", static_cast<int>(args.size()), argv.data(), kOptions);
  std::string seen;
  static const char* const kReals[] = {"fixed", "float", "double", nullptr};
  for (int c; (c = cl.Next()) != -1;) {
    seen += std::string(cl.flag()) + "=";
    if (c == kSeconds) seen += std::to_string(cl.Double(0, 86400));
    if (c == kSize) {
      int w = 0, h = 0;
      cl.Size(16, 8192, &w, &h);
      seen += std::to_string(w) + "," + std::to_string(h);
    }
    if (c == kReal) seen += std::to_string(cl.Word(kReals));
    seen += "\n";
  }
  for (int i = 0; i < cl.operand_count(); ++i)
    seen += std::string("operand ") + cl.operand(i) + "\n";
  return seen;
}

TEST(Cli, ReadsOptionsInEitherSpellingAndOperandsAnywhere) {
  EXPECT_EQ(Parse({"lab", "--seconds", "2", "--json", "--size=64x48", "-h", "--real", "double"}),
            "--seconds=2.000000\n--json=\n--size=64,48\n-h=\n--real=2\noperand lab\n");
  EXPECT_EQ(Parse({"--json", "a", "--", "--json"}), "--json=\noperand a\noperand --json\n");
  EXPECT_EQ(Parse({"--sec", "1"}), "--seconds=1.000000\n");        // an unambiguous prefix
  EXPECT_EQ(Parse({"--seconds", "-0"}), "--seconds=-0.000000\n");  // a value may start with -
}

TEST(CliDeathTest, EveryMistakeIsOneLineAndExitStatusTwo) {
  const auto two = ::testing::ExitedWithCode(2);
  EXPECT_EXIT(Parse({"--frobnicate"}), two,
              "^prog: unknown option '--frobnicate' \\(--help lists them\\)\n$");
  EXPECT_EXIT(Parse({"-x"}), two, "^prog: unknown option '-x' \\(--help lists them\\)\n$");
  EXPECT_EXIT(Parse({"--real"}), two, "^prog: --real needs a value\n$");
  EXPECT_EXIT(Parse({"--json=yes"}), two, "^prog: --json takes no value\n$");
  EXPECT_EXIT(Parse({"--seconds", "-3"}), two,
              "^prog: --seconds: '-3' is not a number in 0..86400\n$");
  EXPECT_EXIT(Parse({"--size", "12"}), two,
              "^prog: --size: '12' is not WxH with 16..8192 pixels each way\n$");
  EXPECT_EXIT(Parse({"--real", "half"}), two,
              "^prog: --real: 'half' is not fixed, float or double\n$");
  EXPECT_EXIT(Parse({"--real", "a\nb"}), two,
              "^prog: --real: 'a\\\\x0ab' is not fixed, float or double\n$");
  // A prefix of two options names both.
  EXPECT_EXIT(Parse({"--s", "1"}), two, "ambiguous option .--s. \\(--seconds, --size\\)");
}

TEST(Stats, QuantilesInterpolateBetweenOrderStatistics) {
  EXPECT_EQ(Quantile({}, 0.5), 0.0);
  EXPECT_EQ(Median({3, 1, 2}), 2.0);
  EXPECT_EQ(Median({4, 1, 3, 2}), 2.5);
  EXPECT_EQ(Quantile({0, 10}, 0.99), 9.9);
  EXPECT_EQ(Quantile({5, 7}, 0.0), 5.0);
  EXPECT_EQ(Quantile({5, 7}, 1.0), 7.0);
  EXPECT_EQ(Mean({1, 2, 6}), 3.0);
  EXPECT_EQ(Mean({}), 0.0);
}

TEST(Stats, ASampleSetIsExactUpToItsCapacity) {
  SampleSet s(1000);
  EXPECT_EQ(s.median(), 0.0);
  EXPECT_EQ(s.mean(), 0.0);
  for (int i = 100; i >= 1; --i) s.Add(i);
  EXPECT_EQ(s.count(), 100);
  EXPECT_EQ(s.median(), 50.5);
  EXPECT_DOUBLE_EQ(s.p99(), 99.01);
  EXPECT_EQ(s.mean(), 50.5);
  EXPECT_EQ(s.min(), 1.0);
  EXPECT_EQ(s.max(), 100.0);
  s.Add(1000);  // after a quantile was read
  EXPECT_EQ(s.max(), 1000.0);
  EXPECT_EQ(s.median(), 51.0);
  s.Clear();
  EXPECT_EQ(s.count(), 0);
  EXPECT_EQ(s.p99(), 0.0);
}

TEST(Stats, PastItsCapacityASampleSetKeepsAFairSample) {
  // 0..99999 in a scrambled order through 1000 slots: the median stays near 50000, the p99
  // near 99000, and the mean, min and max are exact.
  SampleSet s(1000);
  for (int64_t i = 0; i < 100000; ++i) s.Add(static_cast<double>((i * 7919) % 100000));
  EXPECT_EQ(s.count(), 100000);
  EXPECT_NEAR(s.median(), 50000, 3000);
  EXPECT_NEAR(s.p99(), 99000, 600);
  EXPECT_DOUBLE_EQ(s.mean(), 49999.5);
  EXPECT_EQ(s.min(), 0.0);
  EXPECT_EQ(s.max(), 99999.0);
  SampleSet again(1000);  // the same samples give the same figures
  for (int64_t i = 0; i < 100000; ++i) again.Add(static_cast<double>((i * 7919) % 100000));
  EXPECT_EQ(again.median(), s.median());
  // ... also when quantiles are asked for along the way (the demo's window asks twice a
  // second; a headless run only at the end): asking must not change what is kept.
  SampleSet asked(1000);
  for (int64_t i = 0; i < 100000; ++i) {
    asked.Add(static_cast<double>((i * 7919) % 100000));
    if (i % 997 == 0) (void)asked.p99();
  }
  EXPECT_EQ(asked.median(), s.median());
  EXPECT_EQ(asked.p99(), s.p99());
}

TEST(Stats, FrameTimesAreNotCappedAndP99IsNotTheFasterOfTwo) {
  // The demo's headless frame figures are a SampleSet of ms (demo_stats.h): slow frames
  // (seconds each, llvmpipe at a large size) are reported as they are, and with two frames
  // the p99 is near the slower one, not the faster.
  SampleSet frames(65536);
  frames.Add(1500);
  frames.Add(4000);
  EXPECT_DOUBLE_EQ(frames.median(), 2750);
  EXPECT_GT(frames.p99(), 3900);
  EXPECT_LE(frames.p99(), 4000);
  EXPECT_EQ(frames.max(), 4000);
  SampleSet two(16);
  two.Add(10);
  two.Add(20);
  EXPECT_GT(two.p99(), 19.8);
  EXPECT_GT(Quantile({20, 10}, 0.99), 19.8);
}

TEST(Stats, TheClockIsMonotonic) {
  const int64_t a = MonotonicNs();
  const int64_t b = MonotonicNs();
  EXPECT_GT(a, 0);
  EXPECT_GE(b, a);
}

// ---- PNG ----------------------------------------------------------------------------------

// Flat areas, a gradient and noise: every row filter has something to do.
std::vector<uint8_t> Pattern(int w, int h) {
  std::vector<uint8_t> rgb(static_cast<size_t>(w) * h * 3);
  for (size_t i = 0; i < rgb.size(); ++i) {
    const size_t y = i / (static_cast<size_t>(w) * 3), x = i % (static_cast<size_t>(w) * 3);
    rgb[i] = static_cast<uint8_t>(y < 60 ? 40 : y < 120 ? x / 2 + y : (i * 2654435761u) >> 13);
  }
  return rgb;
}

std::string TempPng(const char* name) {
  const char* dir = getenv("TMPDIR");
  return std::string(dir != nullptr && dir[0] != 0 ? dir : "/tmp") + "/shizuku_test_" +
         std::to_string(getpid()) + "_" + name;
}

struct Size {
  int w, h;
};

long FileSize(const std::string& path) {
  FILE* f = fopen(path.c_str(), "rb");
  if (f == nullptr) return -1;
  fseek(f, 0, SEEK_END);
  const long n = ftell(f);
  fclose(f);
  return n;
}

TEST(SceneLoad, AFileOfExactly1MiBIsReadAndOneByteMoreIsNot) {
  const std::string path = std::string("/tmp/shizuku_scene_") + std::to_string(getpid()) + ".scene";
  const std::string scene =
      "[scene]\nname = big\n[container cup]\nshape = cylinder\nradius = 3\nheight = 8\n"
      "position = 0 4.2 0\n";
  auto write = [&](size_t bytes) {
    std::string text = scene;
    while (text.size() < bytes) {  // comment lines, well under the 1023 bytes a line may have
      const size_t room = bytes - text.size();
      text += room > 1000 ? "#" + std::string(998, 'x') + "\n" : "#" + std::string(room - 1, 'y');
    }
    FILE* f = fopen(path.c_str(), "wb");
    if (f == nullptr) return false;
    const bool ok = fwrite(text.data(), 1, text.size(), f) == text.size();
    return fclose(f) == 0 && ok && text.size() == bytes;
  };
  static SceneDesc desc;
  char message[512];
  ASSERT_TRUE(write(size_t{1} << 20));
  EXPECT_TRUE(Scene_LoadArg(path.c_str(), &desc, message, sizeof message)) << message;
  EXPECT_STREQ(desc.name, "big");
  ASSERT_TRUE(write((size_t{1} << 20) + 1));
  EXPECT_FALSE(Scene_LoadArg(path.c_str(), &desc, message, sizeof message));
  EXPECT_NE(strstr(message, "larger than 1 MiB"), nullptr) << message;
  unlink(path.c_str());
}

TEST(Png, WritesWhatStbImageReadsBackPixelForPixel) {
  char error[256];
  for (const Size size : {Size{150, 200}, Size{1, 1}, Size{7, 3}}) {
    const int w = size.w, h = size.h;
    const std::vector<uint8_t> rgb = Pattern(w, h);
    const std::string path = TempPng("img.png");
    ASSERT_TRUE(Png_WriteRgb(path.c_str(), rgb.data(), w, h, error, sizeof error)) << error;
    std::vector<uint8_t> back(rgb.size());
    int bw = 0, bh = 0;
    ASSERT_TRUE(Png_ReadRgb(path.c_str(), back.data(), back.size(), &bw, &bh, error, sizeof error))
        << error;
    EXPECT_EQ(bw, w);
    EXPECT_EQ(bh, h);
    EXPECT_EQ(back, rgb) << w << "x" << h;
    if (w == 150) {
      EXPECT_LT(FileSize(path), static_cast<long>(rgb.size() / 2));  // compressed
    }
    unlink(path.c_str());
  }
}

TEST(Png, RefusesWhatIsNotAWholePngOrDoesNotFit) {
  const int w = 150, h = 200;
  const std::vector<uint8_t> rgb = Pattern(w, h);
  const std::string path = TempPng("bad.png");
  char error[256];
  std::vector<uint8_t> back(rgb.size());
  int bw = 0, bh = 0;
  ASSERT_TRUE(Png_WriteRgb(path.c_str(), rgb.data(), w, h, error, sizeof error)) << error;
  EXPECT_FALSE(
      Png_ReadRgb(path.c_str(), back.data(), back.size() - 1, &bw, &bh, error, sizeof error));
  EXPECT_NE(strstr(error, "do not fit"), nullptr) << error;
  ASSERT_EQ(truncate(path.c_str(), 300), 0);  // the end of the image data is gone
  EXPECT_FALSE(Png_ReadRgb(path.c_str(), back.data(), back.size(), &bw, &bh, error, sizeof error));
  FILE* f = fopen(path.c_str(), "wb");
  ASSERT_NE(f, nullptr);
  fputs("[scene]\nname = not-a-png\n", f);
  fclose(f);
  EXPECT_FALSE(Png_ReadRgb(path.c_str(), back.data(), back.size(), &bw, &bh, error, sizeof error));
  EXPECT_NE(strstr(error, "not a PNG"), nullptr) << error;
  unlink(path.c_str());
  EXPECT_FALSE(Png_ReadRgb(path.c_str(), back.data(), back.size(), &bw, &bh, error, sizeof error));
  EXPECT_NE(strstr(error, "cannot open"), nullptr) << error;
  EXPECT_FALSE(Png_WriteRgb("/nonexistent/dir/x.png", rgb.data(), w, h, error, sizeof error));
  EXPECT_NE(strstr(error, "/nonexistent/dir/x.png"), nullptr) << error;
  EXPECT_FALSE(Png_WriteRgb(path.c_str(), rgb.data(), 0, h, error, sizeof error));
}

// The files tests/png_check.py decodes on its own (CTest runs this first, with
// SHIZUKU_PNG_CHECK_DIR set: tests/CMakeLists.txt): NAME.png and the pixels it must hold,
// NAME.rgb.
TEST(Png, WritesTheFilesThePythonDecoderChecks) {
  const char* dir = getenv("SHIZUKU_PNG_CHECK_DIR");
  if (dir == nullptr || dir[0] == 0) GTEST_SKIP() << "SHIZUKU_PNG_CHECK_DIR is not set";
  char error[256];
  for (const Size size : {Size{150, 200}, Size{7, 3}, Size{1, 1}}) {
    const int w = size.w, h = size.h;
    const std::vector<uint8_t> rgb = Pattern(w, h);
    const std::string base = std::string(dir) + "/" + std::to_string(w) + "x" + std::to_string(h);
    ASSERT_TRUE(Png_WriteRgb((base + ".png").c_str(), rgb.data(), w, h, error, sizeof error))
        << error;
    FILE* f = fopen((base + ".rgb").c_str(), "wb");
    ASSERT_NE(f, nullptr) << base << ".rgb";
    ASSERT_EQ(fwrite(rgb.data(), 1, rgb.size(), f), rgb.size());
    ASSERT_EQ(fclose(f), 0);
  }
}

// ---- shizuku-sim's report and trace ------------------------------------------------------

// A report with every field set, as a run of a scene without waves, vortex or rods fills it.
RunReport PlainReport() {
  RunReport r{};
  snprintf(r.scene, sizeof r.scene, "demo");
  r.model = "key";
  r.real = "fixed";
  r.steps = 120, r.seconds = 2, r.step_hz = 60;
  r.emitted_ul = 1000, r.initial_ul = 2000, r.flows_ul = 0, r.falling_ul = 5, r.droplets_ul = 6;
  r.ground_ul = 7, r.error_ul = 0;
  r.container_count = 2;
  snprintf(r.containers[0].name, sizeof r.containers[0].name, "cup");
  r.containers[0].volume_ul = 1500, r.containers[0].level_cm = 1.25;
  r.containers[0].max_volume_ul = 3000;
  r.containers[0].outflow_point[0] = 1, r.containers[0].outflow_point[1] = 2.5;
  r.containers[0].outflow_point[2] = -3;
  snprintf(r.containers[1].name, sizeof r.containers[1].name, "jug");
  r.containers[1].volume_ul = 1482, r.containers[1].level_cm = -0.5;
  r.containers[1].max_volume_ul = 9000;
  r.peak_key_particles = 3, r.peak_segments = 2, r.peak_droplets = 1, r.droplets_created = 4;
  r.particle_pool_full = 0, r.segment_pool_full = 1, r.droplet_pool_full = 2;
  r.memory_world_bytes = 4096, r.state_hash = 0x0123456789abcdefULL;
  r.step_us_median = 3.5, r.step_us_p99 = 7.25;
  r.envelope_steps = 10, r.envelope_ratio_mean = 0.95, r.envelope_ratio_min = 0.9;
  r.envelope_ratio_max = 1.0;
  return r;
}

std::string JsonOf(const RunReport& r) {
  char* text = nullptr;
  size_t size = 0;
  FILE* f = open_memstream(&text, &size);
  Report_WriteJson(f, r);
  fclose(f);
  std::string s(text, size);
  free(text);
  return s;
}

TEST(Report, WithoutSurfacesOrRodsItIsTheReportOfBeforeByteForByte) {
  // The writer's output before surfaces and rods existed (git 94b6c95), for the same report.
  const char* before =
      "{\"scene\": \"demo\", \"model\": \"key\", \"real\": \"fixed\", \"steps\": 120, "
      "\"seconds\": 2.000000, \"step_hz\": 60,\n"
      "  \"volume_ul\": {\"emitted\": 1000, \"initial\": 2000, \"containers\": {\"cup\": 1500, "
      "\"jug\": 1482}, \"flows\": 0, \"falling\": 5, \"droplets\": 6, \"ground\": 7, "
      "\"error\": 0},\n"
      "  \"containers\": {\n"
      "    \"cup\": {\"volume_ul\": 1500, \"level_cm\": 1.25000, \"max_volume_ul\": 3000, "
      "\"outflow_point\": [1.00000, 2.50000, -3.00000]},\n"
      "    \"jug\": {\"volume_ul\": 1482, \"level_cm\": -0.50000, \"max_volume_ul\": 9000, "
      "\"outflow_point\": [0.00000, 0.00000, 0.00000]}\n"
      "  },\n"
      "  \"peak\": {\"key_particles\": 3, \"segments\": 2, \"droplets\": 1},\n"
      "  \"droplets_created\": 4,\n"
      "  \"degraded\": {\"particle_pool_full\": 0, \"segment_pool_full\": 1, "
      "\"droplet_pool_full\": 2},\n"
      "  \"memory_bytes\": {\"world\": 4096},\n"
      "  \"state_hash\": \"0123456789abcdef\",\n"
      "  \"step_us\": {\"median\": 3.500, \"p99\": 7.250},\n"
      "  \"envelope\": {\"steps\": 10, \"volume_ratio\": {\"mean\": 0.9500, \"min\": 0.9000, "
      "\"max\": 1.0000}}\n"
      "}\n";
  EXPECT_EQ(JsonOf(PlainReport()), before);
}

TEST(Report, SurfaceAndRodsAreWrittenWithTheContractsNames) {
  RunReport r = PlainReport();
  r.containers[1].has_surface = true;
  r.containers[1].surface = SurfaceReport{0.25, 3.5, 4.125, 2.5, 0.75};
  r.rod_count = 1;
  snprintf(r.rods[0].name, sizeof r.rods[0].name, "stirrer");
  r.rods[0].position[0] = 2, r.rods[0].position[1] = 8.8, r.rods[0].position[2] = -1;
  const std::string json = JsonOf(r);
  EXPECT_NE(json.find("\"outflow_point\": [0.00000, 0.00000, 0.00000],\n      \"surface\": "
                      "{\"wave_rms_mm\": 0.2500, \"wave_max_mm\": 3.5000, \"vortex_omega_rad_s\": "
                      "4.12500, \"vortex_core_cm\": 2.50000, \"vortex_dip_mm\": 0.7500}}\n  },\n"),
            std::string::npos)
      << json;
  EXPECT_EQ(json.find("surface"), json.rfind("surface")) << "only the jug has one";
  EXPECT_NE(json.find("  },\n  \"rods\": {\n    \"stirrer\": {\"position\": [2.00000, 8.80000, "
                      "-1.00000]}\n  },\n  \"peak\""),
            std::string::npos)
      << json;
}

alignas(16) unsigned char g_world[1 << 20];

// What the program fills besides the world's figures.
RunReport NamedReport() {
  RunReport r{};
  r.model = "key";
  r.real = "fixed";
  return r;
}

// A built-in scene's world, stepped `steps` times.
template <class R>
void RunBuiltin(World<R>* w, const char* name, int steps) {
  static SceneDesc desc;
  ASSERT_TRUE(Scene_LoadBuiltin(name, &desc, nullptr)) << name;
  ASSERT_LE(World<R>::BufferBytes(desc), sizeof g_world);
  ASSERT_EQ(w->Init(desc, g_world, sizeof g_world), WorldError::kOk);
  for (int k = 0; k < steps; ++k) w->Step();
}

TEST(Report, StirReportsTheVortexAndTheRodSloshTheWavesTapCupNeither) {
  static World<Fixed> w;
  static RunReport r;
  // stir, after 4 s of stirring: the glass spins, its surface dips in the middle.
  RunBuiltin(&w, "stir", 240);
  r = NamedReport();
  Report_FromWorld(w, &r);
  ASSERT_EQ(r.container_count, 1);
  ASSERT_TRUE(r.containers[0].has_surface);
  const WaveFigures<Fixed> f = WaveField_Figures(*w.surface(0));
  const SurfaceReport& s = r.containers[0].surface;
  EXPECT_EQ(s.wave_rms_mm, ToDouble(f.rms) * 10);
  EXPECT_EQ(s.wave_max_mm, ToDouble(f.max) * 10);
  EXPECT_EQ(s.vortex_omega_rad_s, ToDouble(f.omega));
  EXPECT_EQ(s.vortex_core_cm, ToDouble(f.core));
  EXPECT_EQ(s.vortex_dip_mm, ToDouble(f.dip) * 10);
  EXPECT_GT(s.vortex_omega_rad_s, 1.0);  // the rod circles at 2 turns/s (12.6 rad/s)
  EXPECT_LT(s.vortex_omega_rad_s, 12.6);
  EXPECT_GT(s.vortex_core_cm, 0.0);
  EXPECT_GT(s.vortex_dip_mm, 0.0);
  EXPECT_GE(s.wave_max_mm, s.wave_rms_mm);
  ASSERT_EQ(r.rod_count, 1);
  EXPECT_STREQ(r.rods[0].name, "stirrer");
  EXPECT_EQ(r.rods[0].position[0], ToDouble(w.rod(0).pose.position.x));
  EXPECT_EQ(r.rods[0].position[1], ToDouble(w.rod(0).pose.position.y));
  EXPECT_EQ(r.rods[0].position[2], ToDouble(w.rod(0).pose.position.z));
  std::string json = JsonOf(r);
  for (const char* key : {"\"surface\": {", "\"wave_rms_mm\": ", "\"wave_max_mm\": ",
                          "\"vortex_omega_rad_s\": ", "\"vortex_core_cm\": ", "\"vortex_dip_mm\": ",
                          "\"rods\": {", "\"stirrer\": {\"position\": ["}) {
    EXPECT_NE(json.find(key), std::string::npos) << key << " in\n" << json;
  }

  // slosh, shaken for 1.2 s: waves, no vortex, no rods.
  RunBuiltin(&w, "slosh", 72);
  r = NamedReport();
  Report_FromWorld(w, &r);
  ASSERT_TRUE(r.containers[0].has_surface);
  EXPECT_GT(r.containers[0].surface.wave_rms_mm, 0.0);
  EXPECT_GT(r.containers[0].surface.wave_max_mm, 0.0);
  EXPECT_EQ(r.containers[0].surface.vortex_omega_rad_s, 0.0);
  EXPECT_EQ(r.containers[0].surface.vortex_dip_mm, 0.0);
  EXPECT_EQ(r.rod_count, 0);
  json = JsonOf(r);
  EXPECT_NE(json.find("\"surface\": {\"wave_rms_mm\": "), std::string::npos) << json;
  EXPECT_EQ(json.find("\"rods\""), std::string::npos) << json;

  // tap-cup: no features, no rods: nothing new.
  RunBuiltin(&w, "tap-cup", 60);
  r = NamedReport();
  Report_FromWorld(w, &r);
  EXPECT_FALSE(r.containers[0].has_surface);
  EXPECT_EQ(r.rod_count, 0);
  json = JsonOf(r);
  for (const char* key : {"surface", "wave_", "vortex_", "rods"}) {
    EXPECT_EQ(json.find(key), std::string::npos) << key << " in\n" << json;
  }
}

// The trace of `steps` steps of a built-in scene: its lines.
std::vector<std::string> TraceOf(const char* name, int steps) {
  static World<Fixed> w;
  RunBuiltin(&w, name, 0);
  char* text = nullptr;
  size_t size = 0;
  FILE* f = open_memstream(&text, &size);
  Trace_WriteHeader(f, w);
  Trace_WriteRow(f, w);
  for (int k = 0; k < steps; ++k) {
    w.Step();
    Trace_WriteRow(f, w);
  }
  fclose(f);
  std::vector<std::string> lines;
  std::string all(text, size);
  free(text);
  for (size_t at = 0; at < all.size();) {
    const size_t nl = all.find('\n', at);
    lines.push_back(all.substr(at, nl - at));
    at = nl + 1;
  }
  return lines;
}

std::vector<std::string> Cells(const std::string& line) {
  std::vector<std::string> cells;
  size_t at = 0;
  for (size_t comma; (comma = line.find(',', at)) != std::string::npos; at = comma + 1) {
    cells.push_back(line.substr(at, comma - at));
  }
  cells.push_back(line.substr(at));
  return cells;
}

TEST(Trace, TheSurfaceColumnsComeAfterTheOldOnesWithTheContractsDottedNames) {
  const std::string old =
      "step,time_s,glass_ul,falling_ul,droplets_ul,flows_ul,ground_ul,emitted_ul,error_ul,"
      "key_particles,segments";
  // stir: waves and vortex.
  std::vector<std::string> lines = TraceOf("stir", 240);
  ASSERT_EQ(lines.size(), 242u);
  EXPECT_EQ(lines[0], old +
                          ",glass.wave_x_mm,glass.wave_rms_mm,glass.vortex_omega_rad_s,"
                          "glass.vortex_core_cm,glass.vortex_dip_mm");
  const size_t n = Cells(lines[0]).size();
  std::vector<std::string> last = Cells(lines.back());
  ASSERT_EQ(last.size(), n);
  EXPECT_GT(atof(last[n - 3].c_str()), 1.0) << lines.back();  // omega, rad/s
  EXPECT_GT(atof(last[n - 1].c_str()), 0.0) << lines.back();  // dip, mm
  // slosh: waves only; the wall's displacement swings both ways while it is shaken.
  lines = TraceOf("slosh", 72);
  EXPECT_EQ(lines[0], old + ",glass.wave_x_mm,glass.wave_rms_mm");
  double lo = 0, hi = 0;
  for (size_t k = 1; k < lines.size(); ++k) {
    const std::vector<std::string> c = Cells(lines[k]);
    ASSERT_EQ(c.size(), 13u) << lines[k];
    lo = std::min(lo, atof(c[11].c_str()));
    hi = std::max(hi, atof(c[11].c_str()));
  }
  EXPECT_LT(lo, -0.1);
  EXPECT_GT(hi, 0.1);
  // tap-cup: the trace of before, column for column.
  lines = TraceOf("tap-cup", 10);
  EXPECT_EQ(lines[0],
            "step,time_s,cup_ul,falling_ul,droplets_ul,flows_ul,ground_ul,emitted_ul,error_ul,"
            "key_particles,segments");
  EXPECT_EQ(Cells(lines[5]).size(), 11u);
}

}  // namespace
}  // namespace test_common
}  // namespace shizuku
