// The command queue and replay: what input asks of the world waits here for the next step,
// is written to the input log (--record) with the step before which it was applied, or, in a
// replay (--input), comes from a log instead and live commands are ignored.
#pragma once

#include <cstddef>
#include <cstdint>

#include "platform/input/input_log.h"

namespace shizuku {

constexpr int kMaxPendingCommands = 4096;

struct CommandQueue {
  bool replay;  ///< commands come from `reader`; live ones are ignored
  InputLogReader reader;
  InputLogWriter log;  ///< open with --record
  InputRecord pending[kMaxPendingCommands];
  int pending_count;
  uint64_t dropped;  ///< live commands lost to a full queue
};

/// --input: opens the log (checked whole before the run); notes a log of another scene.
bool CommandQueue_OpenReplay(CommandQueue* q, const char* path, const char* scene, char* error,
                             size_t n);
/// --record: creates the log; `info` is its second line (scene, scalar type, step rate).
bool CommandQueue_OpenRecord(CommandQueue* q, const char* path, const char* info, char* error,
                             size_t n);
/// A live command for the next step (dropped, and counted, when the queue is full).
void CommandQueue_Push(CommandQueue* q, const InputRecord& r);
/// What a toggle stands at once the commands already queued for the next step are applied,
/// `now` being its state before them: pressing a key twice before a step toggles back.
bool CommandQueue_Pending(const CommandQueue& q, InputKind kind, int index, bool now);

/// The commands to apply before step `step`, in order: a replay's records of that step, or
/// every queued live command (the queue is then empty). False when the log is bad (the
/// reason in q->reader.error). Each command handed out is logged with --record.
template <class F>
bool CommandQueue_Take(CommandQueue* q, int64_t step, F&& apply);

/// Ends the log with the step the run ended at (commands still queued never changed the
/// world), and closes both logs. False when the record could not be written.
bool CommandQueue_Close(CommandQueue* q, int64_t end_step);

// ---- implementation --------------------------------------------------------------------

void CommandQueue_Log(CommandQueue* q, const InputRecord& r);

template <class F>
bool CommandQueue_Take(CommandQueue* q, int64_t step, F&& apply) {
  InputRecord r;
  if (q->replay) {
    while (InputLogReader_Next(&q->reader, step, &r)) {
      r.step = step;
      CommandQueue_Log(q, r);
      apply(r);
    }
    return !q->reader.failed;
  }
  // An apply may push (nothing does today); only the commands queued before are taken.
  const int count = q->pending_count;
  for (int i = 0; i < count; ++i) {
    r = q->pending[i];
    r.step = step;
    CommandQueue_Log(q, r);
    apply(r);
  }
  q->pending_count = 0;
  return true;
}

}  // namespace shizuku
