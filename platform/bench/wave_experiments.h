// Experiments on the surface waves and the vortex with closed-form answers (waves.h): the
// sloshing frequency of a cylinder and of a box against the first mode of linear theory, a
// ripple's speed in a shallow tray against sqrt(g d), and a stirred vortex's dip against the
// Rankine combined vortex. Shared by tests/test_waves.cpp and `shizuku-bench waves`.
#pragma once

#include <cstdint>

#include "shizuku/world.h"

namespace shizuku {
namespace waves_lab {

/// The knobs of one run.
struct WaveKnobs {
  int grid = kWaveGridDefault;  ///< cells per side
  int step_hz = 60;
  double courant = 0.6;  ///< ModelParams::wave_courant (the default)
  double decay = 3.0;    ///< ModelParams::wave_decay, s
};

/// The first sloshing mode of an upright cylinder of radius a holding depth h (cm):
/// omega^2 = (1.8412 g / a) tanh(1.8412 h / a); of a box of length L: (pi g / L) tanh(pi h / L).
double Slosh_CylinderHz(double radius, double depth, double g = 980.665);
double Slosh_BoxHz(double length, double depth, double g = 980.665);

/// The Rankine combined vortex's dip at its axis below the mean level of a disc of radius R:
/// Omega^2 a^2 / g [1 - (a/R)^2 (3/4 + ln(R/a))]; a solid paraboloid's Omega^2 R^2 / 4g when
/// the core a >= R.
double Rankine_DipBelowMean(double omega, double core, double radius, double g = 980.665);

struct SloshResult {
  double measured_hz;  ///< from the zero crossings of wave_x after the shaking stops
  double analytic_hz;
  double growth;  ///< the largest |wave_x| in the last second over that in the first
                  ///< second after release (< 1: the waves die down)
  int64_t ledger_error_ul;
  bool finite;
  double seconds_per_step;  ///< wall-clock cost of one step (for the bench)
};
/// A glass (cylinder of `radius`) or a box (`length` x `width`, shaken along its length)
/// holding `depth` cm, shaken sideways near its first mode for 1 s and released.
template <class R>
SloshResult Slosh_Cylinder(double radius, double depth, const WaveKnobs& k);
template <class R>
SloshResult Slosh_Box(double length, double width, double depth, const WaveKnobs& k);

struct RippleResult {
  double measured_cm_s;  ///< distance from the landing to the +x wall over the arrival time
  double probes_cm_s;    ///< between two points at 1/3 and 5/6 of the way to the wall
  double analytic_cm_s;  ///< sqrt(g d)
};
/// A drop lands at the centre of a `length` x `width` tray holding `depth` cm. A landing
/// pushes the liquid down and out: a ring of a crest followed by a trough, whose front (the
/// zero crossing between them) travels at the wave speed; its arrival at the +x wall
/// (wave_x) gives the speed, and so do its times at two points on the way.
template <class R>
RippleResult Ripple_Speed(double length, double width, double depth, const WaveKnobs& k);

struct VortexResult {
  double omega;        ///< rad/s, reported at the end of the stirring
  double core;         ///< cm
  double dip;          ///< cm, reported
  double rankine_dip;  ///< cm, Rankine_DipBelowMean for that omega and core
  double surface_dip;  ///< cm, the drawn surface's depth at the axis below the resting
                       ///< level (waves included), mean over the last second of stirring
  double omega_after;  ///< rad/s, 4 s after the rod stopped
};
/// A rod of radius 0.3 cm circling at `turns_per_s` on an orbit of `orbit` cm in a glass of
/// `radius` holding `depth` cm, for `seconds`, then stopping.
template <class R>
VortexResult Vortex_Stir(double radius, double depth, double orbit, double turns_per_s,
                         double seconds, const WaveKnobs& k);

}  // namespace waves_lab
}  // namespace shizuku
