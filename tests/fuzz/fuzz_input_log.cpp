// libFuzzer target: the input-log reader. Every line goes through InputLog_Parse (a record
// formats and parses back to itself; an error is one line), and the whole input is read as
// a log file (InputLogReader_Open / _Next over a memory file), as `--input FILE` does.
#include <sys/mman.h>
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstring>

#include "fuzz_common.h"
#include "platform/input/input_log.h"

using namespace shizuku;

namespace {

bool SameRecord(const InputRecord& a, const InputRecord& b) {
  if (a.step != b.step || a.kind != b.kind) return false;
  switch (a.kind) {
    case InputKind::kPose:
      return a.index == b.index && memcmp(a.pos_e6, b.pos_e6, sizeof a.pos_e6) == 0 &&
             memcmp(a.deg_e6, b.deg_e6, sizeof a.deg_e6) == 0;
    case InputKind::kTap:
      return a.index == b.index && a.on == b.on;
    case InputKind::kSplash:
    case InputKind::kModel:
      return a.on == b.on;
    default:
      return true;
  }
}

void ParseLines(const uint8_t* data, size_t size) {
  char line[1024];
  size_t at = 0;
  while (at < size) {
    const void* nl = memchr(data + at, '\n', size - at);
    const size_t end =
        nl != nullptr ? static_cast<size_t>(static_cast<const uint8_t*>(nl) - data) : size;
    size_t n = end - at;
    if (n > sizeof line - 1) n = sizeof line - 1;
    memcpy(line, data + at, n);
    line[n] = 0;  // a NUL inside ends the line early, as it would for a C string
    at = end + 1;
    InputRecord r{};
    char error[200];
    const int k = InputLog_Parse(line, &r, error, sizeof error);
    FUZZ_CHECK(k >= -1 && k <= 1);
    if (k < 0) FUZZ_CHECK(shizuku_fuzz::IsOneLine(error, sizeof error));
    if (k <= 0) continue;
    FUZZ_CHECK(r.step >= 0 && r.step <= kInputLogMaxStep);
    char text[256];
    FUZZ_CHECK(InputLog_Format(r, text, sizeof text));
    InputRecord back{};
    FUZZ_CHECK(InputLog_Parse(text, &back, error, sizeof error) == 1);
    FUZZ_CHECK(SameRecord(r, back));
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  ParseLines(data, size);

  static int fd = -1;
  static char path[64];
  if (fd < 0) {
    fd = memfd_create("fuzz-input-log", 0);
    FUZZ_CHECK(fd >= 0);
    snprintf(path, sizeof path, "/proc/self/fd/%d", fd);
  }
  FUZZ_CHECK(ftruncate(fd, 0) == 0);
  FUZZ_CHECK(pwrite(fd, data, size, 0) == static_cast<ssize_t>(size));

  InputLogReader reader;
  char error[512];
  if (!InputLogReader_Open(&reader, path, error, sizeof error)) {
    FUZZ_CHECK(shizuku_fuzz::IsOneLine(error, sizeof error));
    return 0;
  }
  // Replay: every record is handed out at its own step, in order.
  InputRecord r{};
  int64_t last = -1;
  while (reader.has_pending) {
    const int64_t step = reader.pending.step;
    FUZZ_CHECK(step >= last);
    FUZZ_CHECK(InputLogReader_Next(&reader, step, &r));
    FUZZ_CHECK(r.step == step);
    last = step;
  }
  FUZZ_CHECK(!reader.failed);
  FUZZ_CHECK(reader.end_step >= -1 && reader.end_step <= kInputLogMaxStep);
  FUZZ_CHECK(memchr(reader.info, 0, sizeof reader.info) != nullptr);
  InputLogReader_Close(&reader);
  return 0;
}
