#include "platform/demo/demo_stats.h"

#include <cstdio>

namespace shizuku {

void DemoStats_Clear(DemoStats* s) {
  s->frames.Clear();
  s->work.Clear();
  s->steps.Clear();
  s->falling_ns[0] = s->falling_ns[1] = s->falling_ns[2] = 0;
  s->frames_dropping = 0;
  s->most_dropped = 0;
  s->fps_smooth = 0;
  s->hud_frame_ms = s->hud_step_us = 0;
  s->hud_refreshed_ns = 0;
}

void DemoStats_WindowFrame(DemoStats* s, int64_t ns, bool counted) {
  if (counted) s->frames.Add(static_cast<double>(ns) / 1e6);
  const double ft = static_cast<double>(ns) / 1e9;
  if (ft > 0) s->fps_smooth = s->fps_smooth == 0 ? 1 / ft : 0.95 * s->fps_smooth + 0.05 / ft;
}

void DemoStats_Dropped(DemoStats* s, uint32_t dropped) {
  if (dropped == 0) return;
  ++s->frames_dropping;
  if (dropped > s->most_dropped) s->most_dropped = dropped;
}

void DemoStats_RefreshHud(DemoStats* s, int64_t now_ns) {
  // A quantile sorts the samples kept: not every frame.
  if (s->hud_refreshed_ns != 0 && now_ns - s->hud_refreshed_ns < 500000000) return;
  s->hud_refreshed_ns = now_ns;
  s->hud_frame_ms = s->frames.median();
  s->hud_step_us = s->steps.median();
}

void DemoStats_Print(const DemoStats& s, bool headless) {
  const double mean = s.frames.mean();
  printf("frames %lld  frame ms median %.2f p99 %.2f  fps %.1f  (%s)\n",
         static_cast<long long>(s.frames.count()), s.frames.median(), s.frames.p99(),
         mean > 0 ? 1000.0 / mean : 0.0,
         headless ? "steps + envelope mesh + draw + glFinish; no readback, no PNG"
                  : "whole frames: input, steps, mesh, draw, swap");
  if (!headless) {
    printf("work ms median %.2f p99 %.2f  (steps + mesh + draw, without swap)\n", s.work.median(),
           s.work.p99());
  }
  printf("step us median %.1f p99 %.1f  (%lld steps)\n", s.steps.median(), s.steps.p99(),
         static_cast<long long>(s.steps.count()));
}

}  // namespace shizuku
