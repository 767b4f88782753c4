// Loading a scene named on a command line: a file path, or the name of a built-in scene.
#pragma once

#include "shizuku/scene.h"

namespace shizuku {

/// Fills `out` from the file at `arg` if such a file exists, else from the built-in scene of
/// that name. On failure writes a one-line message (no newline) into `message`.
bool Scene_LoadArg(const char* arg, SceneDesc* out, char* message, int message_size);

}  // namespace shizuku
