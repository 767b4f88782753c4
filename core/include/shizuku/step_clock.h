// Fixed steps for frames of any length (MODEL.md §2): a platform frame is covered by whole
// simulation steps, at most `max_steps_per_frame` of them, and what is left over is carried
// to the next frame. A frame hitch (a 0.5 s stall) therefore costs at most the cap in steps,
// and the time beyond the cap is dropped (counted), never simulated in one huge step.
#pragma once

#include <cstdint>

namespace shizuku {

class StepClock {
 public:
  constexpr StepClock(int step_hz, int max_steps_per_frame)
      : step_hz_(step_hz > 0 ? step_hz : 60),
        max_steps_(max_steps_per_frame > 0 ? max_steps_per_frame : 1) {}

  /// Steps to run for a frame of `frame_us` microseconds (negative counts as 0).
  int StepsFor(int64_t frame_us) {
    if (frame_us > 0) carry_ += frame_us * step_hz_;  // in µs x step_hz: exact
    int64_t steps = carry_ / 1000000;
    carry_ -= steps * 1000000;
    if (steps > max_steps_) {
      dropped_steps_ += steps - max_steps_;
      steps = max_steps_;
    }
    return static_cast<int>(steps);
  }
  /// Steps that were not simulated because a frame asked for more than the cap.
  int64_t dropped_steps() const { return dropped_steps_; }

 private:
  int64_t step_hz_;
  int64_t max_steps_;
  int64_t carry_ = 0;  ///< frame time not yet covered by a step, µs x step_hz
  int64_t dropped_steps_ = 0;
};

}  // namespace shizuku
