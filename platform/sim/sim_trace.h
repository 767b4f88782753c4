// shizuku-sim --trace: one CSV row per step (and one for the start). The columns:
//
//   step,time_s,NAME_ul per container,falling_ul,droplets_ul,flows_ul,ground_ul,emitted_ul,
//   error_ul,key_particles,segments
//
// then, per container (CONTRACT.md's dotted names): with `waves` NAME.wave_x_mm (the
// surface's displacement from its resting level at the inner wall on the world +x side of the
// axis) and NAME.wave_rms_mm; with `vortex` NAME.vortex_omega_rad_s, NAME.vortex_core_cm and
// NAME.vortex_dip_mm; with `chemistry` NAME.ph (the pH of the container's mean mixture). A
// scene with none of them has only the first columns, as before they existed.
#pragma once

#include <cstdint>
#include <cstdio>

#include "platform/sim/report_world.h"
#include "shizuku/scene.h"
#include "shizuku/waves.h"
#include "shizuku/world.h"

namespace shizuku {

template <class R>
bool Trace_HasWaves(const World<R>& w, int i) {
  return (w.features() & kFeatureWaves) != 0 && w.surface(i) != nullptr;
}
template <class R>
bool Trace_HasVortex(const World<R>& w, int i) {
  return (w.features() & kFeatureVortex) != 0 && w.surface(i) != nullptr;
}

template <class R>
bool Trace_HasPh(const World<R>& w) {
  return (w.features() & kFeatureChemistry) != 0;
}

template <class R>
void Trace_WriteHeader(FILE* f, const World<R>& w) {
  fputs("step,time_s", f);
  for (int i = 0; i < w.container_count(); ++i) fprintf(f, ",%s_ul", w.container(i).name);
  fputs(",falling_ul,droplets_ul,flows_ul,ground_ul,emitted_ul,error_ul,key_particles,segments", f);
  for (int i = 0; i < w.container_count(); ++i) {
    const char* name = w.container(i).name;
    if (Trace_HasWaves(w, i)) fprintf(f, ",%s.wave_x_mm,%s.wave_rms_mm", name, name);
    if (Trace_HasVortex(w, i)) {
      fprintf(f, ",%s.vortex_omega_rad_s,%s.vortex_core_cm,%s.vortex_dip_mm", name, name, name);
    }
    if (Trace_HasPh(w)) fprintf(f, ",%s.ph", name);
  }
  fputc('\n', f);
}

template <class R>
void Trace_WriteRow(FILE* f, const World<R>& w) {
  const VolumeLedger l = w.Ledger();
  fprintf(f, "%lld,%.6f", static_cast<long long>(w.steps()),
          static_cast<double>(w.time_us()) / 1e6);
  for (int i = 0; i < w.container_count(); ++i) {
    fprintf(f, ",%lld", static_cast<long long>(w.container(i).volume_ul));
  }
  fprintf(f, ",%lld,%lld,%lld,%lld,%lld,%lld,%d,%d", static_cast<long long>(l.falling_ul),
          static_cast<long long>(l.droplets_ul), static_cast<long long>(l.flows_ul),
          static_cast<long long>(l.ground_ul), static_cast<long long>(l.emitted_ul),
          static_cast<long long>(l.error_ul), w.particles().count(), w.segments().count());
  for (int i = 0; i < w.container_count(); ++i) {
    const bool waves = Trace_HasWaves(w, i), vortex = Trace_HasVortex(w, i);
    if (waves || vortex) {
      const WaveFigures<R> s = WaveField_Figures(*w.surface(i));
      if (waves) {
        fprintf(f, ",%.4f,%.4f", ToDouble(s.at_x_wall) * kMmPerCm, ToDouble(s.rms) * kMmPerCm);
      }
      if (vortex) {
        fprintf(f, ",%.5f,%.5f,%.4f", ToDouble(s.omega), ToDouble(s.core),
                ToDouble(s.dip) * kMmPerCm);
      }
    }
    if (Trace_HasPh(w)) fprintf(f, ",%.4f", ToDouble(w.ContainerPh(i)));
  }
  fputc('\n', f);
}

}  // namespace shizuku
