// A tiny text builder for messages: appends to a fixed, caller-owned buffer, never writes
// past it and keeps it 0-terminated. No heap, no libc (the core may not call snprintf).
#pragma once

#include <cstddef>
#include <cstdint>

namespace shizuku {

/// Builds one line of text in `buffer` (capacity bytes, including the terminating 0).
/// Control characters become '?', so the result is always a single printable line. Text
/// that does not fit is dropped, and a cut never leaves half of a UTF-8 character.
class TextBuilder {
 public:
  TextBuilder(char* buffer, size_t capacity) : buf_(buffer), cap_(capacity) {
    if (cap_ > 0) buf_[0] = 0;
  }

  TextBuilder& Char(char c) {
    if (full_ || cap_ == 0) return *this;
    if (len_ + 1 >= cap_) {
      full_ = true;
      // Drop a UTF-8 sequence that has lost its tail (and, simply, its last whole one).
      while (len_ > 0 && (static_cast<unsigned char>(buf_[len_ - 1]) & 0xC0u) == 0x80u) --len_;
      if (len_ > 0 && (static_cast<unsigned char>(buf_[len_ - 1]) & 0xC0u) == 0xC0u) --len_;
      buf_[len_] = 0;
      return *this;
    }
    const unsigned char u = static_cast<unsigned char>(c);
    buf_[len_++] = (u < 0x20u || u == 0x7Fu) ? '?' : c;
    buf_[len_] = 0;
    return *this;
  }
  TextBuilder& Text(const char* s) {
    if (s != nullptr) {
      while (*s != 0) Char(*s++);
    }
    return *this;
  }
  TextBuilder& Text(const char* s, size_t n) {
    for (size_t i = 0; i < n; ++i) Char(s[i]);
    return *this;
  }
  /// `s` in double quotes, cut to about `max` bytes (with "...") if it is longer.
  TextBuilder& Quoted(const char* s, size_t n, size_t max = 40) {
    Char('"');
    if (n <= max) {
      Text(s, n);
    } else {
      size_t cut = max;
      while (cut > 0 && (static_cast<unsigned char>(s[cut]) & 0xC0u) == 0x80u) --cut;
      Text(s, cut).Text("...");
    }
    return Char('"');
  }
  TextBuilder& Uint(uint64_t v) {
    char digits[20];
    int n = 0;
    do {
      digits[n++] = static_cast<char>('0' + static_cast<int>(v % 10u));
      v /= 10u;
    } while (v != 0);
    while (n > 0) Char(digits[--n]);
    return *this;
  }
  TextBuilder& Int(int64_t v) {
    if (v < 0) {
      Char('-');
      return Uint(0u - static_cast<uint64_t>(v));
    }
    return Uint(static_cast<uint64_t>(v));
  }
  /// A decimal held as value x 10^6 ("Dec"), without trailing zeros: 1500000 -> "1.5".
  TextBuilder& Micro(int64_t e6) {
    uint64_t mag = static_cast<uint64_t>(e6);
    if (e6 < 0) {
      Char('-');
      mag = 0u - mag;
    }
    Uint(mag / 1000000u);
    uint64_t frac = mag % 1000000u;
    if (frac != 0) {
      Char('.');
      uint64_t unit = 100000u;
      while (frac != 0) {
        Char(static_cast<char>('0' + static_cast<int>(frac / unit)));
        frac %= unit;
        unit /= 10u;
      }
    }
    return *this;
  }

  size_t length() const { return len_; }
  bool full() const { return full_; }

 private:
  char* buf_;
  size_t cap_;
  size_t len_ = 0;
  bool full_ = false;
};

}  // namespace shizuku
