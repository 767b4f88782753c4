// Reading a surface (waves.h): the displacement at a point and the figures of reports.
#include "shizuku/waves.h"

#include "waves_internal.h"

namespace shizuku {

using waves_detail::FloorInt;
using waves_detail::FromUnits;

template <class R>
R WaveField_HeightAt(const WaveField<R>& f, R x, R z) {
  if (f.wet_count == 0 || !(f.cell > R())) return R();
  const R half = FromInt<R>(f.n) * Lit<R>(0.5) - Lit<R>(0.5);
  const R hi = FromInt<R>(f.n - 1);
  const R fi = Clamp((x - f.centre.x) / f.cell + half, R(), hi);
  const R fj = Clamp((z - f.centre.z) / f.cell + half, R(), hi);
  const int i0 = FloorInt(fi) < f.n - 1 ? FloorInt(fi) : f.n - 2;
  const int j0 = FloorInt(fj) < f.n - 1 ? FloorInt(fj) : f.n - 2;
  const R ti = fi - FromInt<R>(i0), tj = fj - FromInt<R>(j0);
  const R one = FromInt<R>(1);
  R sum{}, weight{};
  for (int dj = 0; dj < 2; ++dj) {
    for (int di = 0; di < 2; ++di) {
      const int k = (j0 + dj) * f.n + i0 + di;
      if (!f.wet[k]) continue;
      const R wgt = (di ? ti : one - ti) * (dj ? tj : one - tj) + Lit<R>(1e-4);
      sum += FromUnits<R>(f.u[k]) * wgt;
      weight += wgt;
    }
  }
  if (weight > R()) return sum / weight;
  // Off the wet cells: the nearest wet cell's displacement.
  int best = -1;
  R best_d{};
  for (int j = 0; j < f.n; ++j) {
    for (int i = 0; i < f.n; ++i) {
      if (!f.wet[j * f.n + i]) continue;
      const R dx = FromInt<R>(i) - fi, dz = FromInt<R>(j) - fj;
      const R d = dx * dx + dz * dz;
      if (best < 0 || d < best_d) best = j * f.n + i, best_d = d;
    }
  }
  return best >= 0 ? FromUnits<R>(f.u[best]) : R();
}

template <class R>
WaveFigures<R> WaveField_Figures(const WaveField<R>& f) {
  WaveFigures<R> out{};
  out.omega = f.omega;
  out.core = f.omega != R() ? f.core : R();
  out.dip = f.dip;
  out.max = FromUnits<R>(f.max_abs);
  if (f.wet_count == 0) return out;
  const int n = f.n;
  double sum2 = 0;  // figures for reports: double is fine here (not the simulation)
  for (int k = 0; k < n * n; ++k) {
    if (!f.wet[k]) continue;
    const double wv = static_cast<double>(f.u[k] - (f.ref != nullptr ? f.ref[k] : 0));
    sum2 += wv * wv;
  }
  out.rms = Lit<R>(__builtin_sqrt(sum2 / f.wet_count) / static_cast<double>(1 << kWaveUnitShift));
  // At the inner wall on the +x side of the centre: the last wet cell of the two rows next
  // to the centre, extrapolated half a cell out to the wall with the wall's zero slope
  // (u = A + B (x - wall)^2 through the last two cells: u_wall = (9 u_last - u_before) / 8).
  const int j = n / 2;  // the rows j - 1 and j meet at the centre (n is even)
  int last = -1;
  for (int i = n / 2; i < n; ++i) {
    if (f.wet[j * n + i] && f.wet[(j - 1) * n + i]) {
      last = i;
    } else if (last >= 0) {
      break;
    }
  }
  if (last >= 0) {
    auto row = [&](int i) { return int64_t{f.u[j * n + i]} + f.u[(j - 1) * n + i]; };
    const int64_t at = last > n / 2 ? (9 * row(last) - row(last - 1)) / 8 : row(last);
    out.at_x_wall = FromUnits<R>(at / 2);
  }
  return out;
}

#define SHIZUKU_X(R)                                           \
  template R WaveField_HeightAt<R>(const WaveField<R>&, R, R); \
  template WaveFigures<R> WaveField_Figures<R>(const WaveField<R>&);
SHIZUKU_X(Fixed)
SHIZUKU_X(float)
SHIZUKU_X(double)
#undef SHIZUKU_X

}  // namespace shizuku
