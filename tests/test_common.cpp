// platform/common: the command-line helpers (cli.h), the statistics (stats.h) and PNG files
// (png_write.h; tests/png_check.py decodes what these tests write with Python's zlib).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "platform/common/cli.h"
#include "platform/common/png_write.h"
#include "platform/common/scene_load.h"
#include "platform/common/stats.h"

namespace shizuku {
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

}  // namespace
}  // namespace shizuku
