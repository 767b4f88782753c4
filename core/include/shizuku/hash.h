// FNV-1a, 64-bit: the state hash. Values are fed in a fixed byte order (little-endian
// words), so the hash of the same state is the same on every architecture.
#pragma once

#include <cstdint>

#include "shizuku/fixed.h"

namespace shizuku {

class Hasher {
 public:
  void AddU8(uint8_t v) {
    h_ ^= v;
    h_ *= 0x100000001b3ull;
  }
  void AddU32(uint32_t v) {
    for (int i = 0; i < 4; ++i) AddU8(static_cast<uint8_t>(v >> (8 * i)));
  }
  void AddU64(uint64_t v) {
    AddU32(static_cast<uint32_t>(v));
    AddU32(static_cast<uint32_t>(v >> 32));
  }
  void AddI64(int64_t v) { AddU64(static_cast<uint64_t>(v)); }
  void Add(Fixed v) { AddU32(static_cast<uint32_t>(v.raw())); }
  void Add(float v) {
    uint32_t b;
    __builtin_memcpy(&b, &v, sizeof b);
    AddU32(b);
  }
  void Add(double v) {
    uint64_t b;
    __builtin_memcpy(&b, &v, sizeof b);
    AddU64(b);
  }
  uint64_t value() const { return h_; }

 private:
  uint64_t h_ = 0xcbf29ce484222325ull;
};

}  // namespace shizuku
