// What the fuzz targets share: a check that aborts (libFuzzer then saves the input), the
// one-line rule for error messages, and feeding bytes to a decoder in fuzzed pieces.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>

/// A property of the code under test: on failure, say which and abort (a finding).
#define FUZZ_CHECK(cond) ((cond) ? (void)0 : shizuku_fuzz::Fail(#cond, __FILE__, __LINE__))

namespace shizuku_fuzz {

[[noreturn]] inline void Fail(const char* what, const char* file, int line) {
  fprintf(stderr, "%s:%d: fuzz check failed: %s\n", file, line, what);
  abort();
}

/// A message of the project's error contract: 0-terminated within its `capacity` bytes, not
/// empty, and one line.
inline bool IsOneLine(const char* message, size_t capacity) {
  const void* end = memchr(message, 0, capacity);
  if (end == nullptr) return false;
  const size_t length = static_cast<size_t>(static_cast<const char*>(end) - message);
  return length > 0 && memchr(message, '\n', length) == nullptr;
}

/// Calls feed(bytes, n) over [data, data + size) cut into pieces of 1..64 bytes, the cuts
/// drawn from `seed` (a device's reads split records anywhere).
template <class Feed>
void FeedInPieces(const uint8_t* data, size_t size, uint32_t seed, Feed feed) {
  uint32_t x = seed * 2654435761u + 1u;
  size_t at = 0;
  while (at < size) {
    x ^= x << 13, x ^= x >> 17, x ^= x << 5;
    size_t n = 1 + x % 64u;
    if (n > size - at) n = size - at;
    feed(data + at, n);
    at += n;
  }
}

}  // namespace shizuku_fuzz
