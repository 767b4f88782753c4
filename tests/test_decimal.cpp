// Decimal_Parse: the one number reader of scene files and input logs.
#include <gtest/gtest.h>

#include <cstring>

#include "shizuku/decimal.h"

namespace shizuku {
namespace test_decimal {
namespace {

DecimalResult Parse(const char* s, int64_t* e6) {
  return Decimal_Parse(s, std::strlen(s), e6);
}

TEST(Decimal, ExactValuesTimesAMillion) {
  struct Case {
    const char* text;
    int64_t e6;
  } const cases[] = {
      {"0", 0},
      {"1", 1000000},
      {"-2.5", -2500000},
      {"+.5", 500000},
      {"7.", 7000000},
      {"0.000001", 1},
      {"1e3", 1000000000},
      {"1.5E-3", 1500},
      {"-0", 0},
      {"0.0000005", 1},         // half away from zero
      {"-0.0000005", -1},       // half away from zero
      {"0.00000049999999", 0},  // below half
      {"1234567890123.456789", INT64_C(1234567890123456789)},
      {"123456789012345678901234e-11", INT64_C(1234567890123456789)},  // 24 digits, rounded
  };
  for (const Case& c : cases) {
    int64_t v = 42;
    ASSERT_EQ(Parse(c.text, &v), DecimalResult::kOk) << c.text;
    EXPECT_EQ(v, c.e6) << c.text;
  }
}

TEST(Decimal, RejectsWhatIsNotANumber) {
  const char* bad[] = {"",    "-",  "+",  ".",    "e5",  "1e",  "1e+",  "1.2.3",
                       "1,5", " 1", "1 ", "0x10", "nan", "inf", "1e5x", "--1"};
  for (const char* s : bad) {
    int64_t v = 42;
    EXPECT_EQ(Parse(s, &v), DecimalResult::kBad) << "'" << s << "'";
    EXPECT_EQ(v, 42) << "written on failure: '" << s << "'";
  }
}

TEST(Decimal, TooBigIsSaidSo) {
  int64_t v = 42;
  EXPECT_EQ(Parse("9223372036855", &v), DecimalResult::kTooBig);  // x 10^6 > INT64_MAX
  EXPECT_EQ(Parse("-1e300", &v), DecimalResult::kTooBig);
  EXPECT_EQ(Parse("99999999999999999999999999999", &v), DecimalResult::kTooBig);
  EXPECT_EQ(v, 42);
  ASSERT_EQ(Parse("9223372036854", &v), DecimalResult::kOk);  // fits
  EXPECT_EQ(v, INT64_C(9223372036854000000));
  ASSERT_EQ(Parse("1e-300", &v), DecimalResult::kOk);  // underflows to 0, not an error
  EXPECT_EQ(v, 0);
}

TEST(Decimal, OnlyTheGivenBytesAreRead) {
  int64_t v = 0;
  ASSERT_EQ(Decimal_Parse("2.5 cm", 3, &v), DecimalResult::kOk);
  EXPECT_EQ(v, 2500000);
}

}  // namespace
}  // namespace test_decimal
}  // namespace shizuku
