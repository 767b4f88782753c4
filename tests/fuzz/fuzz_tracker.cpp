// libFuzzer target: the Polhemus tracker's record parser. The input is what the serial line
// gives (ASCII records, CR LF), fed in pieces of any size; its first byte chooses the
// station, the units and where the line is lost (an unplug). Also: one record on its own,
// the axes option's parser, and the calibrated mapping into the world.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <initializer_list>

#include "fuzz_common.h"
#include "platform/input/input_tracker.h"

using namespace shizuku;

namespace {

// A field is 7 characters: at most 7 digits, so |value| < 10^7 (inches: times 2.54).
constexpr double kMaxField = 1e7 * 2.54;

void CheckSample(const TrackerSample& s) {
  FUZZ_CHECK(s.station >= 1 && s.station <= 4);
  for (double v : s.pos_cm) FUZZ_CHECK(std::isfinite(v) && std::fabs(v) <= kMaxField);
  for (double v : {s.az, s.el, s.roll}) FUZZ_CHECK(std::isfinite(v) && std::fabs(v) <= kMaxField);
  TrackerCalibration c;
  c.axes[0] = 2, c.axes[1] = -3, c.axes[2] = -1;
  c.scale = 0.5;
  double pos[3], ang[3];
  Tracker_ToWorld(c, s, pos, ang);
  for (int k = 0; k < 3; ++k) FUZZ_CHECK(std::isfinite(pos[k]) && std::isfinite(ang[k]));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1) return 0;
  const uint8_t mode = data[0];
  ++data, --size;
  const int station = 1 + (mode & 3);
  const bool centimetres = (mode & 4) != 0;

  // The whole input as one line.
  if (size <= static_cast<size_t>(kTrackerLineMax)) {
    TrackerSample s{};
    const int k = Tracker_ParseRecord(reinterpret_cast<const char*>(data), static_cast<int>(size),
                                      centimetres, &s);
    FUZZ_CHECK(k >= -1 && k <= 1);
    if (k == 1) CheckSample(s);
    char text[64];
    const size_t n = size < sizeof text - 1 ? size : sizeof text - 1;
    memcpy(text, data, n);
    text[n] = 0;
    int axes[3] = {0, 0, 0};
    if (Tracker_ParseAxes(text, axes)) {
      int seen = 0;
      for (int a : axes) {
        FUZZ_CHECK(a != 0 && std::abs(a) <= 3);
        seen |= 1 << (std::abs(a) - 1);
      }
      FUZZ_CHECK(seen == 7);
    }
  }

  // The stream, with the line lost once part way (when the mode asks for it).
  static TrackerParser p;
  TrackerParser_Init(&p, station, centimetres);
  const size_t drop_at = (mode & 0x80) != 0 ? size / 2 : size + 1;
  size_t at = 0;
  uint64_t lines = 0;
  shizuku_fuzz::FeedInPieces(data, size, mode >> 3, [&](const uint8_t* b, size_t n) {
    const uint64_t before = p.records;
    TrackerParser_Feed(&p, b, n);
    for (size_t i = 0; i < n; ++i) lines += b[i] == '\n' ? 1 : 0;
    if (p.records != before) {
      FUZZ_CHECK(p.last.station == station);
      CheckSample(p.last);
    }
    FUZZ_CHECK(p.length >= 0 && p.length < kTrackerLineMax);
    if (at <= drop_at && drop_at < at + n) TrackerParser_Drop(&p);
    at += n;
  });
  // Every line is counted once at most (blank lines are not counted); a too-long line is
  // counted when it overflows, so a drop can add one more.
  FUZZ_CHECK(p.records + p.other_station + p.garbage + p.partial <= lines + 2);
  return 0;
}
