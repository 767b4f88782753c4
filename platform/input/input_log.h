// Input logs: every command that input gave the world, with the step before which it was
// applied, as one text line each. `--record FILE` writes them while a person plays;
// `--input FILE` replays them into a fresh world, which then goes through exactly the same
// states (the same StateHash at the end): every command carries exact decimal numbers
// (cm and degrees to 10^-6, like the scene files), and the live run applies the same
// quantised values that it records.
//
//   # shizuku input log 1                      first line
//   # scene lab real fixed step_hz 60          informative
//   120 pose 0 10.500000 22.000000 0.000000 15.000000 0.000000 0.000000
//   130 tap 0 open
//   200 reset
//   210 splash off
//   220 model conventional
//   240 rod 0 2.000000 8.800000 0.000000 0.000000 0.000000 0.000000
//   900 end
//
// `pose I X Y Z THETA PHI PSI`: container I (0-based, scene order) takes that pose (cm,
// degrees; CONTRACT.md's angles) through World::SetContainerPose. `tap I open|closed`:
// World::SetSourceOpen. `rod I X Y Z THETA PHI PSI`: rod I (0-based, the scene's `[rod]`
// order) takes that pose through World::SetRodPose (logs from before rods have no such line
// and replay as they did). `reset`: the world is rebuilt from the scene. `splash on|off`: the
// scene's splash feature for the next reset. `model key|conventional`: the world is rebuilt
// with that model. `end`: the run's last step count. Steps count
// from the program's start and keep counting across resets. Lines are in step order.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdio>

namespace shizuku {

/// kRodPose came last, after the others: their values are unchanged.
enum class InputKind : uint8_t { kPose, kTap, kReset, kSplash, kModel, kEnd, kRodPose };

struct InputRecord {
  int64_t step;  ///< applied before this step (counted from the program's start)
  InputKind kind;
  int index;          ///< container (kPose), rod (kRodPose) or source (kTap)
  int64_t pos_e6[3];  ///< kPose, kRodPose: cm x 10^6
  int64_t deg_e6[3];  ///< kPose, kRodPose: theta, phi, psi in degrees x 10^6
  bool on;            ///< kTap: open; kSplash: on; kModel: conventional (else key)
};

/// One line, without the newline. False if it does not fit.
bool InputLog_Format(const InputRecord& r, char* line, size_t n);
/// Parses one line (no newline). 1: a record; 0: a blank or comment line; -1: an error
/// (reason in `error`).
int InputLog_Parse(const char* line, InputRecord* out, char* error, size_t n);

/// A decimal number as value x 10^6 ("-12.5" -> -12500000, "1e-7" -> 0), rounded half away
/// from zero: the scene reader's Decimal_Parse (shizuku/decimal.h). The caller checks ranges.
bool InputLog_ParseE6(const char* text, int64_t* e6);
/// Formats an e6 number as "-12.500000".
void InputLog_FormatE6(int64_t e6, char* out, size_t n);

struct InputLogWriter {
  FILE* file;
  uint64_t records;
};
/// Creates the log, writes the header lines; `info` is the second, informative line.
bool InputLogWriter_Open(InputLogWriter* w, const char* path, const char* info, char* error,
                         size_t n);
void InputLogWriter_Write(InputLogWriter* w, const InputRecord& r);
/// Flushes and closes; false if anything could not be written.
bool InputLogWriter_Close(InputLogWriter* w);

/// The largest step a log may name: a day at the highest step rate (240 Hz).
constexpr int64_t kInputLogMaxStep = int64_t{86400} * 240;
/// Poses are limited as a scene's numbers are: positions within this many cm of the origin,
/// angles within kInputLogMaxDegrees. Input (Control) keeps what it sends inside them.
constexpr double kInputLogMaxCm = 10000;
constexpr double kInputLogMaxDegrees = 3600;
/// The most a log may hold when it comes through a pipe (spooled to a temporary file).
constexpr long kInputLogMaxSpoolBytes = 1L << 30;

struct InputLogReader {
  FILE* file;
  int line;             ///< line number of the last line read
  char info[160];       ///< the writer's second comment line (scene, type, rate), or empty
  InputRecord pending;  ///< the next record, read ahead
  bool has_pending;
  bool failed;       ///< a bad line was found (message in `error`)
  int64_t end_step;  ///< the `end` record's step; -1 if the log has none
  char path[256];
  char error[512];
};
/// Opens a log and finds its `end` step. False, with a one-line message, on any bad line,
/// a record after `end`, a read error, or a file that does not start with
/// `# shizuku input log 1`. A pipe or
/// other stream that cannot be read twice is spooled to a temporary file first.
bool InputLogReader_Open(InputLogReader* r, const char* path, char* error, size_t n);
/// The next record to apply before `step`: true and fills `out` while there is one whose
/// step is `step`. Records of earlier steps than `step` are an error (out of order).
bool InputLogReader_Next(InputLogReader* r, int64_t step, InputRecord* out);
void InputLogReader_Close(InputLogReader* r);

}  // namespace shizuku
