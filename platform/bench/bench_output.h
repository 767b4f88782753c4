// shizuku-bench's output files (--csv, --svg, --md): checked before a benchmark runs, so
// that a path that cannot be written is one line and exit status 2 at once rather than an
// error after minutes of measuring; written after it. No directory is created for them
// (`all --out DIR` creates DIR itself).
#pragma once

#include <cstddef>
#include <string>

namespace shizuku {
namespace bench {

/// True if `path` can be tried: its directory exists and is one, and `path` is no
/// directory. Else false and the reason in `why`. Creates nothing.
bool OutputPathOk(const char* path, char* why, size_t n);
/// "PROGRAM: FLAG: cannot write 'PATH': why" on one line and exit status 2 unless
/// OutputPathOk(path). A null `path` is fine (no such output).
void CheckOutputPath(const char* program, const char* flag, const char* path);
/// Writes `text` to `path` (its directory must exist); one line on stderr and false on
/// failure.
bool WriteFile(const char* path, const std::string& text);

}  // namespace bench
}  // namespace shizuku
