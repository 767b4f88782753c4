// Exact decimal numbers as integers: the one number reader of scene files and input logs.
//
// A number is kept as its value x 10^6 (a "Dec", or e6 value), rounded half away from zero,
// so that what a file says gives bit-identical inputs on every machine and every scalar type.
// No heap, no libc, no floating point.
#pragma once

#include <cstddef>
#include <cstdint>

namespace shizuku {

enum class DecimalResult : uint8_t {
  kOk,      ///< *e6 holds the value x 10^6
  kBad,     ///< not a number of the form below
  kTooBig,  ///< a number, but its value x 10^6 does not fit an int64
};

/// Parses the `n` bytes at `text` as [+-]digits[.digits][e|E[+-]digits] (either digit run
/// may be empty, not both; nothing else, not even white space) into value x 10^6, rounded
/// half away from zero. *e6 is written only on kOk.
DecimalResult Decimal_Parse(const char* text, size_t n, int64_t* e6);

/// The same, into value x 10^digits10 (0..18): a molarity as pmol/L is digits10 = 12.
DecimalResult Decimal_ParseScaled(const char* text, size_t n, int digits10, int64_t* out);

}  // namespace shizuku
