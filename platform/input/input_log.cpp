#include "platform/input/input_log.h"

#include <sys/stat.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "shizuku/decimal.h"

namespace shizuku {
namespace {

const char* SkipSpace(const char* s) {
  while (*s == ' ' || *s == '\t') ++s;
  return s;
}

// The next word of `s` into `word` (n >= 8 bytes); returns the rest. A word too long for
// `word` is cut and ends in "...", so that it is no number or keyword (a cut number could
// read as another one: its exponent cut off).
const char* Word(const char* s, char* word, size_t n) {
  s = SkipSpace(s);
  size_t k = 0;
  bool cut = false;
  while (*s != 0 && *s != ' ' && *s != '\t' && *s != '\r') {
    if (k + 1 < n) {
      word[k++] = *s;
    } else {
      cut = true;
    }
    ++s;
  }
  word[k] = 0;
  if (cut) memcpy(word + n - 4, "...", 4);
  return s;
}

bool ParseInt(const char* w, int64_t lo, int64_t hi, int64_t* out) {
  if (*w == 0) return false;
  char* end = nullptr;
  errno = 0;
  const long long v = strtoll(w, &end, 10);
  if (*end != 0 || errno != 0 || v < lo || v > hi) return false;
  *out = v;
  return true;
}

}  // namespace

bool InputLog_ParseE6(const char* text, int64_t* e6) {
  return Decimal_Parse(text, strlen(text), e6) == DecimalResult::kOk;
}

void InputLog_FormatE6(int64_t e6, char* out, size_t n) {
  const bool negative = e6 < 0;
  const uint64_t m = negative ? 0 - static_cast<uint64_t>(e6) : static_cast<uint64_t>(e6);
  snprintf(out, n, "%s%llu.%06llu", negative ? "-" : "",
           static_cast<unsigned long long>(m / 1000000),
           static_cast<unsigned long long>(m % 1000000));
}

bool InputLog_Format(const InputRecord& r, char* line, size_t n) {
  int len = 0;
  const long long step = static_cast<long long>(r.step);
  switch (r.kind) {
    case InputKind::kPose:
    case InputKind::kRodPose: {
      char v[6][32];
      for (int k = 0; k < 3; ++k) InputLog_FormatE6(r.pos_e6[k], v[k], sizeof v[k]);
      for (int k = 0; k < 3; ++k) InputLog_FormatE6(r.deg_e6[k], v[3 + k], sizeof v[3 + k]);
      len = snprintf(line, n, "%lld %s %d %s %s %s %s %s %s", step,
                     r.kind == InputKind::kPose ? "pose" : "rod", r.index, v[0], v[1], v[2], v[3],
                     v[4], v[5]);
      break;
    }
    case InputKind::kTap:
      len = snprintf(line, n, "%lld tap %d %s", step, r.index, r.on ? "open" : "closed");
      break;
    case InputKind::kReset:
      len = snprintf(line, n, "%lld reset", step);
      break;
    case InputKind::kSplash:
      len = snprintf(line, n, "%lld splash %s", step, r.on ? "on" : "off");
      break;
    case InputKind::kModel:
      len = snprintf(line, n, "%lld model %s", step, r.on ? "conventional" : "key");
      break;
    case InputKind::kEnd:
      len = snprintf(line, n, "%lld end", step);
      break;
  }
  return len > 0 && static_cast<size_t>(len) < n;
}

int InputLog_Parse(const char* line, InputRecord* out, char* error, size_t n) {
  const char* s = SkipSpace(line);
  if (*s == 0 || *s == '#' || *s == '\r' || *s == '\n') return 0;
  char w[64];
  InputRecord r{};
  s = Word(s, w, sizeof w);
  if (!ParseInt(w, 0, kInputLogMaxStep, &r.step)) {
    snprintf(error, n, "'%s' is not a step number (0 to %lld)", w,
             static_cast<long long>(kInputLogMaxStep));
    return -1;
  }
  s = Word(s, w, sizeof w);
  int64_t v = 0;
  if (strcmp(w, "pose") == 0 || strcmp(w, "rod") == 0) {
    const bool rod = strcmp(w, "rod") == 0;
    const char* what = rod ? "rod" : "pose";
    r.kind = rod ? InputKind::kRodPose : InputKind::kPose;
    s = Word(s, w, sizeof w);
    if (!ParseInt(w, 0, 255, &v)) {
      snprintf(error, n, "%s: '%s' is not a %s index", what, w, rod ? "rod" : "container");
      return -1;
    }
    r.index = static_cast<int>(v);
    for (int k = 0; k < 6; ++k) {
      s = Word(s, w, sizeof w);
      int64_t* dst = k < 3 ? &r.pos_e6[k] : &r.deg_e6[k - 3];
      if (!InputLog_ParseE6(w, dst)) {
        snprintf(error, n, "%s: '%s' is not a number", what, w);
        return -1;
      }
      // As a scene's own numbers: positions within 10000 cm, angles within 3600 degrees.
      const int64_t limit =
          static_cast<int64_t>((k < 3 ? kInputLogMaxCm : kInputLogMaxDegrees) * 1e6);
      if (*dst > limit || *dst < -limit) {
        snprintf(error, n, "%s: %s is out of range (%s)", what, w,
                 k < 3 ? "-10000..10000 cm" : "-3600..3600 degrees");
        return -1;
      }
    }
  } else if (strcmp(w, "tap") == 0) {
    r.kind = InputKind::kTap;
    s = Word(s, w, sizeof w);
    if (!ParseInt(w, 0, 255, &v)) {
      snprintf(error, n, "tap: '%s' is not a source index", w);
      return -1;
    }
    r.index = static_cast<int>(v);
    s = Word(s, w, sizeof w);
    if (strcmp(w, "open") != 0 && strcmp(w, "closed") != 0) {
      snprintf(error, n, "tap: '%s' is not open or closed", w);
      return -1;
    }
    r.on = strcmp(w, "open") == 0;
  } else if (strcmp(w, "reset") == 0) {
    r.kind = InputKind::kReset;
  } else if (strcmp(w, "splash") == 0) {
    r.kind = InputKind::kSplash;
    s = Word(s, w, sizeof w);
    if (strcmp(w, "on") != 0 && strcmp(w, "off") != 0) {
      snprintf(error, n, "splash: '%s' is not on or off", w);
      return -1;
    }
    r.on = strcmp(w, "on") == 0;
  } else if (strcmp(w, "model") == 0) {
    r.kind = InputKind::kModel;
    s = Word(s, w, sizeof w);
    if (strcmp(w, "key") != 0 && strcmp(w, "conventional") != 0) {
      snprintf(error, n, "model: '%s' is not key or conventional", w);
      return -1;
    }
    r.on = strcmp(w, "conventional") == 0;
  } else if (strcmp(w, "end") == 0) {
    r.kind = InputKind::kEnd;
  } else {
    snprintf(error, n, "unknown command '%s'", w);
    return -1;
  }
  s = SkipSpace(s);
  if (*s != 0 && *s != '\r' && *s != '\n' && *s != '#') {
    snprintf(error, n, "unexpected '%s' at the end of the line", s);
    return -1;
  }
  *out = r;
  return 1;
}

bool InputLogWriter_Open(InputLogWriter* w, const char* path, const char* info, char* error,
                         size_t n) {
  w->records = 0;
  w->file = fopen(path, "w");
  if (w->file == nullptr) {
    snprintf(error, n, "%s: cannot write: %s", path, strerror(errno));
    return false;
  }
  fprintf(w->file, "# shizuku input log 1\n# %s\n", info != nullptr ? info : "");
  return true;
}

void InputLogWriter_Write(InputLogWriter* w, const InputRecord& r) {
  if (w->file == nullptr) return;
  char line[256];
  if (InputLog_Format(r, line, sizeof line)) {
    fputs(line, w->file);
    fputc('\n', w->file);
    ++w->records;
  }
}

bool InputLogWriter_Close(InputLogWriter* w) {
  if (w->file == nullptr) return true;
  const bool ok = ferror(w->file) == 0;
  const bool closed = fclose(w->file) == 0;
  w->file = nullptr;
  return ok && closed;
}

namespace {

// One line without its newline into `line` (at most n - 1 characters): 1 read, 0 the end
// of the file, -1 an error in r->error (too long, a NUL byte, a read error).
int ReadLine(InputLogReader* r, char* line, size_t n) {
  size_t len = 0;
  int c;
  while ((c = getc(r->file)) != EOF && c != '\n') {
    if (c == 0) {
      snprintf(r->error, sizeof r->error, "%s:%d: a NUL byte in the line", r->path, r->line + 1);
      return -1;
    }
    if (len + 1 >= n) {
      snprintf(r->error, sizeof r->error, "%s:%d: line too long", r->path, r->line + 1);
      return -1;
    }
    line[len++] = static_cast<char>(c);
  }
  line[len] = 0;
  if (c == EOF && ferror(r->file)) {
    snprintf(r->error, sizeof r->error, "%s: cannot read: %s", r->path, strerror(errno));
    return -1;
  }
  if (c == EOF && len == 0) return 0;
  ++r->line;
  return 1;
}

// Reads lines until a record (true) or the end of the file (false; `failed` on an error).
bool ReadRecord(InputLogReader* r, InputRecord* out) {
  char line[512];
  for (;;) {
    const int got = ReadLine(r, line, sizeof line);
    if (got < 0) r->failed = true;
    if (got <= 0) return false;
    line[strcspn(line, "\r")] = 0;
    char why[200];
    const int k = InputLog_Parse(line, out, why, sizeof why);
    if (k < 0) {
      snprintf(r->error, sizeof r->error, "%s:%d: %s", r->path, r->line, why);
      r->failed = true;
      return false;
    }
    if (k > 0) return true;
  }
}

bool Refuse(InputLogReader* r, char* error, size_t n, const char* message) {
  snprintf(error, n, "%s", message);
  InputLogReader_Close(r);
  return false;
}

}  // namespace

bool InputLogReader_Open(InputLogReader* r, const char* path, char* error, size_t n) {
  *r = InputLogReader{};
  r->end_step = -1;
  snprintf(r->path, sizeof r->path, "%s", path);
  char message[600];
  r->file = fopen(path, "r");
  if (r->file == nullptr) {
    snprintf(error, n, "%s: cannot open: %s", path, strerror(errno));
    return false;
  }
  struct stat st;
  if (fstat(fileno(r->file), &st) != 0 || S_ISDIR(st.st_mode)) {
    snprintf(message, sizeof message, "%s: not a file", path);
    return Refuse(r, error, n, message);
  }
  // The header: the first line names the format, the second (optional) says what wrote it.
  // It is checked before anything else is read, so that an endless device (/dev/zero) is
  // refused at once.
  static const char kHeader[] = "# shizuku input log 1";
  constexpr size_t kHeaderLength = sizeof kHeader - 1;
  char head[kHeaderLength + 1];
  const size_t head_bytes = fread(head, 1, sizeof head, r->file);
  if (head_bytes < kHeaderLength || memcmp(head, kHeader, kHeaderLength) != 0 ||
      (head_bytes > kHeaderLength && head[kHeaderLength] != '\n' && head[kHeaderLength] != '\r')) {
    snprintf(message, sizeof message, "%s: not a shizuku input log (its first line must be '%s')",
             path, kHeader);
    return Refuse(r, error, n, message);
  }
  if (!S_ISREG(st.st_mode)) {
    // A pipe or a terminal cannot be read twice: copy it to a temporary file first (the
    // header too), at most kInputLogMaxSpoolBytes.
    FILE* copy = tmpfile();
    if (copy == nullptr) {
      snprintf(message, sizeof message, "%s: cannot make a temporary copy: %s", path,
               strerror(errno));
      return Refuse(r, error, n, message);
    }
    long total = static_cast<long>(head_bytes);
    bool failed = fwrite(head, 1, head_bytes, copy) != head_bytes;
    char buf[4096];
    size_t got;
    while (!failed && total <= kInputLogMaxSpoolBytes &&
           (got = fread(buf, 1, sizeof buf, r->file)) > 0) {
      total += static_cast<long>(got);
      failed = fwrite(buf, 1, got, copy) != got;
    }
    failed = failed || ferror(r->file) != 0;
    const int saved = errno;
    fclose(r->file);
    r->file = copy;
    if (total > kInputLogMaxSpoolBytes) {
      snprintf(message, sizeof message, "%s: longer than %ld bytes: not a log", path,
               kInputLogMaxSpoolBytes);
      return Refuse(r, error, n, message);
    }
    if (failed) {
      snprintf(message, sizeof message, "%s: cannot read: %s", path, strerror(saved));
      return Refuse(r, error, n, message);
    }
  }
  // First pass: check every line, find `end` and the order of steps.
  rewind(r->file);
  InputRecord rec{};
  int64_t last = 0;
  int end_line = 0;
  while (ReadRecord(r, &rec)) {
    if (end_line > 0) {
      // A replay stops at `end`: what follows would never be applied.
      snprintf(r->error, sizeof r->error, "%s:%d: a record after the log's end (line %d)", path,
               r->line, end_line);
      r->failed = true;
      break;
    }
    if (rec.step < last) {
      snprintf(r->error, sizeof r->error, "%s:%d: step %lld comes after step %lld", path, r->line,
               static_cast<long long>(rec.step), static_cast<long long>(last));
      r->failed = true;
      break;
    }
    last = rec.step;
    if (rec.kind == InputKind::kEnd) {
      r->end_step = rec.step;
      end_line = r->line;
    }
  }
  if (r->failed) return Refuse(r, error, n, r->error);
  // What wrote it: the second line, when it is a comment.
  rewind(r->file);
  r->line = 0;
  char line[256];
  if (ReadLine(r, line, sizeof line) > 0 && ReadLine(r, line, sizeof line) > 0 && line[0] == '#') {
    const char* t = line + 1;
    while (*t == ' ') ++t;
    snprintf(r->info, sizeof r->info, "%.*s", static_cast<int>(strcspn(t, "\r")), t);
  }
  rewind(r->file);
  r->line = 0;
  r->error[0] = 0;
  r->has_pending = ReadRecord(r, &r->pending);
  if (r->failed) return Refuse(r, error, n, r->error);
  return true;
}

bool InputLogReader_Next(InputLogReader* r, int64_t step, InputRecord* out) {
  if (!r->has_pending || r->pending.step > step) return false;
  if (r->pending.step < step) {
    snprintf(r->error, sizeof r->error, "%s:%d: record for step %lld reached at step %lld", r->path,
             r->line, static_cast<long long>(r->pending.step), static_cast<long long>(step));
    r->failed = true;
    r->has_pending = false;
    return false;
  }
  *out = r->pending;
  r->has_pending = ReadRecord(r, &r->pending);
  return true;
}

void InputLogReader_Close(InputLogReader* r) {
  if (r->file != nullptr) fclose(r->file);
  r->file = nullptr;
  r->has_pending = false;
}

}  // namespace shizuku
