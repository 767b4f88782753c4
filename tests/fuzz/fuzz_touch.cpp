// libFuzzer target: the evdev touch decoder and the gestures made of its frames. The input
// is a byte stream of `struct input_event` records, fed in pieces of any size as a device's
// reads give them; its first byte chooses the pieces, the axes and when a drop resyncs.
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "fuzz_common.h"
#include "platform/input/input_touch.h"

using namespace shizuku;

namespace {

struct Sink {
  TouchGesture gesture;
  uint64_t frames;
};

void OnFrame(void* user, const TouchFrame& f) {
  Sink* s = static_cast<Sink*>(user);
  ++s->frames;
  int active = 0;
  for (const TouchContact& c : f.slots) active += c.active ? 1 : 0;
  FUZZ_CHECK(f.active == active);
  TouchAction out[8];
  const int n = TouchGesture_Update(&s->gesture, f, out);
  FUZZ_CHECK(n >= 0 && n <= 3);
  for (int i = 0; i < n; ++i) {
    FUZZ_CHECK(std::isfinite(out[i].x) && out[i].x >= 0 && out[i].x <= 1);
    FUZZ_CHECK(std::isfinite(out[i].y) && out[i].y >= 0 && out[i].y <= 1);
    FUZZ_CHECK(std::isfinite(out[i].twist_deg) && std::fabs(out[i].twist_deg) <= 360);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1) return 0;
  const uint8_t mode = data[0];
  ++data, --size;
  // Axes: a usual panel, a device with negative ranges, or a broken one (empty ranges).
  static const TouchAxes kAxes[4] = {
      {0, 4095, 0, 4095}, {-32768, 32767, -100, 100}, {0, 0, 5, 5}, {100, 0, 0, 1}};
  static Sink sink;
  sink = Sink{};
  TouchGesture_Init(&sink.gesture, kAxes[mode & 3]);
  static TouchDecoder d;
  TouchDecoder_Init(&d);
  shizuku_fuzz::FeedInPieces(data, size, mode >> 2, [&](const uint8_t* p, size_t n) {
    TouchDecoder_Feed(&d, p, n, OnFrame, &sink);
    if (d.needs_resync && (mode & 0x80) != 0) {
      // The device's full state, as EVIOCGMTSLOTS would give it: here what the decoder had.
      int32_t ids[kTouchSlots], xs[kTouchSlots], ys[kTouchSlots];
      for (int i = 0; i < kTouchSlots; ++i) {
        ids[i] = d.pending[i].id, xs[i] = d.pending[i].x, ys[i] = d.pending[i].y;
      }
      TouchDecoder_Resync(&d, ids, xs, ys, static_cast<int>(n) - 3);
      OnFrame(&sink, d.frame);
    }
    FUZZ_CHECK(d.slot >= -1 && d.slot < kTouchSlots);
    FUZZ_CHECK(d.partial_bytes < sizeof(struct input_event));
  });
  FUZZ_CHECK(d.events == size / sizeof(struct input_event));
  FUZZ_CHECK(d.frames >= sink.frames || (mode & 0x80) != 0);
  return 0;
}
