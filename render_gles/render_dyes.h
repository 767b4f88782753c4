// The colour of a dye mixture (dyes.h) by Beer–Lambert: absorbances add by concentration, so
// the 1-cm transmittance is prod over dyes of T_d^(c_d), c_d = amount_d / volume. Blue and
// yellow make green, not grey. For drawing and reports (shizuku-sim includes it too):
// header only, no GL, outside the simulation's state.
#pragma once

#include <cmath>
#include <cstdint>

#include "shizuku/dyes.h"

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

}  // namespace shizuku
