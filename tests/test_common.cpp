// platform/common: the command-line helpers (cli.h) and the statistics (stats.h).
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "platform/common/cli.h"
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
  for (const char* bad : {"", " 1", "1 ", "-3", "86401", "nan", "inf", "1e999", "two"}) {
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
  EXPECT_EXIT(Parse({"--s", "1"}), two, "unknown option '--s'");  // ambiguous: --seconds, --size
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
}

TEST(Stats, TheClockIsMonotonic) {
  const int64_t a = MonotonicNs();
  const int64_t b = MonotonicNs();
  EXPECT_GT(a, 0);
  EXPECT_GE(b, a);
}

}  // namespace
}  // namespace shizuku
