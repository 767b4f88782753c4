// The programs' command lines: getopt_long (GNU long options: `--flag VALUE` or
// `--flag=VALUE`, options and operands in any order, unambiguous prefixes, `--` ends the
// options) and checked values. Every mistake is one line on standard error in one style,
//
//   PROGRAM: --flag: 'x' is not a whole number in 1..1000
//   PROGRAM: unknown option '--frobnicate' (--help lists them)
//   PROGRAM: --real needs a value
//
// and exit status 2. getopt's own messages are off (opterr = 0).
//
//   static const option kOptions[] = {{"seconds", required_argument, nullptr, kSeconds},
//                                     {"json", no_argument, nullptr, kJson},
//                                     {nullptr, 0, nullptr, 0}};
//   CommandLine cl("shizuku-sim", argc, argv, kOptions);
//   for (int c; (c = cl.Next()) != -1;) {
//     if (c == kSeconds) o.seconds = cl.Double(0, 86400);
//     ...
//   }
//   for (int i = 0; i < cl.operand_count(); ++i) ... cl.operand(i) ...
#pragma once

#include <getopt.h>

#include <cstddef>

namespace shizuku {

class CommandLine {
 public:
  /// `program` begins every message ("shizuku-sim", "shizuku-bench knobs"). `options` is
  /// getopt_long's table, ending with a zero row; a row whose `val` is a printable ASCII
  /// character is also that short option (`-h`). Options are read from argv[1] on; getopt_long
  /// may reorder argv (operands move to the end).
  CommandLine(const char* program, int argc, char** argv, const option* options);

  /// The `val` of the next option, or -1 when only operands are left. An unknown option, a
  /// missing value, or a value given to an option that takes none: one line, exit status 2.
  int Next();

  /// The option Next() returned as spelled in messages ("--seconds", "-h").
  const char* flag() const { return flag_; }
  /// Its value (null for an option without one).
  const char* value() const { return value_; }

  /// The operands (arguments that are not options), in order; read them after Next() gave -1.
  int operand_count() const { return argc_ - first_operand_; }
  const char* operand(int i) const { return argv_[first_operand_ + i]; }

  // The current option's value, checked; anything else is one line and exit status 2.
  /// A whole number in lo..hi ("'x' is not a whole number in lo..hi").
  long Long(long lo, long hi) const;
  /// A finite decimal number in lo..hi ("'x' is not a number in lo..hi").
  double Double(double lo, double hi) const;
  /// WxH, each in lo..hi ("'x' is not WxH with lo..hi pixels each way").
  void Size(int lo, int hi, int* width, int* height) const;
  /// The index of the value in `words` (ending with a null), else "'x' is not a, b or c".
  int Word(const char* const* words) const;

  /// "PROGRAM: " and the formatted message on one line of standard error; exit status 2.
  [[noreturn]] void Fail(const char* format, ...) const __attribute__((format(printf, 2, 3)));
  /// "PROGRAM: FLAG: 'VALUE' is not " and the formatted rest; exit status 2.
  [[noreturn]] void FailValue(const char* format, ...) const __attribute__((format(printf, 2, 3)));

 private:
  const char* program_;
  int argc_;
  char** argv_;
  const option* options_;
  char short_options_[64];
  char flag_[64];
  const char* value_ = nullptr;
  int first_operand_;
};

// The checks behind CommandLine's, without messages or exit: true and the value, or false.
/// All of `text` is a whole number (decimal, optional sign) in lo..hi.
bool Cli_ParseLong(const char* text, long lo, long hi, long* out);
/// All of `text` is a finite decimal number ([+-] digits [. digits] [e [+-] digits]; no
/// space, hex, nan or inf; not beyond a double's range) in lo..hi.
bool Cli_ParseDouble(const char* text, double lo, double hi, double* out);
/// All of `text` is WxH (decimal digits only), each in lo..hi.
bool Cli_ParseSize(const char* text, int lo, int hi, int* width, int* height);

}  // namespace shizuku
