#include "platform/common/scene_load.h"

#include <sys/stat.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

namespace shizuku {

bool Scene_LoadArg(const char* arg, SceneDesc* out, char* message, int message_size) {
  constexpr size_t kMaxBytes = size_t{1} << 20;  // scene files above 1 MiB are refused
  static char text[kMaxBytes + 1];               // one byte more tells a larger file
  struct stat st;
  SceneStatus status{};
  if (stat(arg, &st) != 0) {
    if (Scene_LoadBuiltin(arg, out, &status)) return true;
    snprintf(message, static_cast<size_t>(message_size),
             "%s: no such scene file or built-in scene (--list names the built-in ones)", arg);
    return false;
  }
  FILE* f = fopen(arg, "rb");
  if (f == nullptr) {
    snprintf(message, static_cast<size_t>(message_size), "%s: cannot open: %s", arg,
             strerror(errno));
    return false;
  }
  const size_t n = fread(text, 1, sizeof text, f);
  const bool too_big = n > kMaxBytes;
  const bool failed = ferror(f) != 0;
  fclose(f);
  if (failed || too_big || S_ISDIR(st.st_mode)) {
    snprintf(message, static_cast<size_t>(message_size), "%s: %s", arg,
             too_big ? "scene file larger than 1 MiB" : "cannot read the file");
    return false;
  }
  if (!Scene_Parse(text, n, arg, out, &status)) {
    snprintf(message, static_cast<size_t>(message_size), "%s", status.message);
    return false;
  }
  return true;
}

}  // namespace shizuku
