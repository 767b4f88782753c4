// libFuzzer target: the scene reader (Scene_Parse). Any text either parses or gives one
// error line with a known code; a parsed scene is within the reader's documented limits.
#include <cstddef>
#include <cstdint>

#include "fuzz_common.h"
#include "shizuku/scene.h"

using namespace shizuku;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static SceneDesc desc;  // about 30 KiB: not on the stack
  SceneStatus status{};
  const bool ok =
      Scene_Parse(reinterpret_cast<const char*>(data), size, "fuzz.scene", &desc, &status);
  if (!ok) {
    FUZZ_CHECK(status.code != SceneError::kOk);
    FUZZ_CHECK(shizuku_fuzz::IsOneLine(status.message, sizeof status.message));
    FUZZ_CHECK(memchr(status.key, 0, sizeof status.key) != nullptr);
    FUZZ_CHECK(SceneError_Text(status.code) != nullptr);
    return 0;
  }
  FUZZ_CHECK(desc.step_hz >= 30 && desc.step_hz <= 240);
  FUZZ_CHECK(desc.container_count >= 0 && desc.container_count <= kMaxContainers);
  FUZZ_CHECK(desc.source_count >= 0 && desc.source_count <= kMaxSources);
  FUZZ_CHECK(desc.track_key_count >= 0 && desc.track_key_count <= kMaxTrackKeys);
  FUZZ_CHECK(memchr(desc.name, 0, sizeof desc.name) != nullptr);
  for (int i = 0; i < desc.container_count; ++i) {
    const ContainerDesc& c = desc.containers[i];
    FUZZ_CHECK(memchr(c.name, 0, sizeof c.name) != nullptr && c.name[0] != 0);
    FUZZ_CHECK(c.volume_ul >= 0);
    FUZZ_CHECK(c.track_count >= 0 && c.track_first >= 0 &&
               c.track_first + c.track_count <= desc.track_key_count);
    for (int k = 1; k < c.track_count; ++k) {
      FUZZ_CHECK(desc.track_keys[c.track_first + k].t.e6 >
                 desc.track_keys[c.track_first + k - 1].t.e6);
    }
    if (c.shape == Shape::kProfile) {
      FUZZ_CHECK(c.profile_count >= 2 && c.profile_count <= kMaxProfilePoints);
    }
  }
  for (int i = 0; i < desc.source_count; ++i) {
    const SourceDesc& s = desc.sources[i];
    FUZZ_CHECK(memchr(s.name, 0, sizeof s.name) != nullptr && s.name[0] != 0);
    FUZZ_CHECK(s.open_count >= 0 && s.open_count <= kMaxOpenIntervals);
    FUZZ_CHECK(s.rate.e6 >= 0);
  }
  return 0;
}
