#include "platform/demo/demo_commands.h"

#include <cstdio>
#include <cstring>

namespace shizuku {

bool CommandQueue_OpenReplay(CommandQueue* q, const char* path, const char* scene, char* error,
                             size_t n) {
  if (!InputLogReader_Open(&q->reader, path, error, n)) return false;
  q->replay = true;
  // The writer's note says which scene it recorded: replaying it on another is allowed (a log
  // of taps fits any scene with a tap) but is worth a word.
  char recorded[64] = "";
  if (sscanf(q->reader.info, "scene %63s", recorded) == 1 && strcmp(recorded, scene) != 0) {
    fprintf(stderr, "shizuku-demo: %s was recorded on scene '%s', replaying on '%s'\n", path,
            recorded, scene);
  }
  return true;
}

bool CommandQueue_OpenRecord(CommandQueue* q, const char* path, const char* info, char* error,
                             size_t n) {
  return InputLogWriter_Open(&q->log, path, info, error, n);
}

void CommandQueue_Push(CommandQueue* q, const InputRecord& r) {
  if (q->replay) return;  // a replay takes its commands from the log only
  if (q->pending_count >= kMaxPendingCommands) {
    ++q->dropped;
    return;
  }
  q->pending[q->pending_count++] = r;
}

bool CommandQueue_Pending(const CommandQueue& q, InputKind kind, int index, bool now) {
  for (int i = q.pending_count - 1; i >= 0; --i) {
    const InputRecord& r = q.pending[i];
    if (r.kind == kind && (kind != InputKind::kTap || r.index == index)) return r.on;
    if (r.kind == InputKind::kReset && kind == InputKind::kTap) return false;  // reset: closed
  }
  return now;
}

void CommandQueue_Log(CommandQueue* q, const InputRecord& r) {
  if (q->log.file != nullptr && r.kind != InputKind::kEnd) InputLogWriter_Write(&q->log, r);
}

bool CommandQueue_Close(CommandQueue* q, int64_t end_step) {
  bool ok = true;
  if (q->log.file != nullptr) {
    InputRecord end{};
    end.kind = InputKind::kEnd;
    end.step = end_step;
    InputLogWriter_Write(&q->log, end);
    ok = InputLogWriter_Close(&q->log);
  }
  if (q->replay) InputLogReader_Close(&q->reader);
  q->replay = false;
  return ok;
}

}  // namespace shizuku
