// The colour of a place's liquid by Beer–Lambert: absorbances add by concentration, so the
// 1-cm transmittance of a mixture is the product of each colourant's. Two kinds of colourant:
//  - dyes (dyes.h, `color`): T = prod over dyes of T_d^(c_d), c_d = amount_d / volume; blue
//    and yellow make green, not grey;
//  - indicators (chemistry.h, `chemistry`): each a weak acid whose acid and base forms have
//    their own colour at 0.1 mM, mixed by the fraction ionised at the place's pH.
// For drawing and reports (shizuku-sim and shizuku-bench include it too): header only, no GL,
// outside the simulation's state. One place computes each colour; nothing else may.
//
// Absorbances here are natural, A = -ln T per cm (the dye textures' unit); the decadic
// absorbance -log10 T is A / ln 10, and the two give the same transmittance
// (10^-(A10 dyes + A10 indicators) = e^-(A dyes + A indicators)).
#pragma once

#include <cmath>
#include <cstdint>

#include "shizuku/chemistry.h"
#include "shizuku/dye_field.h"
#include "shizuku/dyes.h"
#include "shizuku/real.h"
#include "shizuku/world.h"

namespace shizuku {

/// One channel (0 r, 1 g, 2 b) of a 1-cm transmittance, kept in [1e-6, 1] (a colour of 0
/// would absorb without limit).
inline double Tint_Channel(const Rgba& c, int channel) {
  const int64_t e6 = channel == 0 ? c.r.e6 : channel == 1 ? c.g.e6 : c.b.e6;
  const double t = static_cast<double>(e6) * 1e-6;
  return t < 1e-6 ? 1e-6 : t > 1.0 ? 1.0 : t;
}

/// A dye's 1-cm transmittance of one channel (Tint_Channel of its colour).
inline double Dye_Channel(const DyeState& dyes, int d, int channel) {
  return Tint_Channel(dyes.color[d], channel);
}

/// Adds the dyes' 1-cm absorbance (-ln T per channel, 1/cm) of a place holding `volume_ul`
/// with these dye amounts (µL of each dye's liquid) to `a`; nothing when it holds nothing.
template <class Amount>
void Dyes_AddAbsorbance(const DyeState& dyes, const Amount* amounts, int64_t volume_ul,
                        double a[3]) {
  if (volume_ul <= 0) return;
  for (int ch = 0; ch < 3; ++ch) {
    for (int d = 0; d < dyes.count; ++d) {
      const double c = static_cast<double>(amounts[d]) / static_cast<double>(volume_ul);
      a[ch] -= c * std::log(Dye_Channel(dyes, d, ch));
    }
  }
}

/// The 1-cm transmittance of absorbances `a` (-ln T, 1/cm): e^-a per channel.
inline void Absorbance_Transmittance(const double a[3], double out_rgb[3]) {
  for (int ch = 0; ch < 3; ++ch) out_rgb[ch] = std::exp(-a[ch]);
}

/// The 1-cm transmittance of a place holding `volume_ul` with these dye amounts; clear
/// (1 1 1) when it holds nothing.
template <class Amount>
void Dyes_Transmittance(const DyeState& dyes, const Amount* amounts, int64_t volume_ul,
                        double out_rgb[3]) {
  double a[3] = {0, 0, 0};
  Dyes_AddAbsorbance(dyes, amounts, volume_ul, a);
  Absorbance_Transmittance(a, out_rgb);
}

/// A dye's 1-cm absorbance of one channel, -ln T (1/cm): at most -ln 1e-6 = 13.8.
inline double Dye_Absorbance(const DyeState& dyes, int d, int channel) {
  return -std::log(Dye_Channel(dyes, d, channel));
}

/// The molar concentration an indicator's two colours are given at (chemistry.h: 0.1 mM).
constexpr double kIndicatorReferenceMolar = 1e-4;

/// The fraction of an indicator in its base (ionised) form In- at this pH:
/// 1 / (1 + 10^(pKa - pH)); one half at pH = pKa.
inline double Indicator_BaseFraction(const SpeciesDesc& species, double ph) {
  const double pka = static_cast<double>(species.pka.e6) * 1e-6;
  return 1.0 / (1.0 + std::pow(10.0, pka - ph));
}

/// Adds the indicators' 1-cm absorbance (-ln T per channel, 1/cm) of a place holding
/// `volume_ul` µL with `pmol[j]` of each of `count` species, at this pH, to `a`. Each
/// indicator j at c = pmol / (1e6 µL) mol/L absorbs c / 0.1 mM times the mixture of its
/// forms' absorbances at 0.1 mM by the base fraction alpha:
///   A_j = (c / 1e-4) (alpha (-ln T_base) + (1 - alpha) (-ln T_acid));
/// species of other kinds absorb nothing. Nothing when the place holds nothing.
inline void Indicators_AddAbsorbance(const SpeciesDesc* species, int count, const int64_t* pmol,
                                     int64_t volume_ul, double ph, double a[3]) {
  if (volume_ul <= 0 || pmol == nullptr) return;
  for (int j = 0; j < count; ++j) {
    const SpeciesDesc& s = species[j];
    if (s.kind != SpeciesKind::kIndicator || pmol[j] <= 0) continue;
    const double molar = static_cast<double>(pmol[j]) / (1e6 * static_cast<double>(volume_ul));
    const double relative = molar / kIndicatorReferenceMolar;
    const double alpha = Indicator_BaseFraction(s, ph);
    for (int ch = 0; ch < 3; ++ch) {
      const double base = -std::log(Tint_Channel(s.color_base, ch));
      const double acid = -std::log(Tint_Channel(s.color_acid, ch));
      a[ch] += relative * (alpha * base + (1.0 - alpha) * acid);
    }
  }
}

/// The places of a world whose liquid has a colour of its own.
enum class WorldPlace : uint8_t { kContainer, kParticle, kDroplet, kGrain };

/// Where a world keeps one place's colourants: its volume, its dye amounts (null without
/// dyes), its solute amounts (null without solutes) and its pH (7 without).
struct PlaceColourants {
  int64_t volume_ul;
  const int64_t* dyes64;  ///< a container's dye amounts, µL of each dye's liquid
  const int32_t* dyes32;  ///< a falling particle's, droplet's or grain's
  const int64_t* pmol;    ///< its solutes, pmol
  double ph;
};

/// Row `i` of `count` values a place in `rows`, or null when there are none.
template <class T>
const T* Place_Row(const T* rows, size_t i, size_t count) {
  return rows != nullptr ? rows + i * count : nullptr;
}

/// Place `index` of `w` (a container's index, or a pool slot).
template <class R>
PlaceColourants World_PlaceColourants(const World<R>& w, WorldPlace place, int index) {
  PlaceColourants p{0, nullptr, nullptr, nullptr, 7.0};
  const DyeState* y = w.dyes();
  const SoluteState<R>* s = w.solutes();
  const size_t dk = y != nullptr ? static_cast<size_t>(y->count) : 0;
  const size_t sk = s != nullptr ? static_cast<size_t>(s->count) : 0;
  const size_t i = static_cast<size_t>(index);
  const uint16_t slot = static_cast<uint16_t>(index);
  const R* ph = nullptr;
  switch (place) {
    case WorldPlace::kContainer:
      p.volume_ul = w.container(index).volume_ul;
      if (y != nullptr) p.dyes64 = Place_Row(y->container, i, dk);
      if (s != nullptr) p.pmol = Place_Row(s->container, i, sk), ph = s->container_ph;
      break;
    case WorldPlace::kParticle:
      p.volume_ul = w.particles().At(slot).volume_ul;
      if (y != nullptr) p.dyes32 = Place_Row(y->particle, i, dk);
      if (s != nullptr) p.pmol = Place_Row(s->particle, i, sk), ph = s->particle_ph;
      break;
    case WorldPlace::kDroplet:
      p.volume_ul = w.droplets().At(slot).volume_ul;
      if (y != nullptr) p.dyes32 = Place_Row(y->droplet, i, dk);
      if (s != nullptr) p.pmol = Place_Row(s->droplet, i, sk), ph = s->droplet_ph;
      break;
    case WorldPlace::kGrain:
      p.volume_ul = w.grains().At(slot).volume_ul;
      if (y != nullptr) p.dyes32 = Place_Row(y->grain, i, dk);
      if (s != nullptr) p.pmol = Place_Row(s->grain, i, sk), ph = s->grain_ph;
      break;
  }
  if (ph != nullptr && p.pmol != nullptr) p.ph = ToDouble(ph[i]);
  return p;
}

/// The indicators' 1-cm absorbance (-ln T, 1/cm) of one place of `w` (0 0 0 without
/// solutes): what a container drawn from its dye grid adds to the grid's, uniformly.
template <class R>
void World_IndicatorAbsorbance(const World<R>& w, WorldPlace place, int index, double a[3]) {
  a[0] = a[1] = a[2] = 0;
  const SoluteState<R>* s = w.solutes();
  if (s == nullptr) return;
  const PlaceColourants p = World_PlaceColourants(w, place, index);
  Indicators_AddAbsorbance(s->species, s->count, p.pmol, p.volume_ul, p.ph, a);
}

/// The 1-cm absorbance (-ln T, 1/cm) of one place of `w` (a container, or a falling
/// particle, droplet or grain by its slot): its dyes' and its indicators' (at its own pH)
/// added to a[3].
template <class R>
void World_AddPlaceAbsorbance(const World<R>& w, WorldPlace place, int index, double a[3]) {
  const PlaceColourants p = World_PlaceColourants(w, place, index);
  if (const DyeState* y = w.dyes()) {
    if (p.dyes64 != nullptr) Dyes_AddAbsorbance(*y, p.dyes64, p.volume_ul, a);
    if (p.dyes32 != nullptr) Dyes_AddAbsorbance(*y, p.dyes32, p.volume_ul, a);
  }
  if (const SoluteState<R>* s = w.solutes()) {
    Indicators_AddAbsorbance(s->species, s->count, p.pmol, p.volume_ul, p.ph, a);
  }
}

/// The 1-cm transmittance of one place of `w`: clear when it holds nothing or the world has
/// neither dyes nor indicators.
template <class R>
void World_PlaceTransmittance(const World<R>& w, WorldPlace place, int index, double out_rgb[3]) {
  double a[3] = {0, 0, 0};
  World_AddPlaceAbsorbance(w, place, index, a);
  Absorbance_Transmittance(a, out_rgb);
}

/// The 1-cm transmittance of what was spilled on the ground (the puddle): its dye amounts and
/// its indicators at the ground's pH, which the core keeps (SoluteState::ground_ph).
template <class R>
void World_GroundTransmittance(const World<R>& w, double out_rgb[3]) {
  double a[3] = {0, 0, 0};
  const int64_t volume = w.ground_ul();
  if (const DyeState* y = w.dyes()) Dyes_AddAbsorbance(*y, y->ground, volume, a);
  if (const SoluteState<R>* s = w.solutes()) {
    Indicators_AddAbsorbance(s->species, s->count, s->ground, volume, ToDouble(s->ground_ph), a);
  }
  Absorbance_Transmittance(a, out_rgb);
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
