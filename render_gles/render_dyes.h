// The colour of a dye mixture (dyes.h) by Beer–Lambert: absorbances add by concentration, so
// the 1-cm transmittance is prod over dyes of T_d^(c_d), c_d = amount_d / volume. Blue and
// yellow make green, not grey. For drawing and reports (shizuku-sim includes it too):
// header only, no GL, outside the simulation's state.
#pragma once

#include <cmath>
#include <cstdint>

#include "shizuku/dye_field.h"
#include "shizuku/dyes.h"
#include "shizuku/real.h"

namespace shizuku {

/// A dye's 1-cm transmittance of one channel (0 r, 1 g, 2 b), kept above 1e-6 (a colour
/// of 0 would absorb without limit).
inline double Dye_Channel(const DyeState& dyes, int d, int channel) {
  const Rgba& c = dyes.color[d];
  const int64_t e6 = channel == 0 ? c.r.e6 : channel == 1 ? c.g.e6 : c.b.e6;
  const double t = static_cast<double>(e6) * 1e-6;
  return t < 1e-6 ? 1e-6 : t > 1.0 ? 1.0 : t;
}

/// The 1-cm transmittance of a place holding `volume_ul` with these dye amounts; clear
/// (1 1 1) when it holds nothing.
template <class Amount>
void Dyes_Transmittance(const DyeState& dyes, const Amount* amounts, int64_t volume_ul,
                        double out_rgb[3]) {
  for (int ch = 0; ch < 3; ++ch) {
    double absorbance = 0;  // -ln T through 1 cm
    if (volume_ul > 0) {
      for (int d = 0; d < dyes.count; ++d) {
        const double c = static_cast<double>(amounts[d]) / static_cast<double>(volume_ul);
        absorbance -= c * std::log(Dye_Channel(dyes, d, ch));
      }
    }
    out_rgb[ch] = std::exp(-absorbance);
  }
}

/// A dye's 1-cm absorbance of one channel, -ln T (1/cm): at most -ln 1e-6 = 13.8.
inline double Dye_Absorbance(const DyeState& dyes, int d, int channel) {
  return -std::log(Dye_Channel(dyes, d, channel));
}

/// A dye grid's 1-cm absorbances for drawing (docs/rendering.md, "Dye textures"): for each
/// of the n x n columns and `layers` layers, A = sum_d c_d (-ln T_d) per channel, 1/cm, from
/// the concentrations c[((layer * n*n) + j * n + i) * count + d] (DyeField's layout, any
/// scalar type ToDouble takes). A dry column (wet[j * n + i] == 0) copies the nearest wet
/// column (Euclidean in cells, the first found on a tie), so that texture filtering at the
/// liquid's edge does not blend in clear water; with no wet column at all every cell is clear.
/// Writes n*n*layers*3 floats: out[((layer * n*n) + j * n + i) * 3 + channel].
template <class C>
void Dyes_GridAbsorbance(const DyeState& dyes, const C* c, const uint8_t* wet, int n, int layers,
                         float* out) {
  double per_dye[kMaxDyes][3];
  for (int d = 0; d < dyes.count; ++d) {
    for (int ch = 0; ch < 3; ++ch) per_dye[d][ch] = Dye_Absorbance(dyes, d, ch);
  }
  const int cells = n * n;
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      // The column whose concentrations this one shows: itself, or the nearest wet one.
      int src = j * n + i;
      if (wet[src] == 0) {
        src = -1;
        int best = 0;
        for (int k = 0; k < cells; ++k) {
          if (wet[k] == 0) continue;
          const int di = k % n - i, dj = k / n - j, dist = di * di + dj * dj;
          if (src < 0 || dist < best) src = k, best = dist;
        }
      }
      for (int layer = 0; layer < layers; ++layer) {
        float* o = out + (static_cast<size_t>(layer) * cells + j * n + i) * 3;
        for (int ch = 0; ch < 3; ++ch) {
          double a = 0;
          if (src >= 0) {
            const C* cell = c + (static_cast<size_t>(layer) * cells + src) * dyes.count;
            for (int d = 0; d < dyes.count; ++d) a += ToDouble(cell[d]) * per_dye[d][ch];
          }
          o[ch] = static_cast<float>(a > 0 ? a : 0);
        }
      }
    }
  }
}

/// Where dye d is in a container's grid (dye_field.h), horizontally: its amount (µL, the
/// concentrations times the columns' volumes, layers averaged), its centroid (cm, container
/// frame, from the axis) and its variance about it (cm^2, x and z together: a point release
/// spreading by diffusion D has 4 D t more after t). For reports, benches and tests.
struct DyeMoments {
  double amount, x, z, variance;
};
template <class R>
DyeMoments Dyes_GridMoments(const DyeField<R>& f, int64_t volume_ul, int d) {
  double m = 0, mx = 0, mz = 0, m2 = 0;
  const int cells = f.n * f.n;
  // A grid that has slept since the start has no shares yet: its wet columns alike.
  double shares = 0;
  int wet = 0;
  for (int col = 0; col < cells; ++col) shares += ToDouble(f.share[col]), wet += f.wet[col] != 0;
  for (int col = 0; col < cells; ++col) {
    const double share =
        shares > 0 ? ToDouble(f.share[col]) : (f.wet[col] != 0 ? 1.0 / (wet > 0 ? wet : 1) : 0);
    if (!(share > 0)) continue;
    double c = 0;
    for (int l = 0; l < f.layers; ++l) {
      c += ToDouble(f.c[(static_cast<size_t>(l) * cells + col) * f.count + d]) / f.layers;
    }
    const double a = c * share * static_cast<double>(volume_ul);
    const double x = (col % f.n + 0.5 - f.n / 2.0) * ToDouble(f.cell_x);
    const double z = (col / f.n + 0.5 - f.n / 2.0) * ToDouble(f.cell_z);
    m += a, mx += a * x, mz += a * z, m2 += a * (x * x + z * z);
  }
  DyeMoments r{m, 0, 0, 0};
  if (m > 0) {
    r.x = mx / m, r.z = mz / m;
    r.variance = m2 / m - r.x * r.x - r.z * r.z;
  }
  return r;
}

}  // namespace shizuku
