// Decimal_Parse (shizuku/decimal.h): decimal text to value x 10^6, exactly.
#include "shizuku/decimal.h"

#include <climits>

namespace shizuku {
namespace {

bool IsDigit(char c) {
  return c >= '0' && c <= '9';
}
int DigitOf(char c) {
  return c - '0';
}

}  // namespace

DecimalResult Decimal_ParseScaled(const char* p, size_t n, int digits10, int64_t* out) {
  size_t i = 0;
  bool negative = false;
  if (i < n && (p[i] == '+' || p[i] == '-')) {
    negative = p[i] == '-';
    ++i;
  }
  // Up to 19-20 significant digits are kept in `m`; the value is m x 10^exp10. Of the digits
  // that do not fit, only the first can matter (when it is the rounding digit).
  constexpr uint64_t kKeepLimit = (UINT64_MAX - 9u) / 10u;
  uint64_t m = 0;
  int64_t exp10 = 0;
  int digits = 0;
  int first_dropped = 0;
  bool dropped = false;
  for (; i < n && IsDigit(p[i]); ++i, ++digits) {
    const int d = DigitOf(p[i]);
    if (m <= kKeepLimit) {
      m = m * 10u + static_cast<uint64_t>(d);
    } else {
      ++exp10;
      if (!dropped) first_dropped = d;
      dropped = true;
    }
  }
  if (i < n && p[i] == '.') {
    for (++i; i < n && IsDigit(p[i]); ++i, ++digits) {
      const int d = DigitOf(p[i]);
      if (m <= kKeepLimit) {
        m = m * 10u + static_cast<uint64_t>(d);
        --exp10;
      } else {
        if (!dropped) first_dropped = d;
        dropped = true;
      }
    }
  }
  if (digits == 0) return DecimalResult::kBad;
  if (i < n && (p[i] == 'e' || p[i] == 'E')) {
    ++i;
    bool exp_negative = false;
    if (i < n && (p[i] == '+' || p[i] == '-')) {
      exp_negative = p[i] == '-';
      ++i;
    }
    const size_t start = i;
    int64_t e = 0;
    for (; i < n && IsDigit(p[i]); ++i) {
      if (e < 100000) e = e * 10 + DigitOf(p[i]);
    }
    if (i == start) return DecimalResult::kBad;
    exp10 += exp_negative ? -e : e;
  }
  if (i != n) return DecimalResult::kBad;
  if (m == 0) {
    *out = 0;
    return DecimalResult::kOk;
  }
  const int64_t shift = exp10 + digits10;  // value x 10^digits10 = m x 10^shift
  uint64_t v = m;
  if (shift >= 0) {
    for (int64_t k = 0; k < shift; ++k) {
      if (v > UINT64_MAX / 10u) return DecimalResult::kTooBig;
      v *= 10u;
    }
    if (shift == 0 && dropped && first_dropped >= 5) {
      if (v >= static_cast<uint64_t>(INT64_MAX)) return DecimalResult::kTooBig;
      ++v;
    }
  } else {
    if (shift < -21) {  // m < 2 x 10^19, so m x 10^shift < 0.002: it rounds to 0
      *out = 0;
      return DecimalResult::kOk;
    }
    int last = 0;
    for (int64_t k = 0; k < -shift; ++k) {
      last = static_cast<int>(v % 10u);
      v /= 10u;
    }
    if (last >= 5) ++v;  // half away from zero: the first dropped digit decides alone
  }
  if (v > static_cast<uint64_t>(INT64_MAX)) return DecimalResult::kTooBig;
  *out = negative ? -static_cast<int64_t>(v) : static_cast<int64_t>(v);
  return DecimalResult::kOk;
}

DecimalResult Decimal_Parse(const char* p, size_t n, int64_t* out) {
  return Decimal_ParseScaled(p, n, 6, out);
}

}  // namespace shizuku
