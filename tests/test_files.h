// What the test files share: reading a whole file.
#pragma once

#include <cstdio>
#include <string>

namespace shizuku {

/// The bytes of the file at `path`; empty if it cannot be read.
inline std::string Test_ReadFile(const std::string& path) {
  std::string s;
  FILE* f = fopen(path.c_str(), "rb");
  if (f == nullptr) return s;
  char buf[4096];
  size_t n;
  while ((n = fread(buf, 1, sizeof buf, f)) > 0) s.append(buf, n);
  fclose(f);
  return s;
}

}  // namespace shizuku
