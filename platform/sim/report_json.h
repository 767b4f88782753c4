// The run report of CONTRACT.md ("The --json report"), as plain data, and its writers.
// Shared by shizuku-sim and shizuku-demo.
#pragma once

#include <cstdint>
#include <cstdio>

#include "shizuku/scene.h"

namespace shizuku {

struct ContainerReport {
  char name[kNameCapacity];
  int64_t volume_ul;
  double level_cm;          ///< resting level above the centre C (H)
  int64_t max_volume_ul;    ///< V_m at the present tilt
  double outflow_point[3];  ///< F, world cm
};

struct RunReport {
  char scene[kNameCapacity];
  const char* model;  ///< "key" | "conventional"
  const char* real;   ///< "fixed" | "float" | "double"
  int64_t steps;
  double seconds;
  int step_hz;
  int64_t emitted_ul, initial_ul, flows_ul, falling_ul, droplets_ul, ground_ul, error_ul;
  int container_count;
  ContainerReport containers[kMaxContainers];
  int peak_key_particles, peak_segments, peak_droplets;
  int64_t droplets_created;
  uint32_t particle_pool_full, segment_pool_full, droplet_pool_full;
  uint64_t memory_world_bytes;
  uint64_t state_hash;
  double step_us_median, step_us_p99;
  /// Envelope mesh volume / managed falling volume, over the steps with falling liquid.
  int64_t envelope_steps;
  double envelope_ratio_mean, envelope_ratio_min, envelope_ratio_max;
};

/// Writes the report as one JSON object followed by a newline.
void Report_WriteJson(FILE* out, const RunReport& r);
/// Writes a short human-readable summary.
void Report_WriteText(FILE* out, const RunReport& r);

}  // namespace shizuku
