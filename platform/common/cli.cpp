// The programs' command lines (cli.h): getopt_long and checked values.
#include "platform/common/cli.h"

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace shizuku {

namespace {

bool StartsWithDigitOrSign(const char* s) {
  return isdigit(static_cast<unsigned char>(s[0])) != 0 || s[0] == '-' || s[0] == '+';
}

// All of `s` is a decimal number: [+-] digits [. digits] [e [+-] digits], with a digit
// before or after the point. No space, no hex (strtod reads "0x10"), no nan or inf.
bool IsDecimal(const char* s) {
  if (*s == '+' || *s == '-') ++s;
  int digits = 0;
  for (; isdigit(static_cast<unsigned char>(*s)) != 0; ++s) ++digits;
  if (*s == '.') {
    for (++s; isdigit(static_cast<unsigned char>(*s)) != 0; ++s) ++digits;
  }
  if (digits == 0) return false;
  if (*s == 'e' || *s == 'E') {
    ++s;
    if (*s == '+' || *s == '-') ++s;
    if (isdigit(static_cast<unsigned char>(*s)) == 0) return false;
    while (isdigit(static_cast<unsigned char>(*s)) != 0) ++s;
  }
  return *s == 0;
}

// Whole decimal digits at `s` (at least one) up to `*end`, in lo..hi.
bool ParseDigits(const char* s, const char** end, long lo, long hi, long* out) {
  if (isdigit(static_cast<unsigned char>(s[0])) == 0) return false;
  char* e = nullptr;
  errno = 0;
  const long v = strtol(s, &e, 10);
  if (errno != 0 || v < lo || v > hi) return false;
  *end = e;
  *out = v;
  return true;
}

// `s` for a one-line message: control characters as \xNN, cut to fit `n`.
const char* Printable(const char* s, char* out, size_t n) {
  size_t used = 0;
  for (; *s != 0 && used + 5 < n; ++s) {
    const unsigned char ch = static_cast<unsigned char>(*s);
    if (ch < 0x20 || ch == 0x7f) {
      used += static_cast<size_t>(snprintf(out + used, n - used, "\\x%02x", ch));
    } else {
      out[used++] = *s;
    }
  }
  out[used] = 0;
  return out;
}

}  // namespace

bool Cli_ParseLong(const char* text, long lo, long hi, long* out) {
  if (text == nullptr || !StartsWithDigitOrSign(text)) return false;
  char* end = nullptr;
  errno = 0;
  const long v = strtol(text, &end, 10);
  if (end == text || *end != 0 || errno != 0 || v < lo || v > hi) return false;
  *out = v;
  return true;
}

bool Cli_ParseDouble(const char* text, double lo, double hi, double* out) {
  if (text == nullptr || !IsDecimal(text)) return false;
  char* end = nullptr;
  errno = 0;
  const double v = strtod(text, &end);
  if (end == text || *end != 0 || errno != 0 || !std::isfinite(v) || !(v >= lo && v <= hi)) {
    return false;
  }
  *out = v;
  return true;
}

bool Cli_ParseSize(const char* text, int lo, int hi, int* width, int* height) {
  if (text == nullptr) return false;
  const char* p = text;
  long w = 0, h = 0;
  if (!ParseDigits(p, &p, lo, hi, &w) || *p != 'x') return false;
  if (!ParseDigits(p + 1, &p, lo, hi, &h) || *p != 0) return false;
  *width = static_cast<int>(w);
  *height = static_cast<int>(h);
  return true;
}

CommandLine::CommandLine(const char* program, int argc, char** argv, const option* options)
    : program_(program), argc_(argc), argv_(argv), options_(options), first_operand_(argc) {
  // ':' first: a missing value is ':' rather than '?'. Then the rows that are short options.
  size_t n = 0;
  short_options_[n++] = ':';
  for (const option* o = options; o->name != nullptr; ++o) {
    if (o->flag != nullptr || o->val <= ' ' || o->val > '~' || n + 3 >= sizeof short_options_) {
      continue;
    }
    short_options_[n++] = static_cast<char>(o->val);
    if (o->has_arg != no_argument) short_options_[n++] = ':';
    if (o->has_arg == optional_argument) short_options_[n++] = ':';
  }
  short_options_[n] = 0;
  flag_[0] = 0;
  opterr = 0;  // our messages, not getopt's
  optind = 0;  // glibc: start afresh (another CommandLine may have run before)
}

int CommandLine::Next() {
  int index = -1;
  const int c = getopt_long(argc_, argv_, short_options_, options_, &index);
  value_ = optarg;
  if (c == -1) {
    first_operand_ = optind;
    return -1;
  }
  // The argument getopt_long just stepped over (an option's own word, for the messages).
  char word[128];
  Printable(optind > 0 && optind <= argc_ ? argv_[optind - 1] : "", word, sizeof word);
  const bool long_word = strncmp(word, "--", 2) == 0;
  if (c == '?') {
    if (optopt != 0 && long_word) {
      Fail("%.*s takes no value", static_cast<int>(strcspn(word, "=")), word);
    }
    if (optopt != 0) Fail("unknown option '-%c' (--help lists them)", optopt);
    if (long_word) {
      // getopt_long also says '?' for a prefix of more than one option: name them.
      const size_t n = strcspn(word + 2, "=");
      char matches[160] = "";
      int count = 0;
      for (const option* o = options_; o->name != nullptr; ++o) {
        if (n == 0 || strncmp(o->name, word + 2, n) != 0) continue;
        const size_t used = strlen(matches);
        snprintf(matches + used, sizeof matches - used, "%s--%s", count > 0 ? ", " : "", o->name);
        ++count;
      }
      if (count > 1) Fail("ambiguous option '%.*s' (%s)", static_cast<int>(n + 2), word, matches);
    }
    Fail("unknown option '%s' (--help lists them)", word);
  }
  if (c == ':') {
    if (long_word) Fail("%s needs a value", word);
    Fail("-%c needs a value", optopt);
  }
  if (index >= 0) {
    snprintf(flag_, sizeof flag_, "--%s", options_[index].name);
  } else {
    snprintf(flag_, sizeof flag_, "-%c", c);
  }
  return c;
}

long CommandLine::Long(long lo, long hi) const {
  long v = 0;
  if (!Cli_ParseLong(value_, lo, hi, &v)) FailValue("a whole number in %ld..%ld", lo, hi);
  return v;
}

double CommandLine::Double(double lo, double hi) const {
  double v = 0;
  if (!Cli_ParseDouble(value_, lo, hi, &v)) FailValue("a number in %g..%g", lo, hi);
  return v;
}

void CommandLine::Size(int lo, int hi, int* width, int* height) const {
  if (!Cli_ParseSize(value_, lo, hi, width, height)) {
    FailValue("WxH with %d..%d pixels each way", lo, hi);
  }
}

int CommandLine::Word(const char* const* words) const {
  int n = 0;
  for (; words[n] != nullptr; ++n) {
    if (value_ != nullptr && strcmp(value_, words[n]) == 0) return n;
  }
  char list[256];
  size_t used = 0;
  list[0] = 0;
  for (int i = 0; i < n && used < sizeof list; ++i) {
    const char* sep = i == 0 ? "" : i + 1 == n ? " or " : ", ";
    const int k = snprintf(list + used, sizeof list - used, "%s%s", sep, words[i]);
    if (k < 0) break;
    used += static_cast<size_t>(k);
  }
  FailValue("%s", list);
}

void CommandLine::Fail(const char* format, ...) const {
  va_list ap;
  va_start(ap, format);
  fprintf(stderr, "%s: ", program_);
  vfprintf(stderr, format, ap);
  fputc('\n', stderr);
  va_end(ap);
  exit(2);
}

void CommandLine::FailValue(const char* format, ...) const {
  va_list ap;
  va_start(ap, format);
  char value[128];
  fprintf(stderr, "%s: %s: '%s' is not ", program_, flag_,
          Printable(value_ != nullptr ? value_ : "", value, sizeof value));
  vfprintf(stderr, format, ap);
  fputc('\n', stderr);
  va_end(ap);
  exit(2);
}

}  // namespace shizuku
