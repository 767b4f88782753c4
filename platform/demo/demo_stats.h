// The demo's frame figures (on platform/common/stats.h): whole frames, a window frame's work
// without the swap, each step; the falling liquid's own cost (--compare-models); the frames
// whose falling liquid did not all fit the renderer's buffer; and the smoothed frame rate and
// medians the heads-up text shows.
#pragma once

#include <cstdint>

#include "platform/common/stats.h"

namespace shizuku {

/// Samples each set keeps exactly (8 bytes each; beyond, a uniform subset: stats.h).
constexpr int kDemoSamples = 65536;

struct DemoStats {
  SampleSet frames{kDemoSamples};    ///< ms: whole frames
  SampleSet work{kDemoSamples};      ///< ms, window: a frame's steps + mesh + draw, no swap
  SampleSet steps{kDemoSamples};     ///< us: one World::Step each
  int64_t falling_ns[3];             ///< this run's steps, falling geometry, its GPU pass
  int64_t frames_dropping;           ///< frames whose falling liquid did not all fit
  uint32_t most_dropped;             ///< the most segments or particles left out of one frame
  double fps_smooth;                 ///< window frames per second, smoothed
  double hud_frame_ms, hud_step_us;  ///< medians for the heads-up text, refreshed twice a second
  int64_t hud_refreshed_ns;
};

/// Forgets everything (a new run of --compare-models).
void DemoStats_Clear(DemoStats* s);
/// A whole window frame of `ns` nanoseconds; `counted`: into `frames` (the first frame,
/// with the start-up, is not).
void DemoStats_WindowFrame(DemoStats* s, int64_t ns, bool counted);
/// What the renderer left out of this frame (RenderStats::envelope_segments_dropped).
void DemoStats_Dropped(DemoStats* s, uint32_t dropped);
/// Refreshes the heads-up medians when half a second has passed since the last time.
void DemoStats_RefreshHud(DemoStats* s, int64_t now_ns);
/// The frame, work and step lines of the end-of-run report.
void DemoStats_Print(const DemoStats& s, bool headless);

}  // namespace shizuku
