// Where the dye is inside a container (dye_field.h): it arrives where liquid lands, spreads
// by a diffusion that is stable at any step and follows 4 D t, is turned by the swirl, and
// leaves with the liquid poured at the outflow point. Scenes of their own (other colours,
// volumes and containers than the built-ins), in every scalar type.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "real_names.h"
#include "render_gles/render_dyes.h"
#include "shizuku/dye_field.h"
#include "shizuku/scene.h"
#include "shizuku/world.h"

namespace shizuku {
namespace test_dye_field {
namespace {

alignas(16) unsigned char g_buffer[4 << 20];

SceneDesc ParseOk(const std::string& text) {
  SceneDesc desc{};
  SceneStatus status{};
  EXPECT_TRUE(Scene_Parse(text.data(), text.size(), "field.scene", &desc, &status))
      << status.message << "\n"
      << text;
  return desc;
}

template <class R>
class DyeGrid : public ::testing::Test {};
using Reals = ::testing::Types<Fixed, float, double>;
TYPED_TEST_SUITE(DyeGrid, Reals, RealNames);

// The grid's amount of dye d, its centroid and its variance (render_dyes.h).
using Moments = DyeMoments;
template <class R>
Moments MomentsOf(const World<R>& w, int i, int d) {
  return Dyes_GridMoments(*w.dye_field(i), w.container(i).volume_ul, d);
}

// Every dye's ledger balances, and every concentration of every grid lies in [0, 1].
template <class R>
void CheckGrids(const World<R>& w) {
  const DyeState* y = w.dyes();
  ASSERT_NE(y, nullptr);
  for (int d = 0; d < y->count; ++d) ASSERT_EQ(w.DyeLedgerOf(d).error, 0) << "step " << w.steps();
  for (int i = 0; i < w.container_count(); ++i) {
    const DyeField<R>* f = w.dye_field(i);
    ASSERT_NE(f, nullptr);
    const int total = f->n * f->n * f->layers * f->count;
    for (int q = 0; q < total; ++q) {
      const double c = ToDouble(f->c[q]);
      ASSERT_TRUE(c >= 0 && c <= 1)
          << "container " << i << " cell " << q << ": " << c << " at step " << w.steps();
    }
    // No cell holds more dye than liquid (its dyes add up to at most 1) after an update.
    if (f->since_update != 0) continue;
    for (int q = 0; q < f->n * f->n * f->layers; ++q) {
      double sum = 0;
      for (int d = 0; d < f->count; ++d) sum += ToDouble(f->c[q * f->count + d]);
      ASSERT_LE(sum, 1 + 1e-4) << "container " << i << " cell " << q << " at step " << w.steps();
    }
  }
}

template <class R>
void RunChecked(World<R>& w, int steps) {
  for (int s = 0; s < steps; ++s) {
    w.Step();
    ASSERT_EQ(w.Ledger().error_ul, 0);
    CheckGrids(w);
    if (::testing::Test::HasFatalFailure()) return;
  }
}

// The built-in dye-mix, stepped through: ledgers exact and grids in range at every step;
// the plume is where the stream landed (-x of the axis) before it has spread.
TYPED_TEST(DyeGrid, DyeMixKeepsEveryLedgerAndEveryConcentrationInRange) {
  using R = TypeParam;
  SceneDesc desc{};
  SceneStatus status{};
  ASSERT_TRUE(Scene_LoadBuiltin("dye-mix", &desc, &status)) << status.message;
  World<R> w;
  ASSERT_EQ(w.Init(desc, g_buffer, sizeof g_buffer), WorldError::kOk);
  const int b = Dyes_Find(w.dyes()->color, w.dyes()->count, desc.sources[0].color);
  ASSERT_GE(b, 0);
  RunChecked(w, 90);  // 1.5 s: the tap has just closed
  if (::testing::Test::HasFatalFailure()) return;
  const Moments m = MomentsOf(w, 0, b);
  std::printf("%s: blue plume at 1.5 s: centroid x %.2f cm, spread %.2f cm\n", RealName<R>(), m.x,
              std::sqrt(m.variance));
  EXPECT_LT(m.x, -0.4) << "the blue is on the side where the stream lands";
  RunChecked(w, 12 * 60 - 90);
  if (::testing::Test::HasFatalFailure()) return;
  // The third glass has filled from the mixing glass, with its mixture by then: two parts of
  // yellow to one of blue, T1^(2/3) T2^(1/3) per channel, within 0.02.
  EXPECT_GT(w.container(1).volume_ul, 100000);
  const DyeState& y = *w.dyes();
  double rgb[3];
  Dyes_Transmittance(y, y.container + 1 * y.count, w.container(1).volume_ul, rgb);
  const double yellow[3] = {1, 0.9, 0.1}, blue_t[3] = {0.1, 0.2, 1};
  for (int ch = 0; ch < 3; ++ch) {
    EXPECT_NEAR(rgb[ch], std::pow(yellow[ch], 2.0 / 3) * std::pow(blue_t[ch], 1.0 / 3), 0.02)
        << "channel " << ch;
  }
}

// Four dyes poured into an empty glass and on into a second: what is poured is each dye in
// proportion, not the first dye first (rounding shares its unit out in proportion), and the
// second glass ends at the first's mixture. A frustum whose radii nearly agree sets up (its
// columns' bottoms without a division past Q16.16's range).
TYPED_TEST(DyeGrid, FourDyesPourInProportionAndANearCylinderFrustumSetsUp) {
  using R = TypeParam;
  const SceneDesc desc = ParseOk(
      "[scene]\nname = four\nduration = 9\nfeatures = color\n"
      "[container a]\nshape = frustum\nradius_bottom = 3\nradius_top = 3.00001\nheight = 9\n"
      "position = 0 4.7 0\nmovable = yes\n"
      "[container b]\nshape = cylinder\nradius = 4\nheight = 8\nposition = 14 4.2 0\n"
      "[source s1]\nposition = -1 20 -1\nrate = 20\ncolor = 1 0.2 0.2 0.5\nopen = 0-2\n"
      "[source s2]\nposition = 1 20 -1\nrate = 20\ncolor = 0.2 1 0.2 0.5\nopen = 0-2\n"
      "[source s3]\nposition = -1 20 1\nrate = 20\ncolor = 0.2 0.2 1 0.5\nopen = 0-2\n"
      "[source s4]\nposition = 1 20 1\nrate = 20\ncolor = 1 1 0.2 0.5\nopen = 0-2\n"
      "[track a]\n0 0 4.7 0 0 0 0\n4 0 4.7 0 0 0 0\n5 8 16 0 0 0 0\n6 8 16 0 -75 0 0\n"
      "9 8 16 0 -75 0 0\n");
  World<R> w;
  ASSERT_EQ(w.Init(desc, g_buffer, sizeof g_buffer), WorldError::kOk);
  const DyeState& y = *w.dyes();
  ASSERT_EQ(y.count, 4);
  RunChecked(w, 9 * 60);
  if (::testing::Test::HasFatalFailure()) return;
  // Part poured, part left. The taps landed at x = -1 (dyes 0 and 2) and +1 (1 and 3), at
  // z = -1 and +1, and the glass pours towards +x: each glass holds the two dyes of one x
  // alike (the pour does not favour a dye for its index), and the poured glass more of the
  // +x pair than what was left.
  ASSERT_GT(w.container(1).volume_ul, 50000);
  ASSERT_GT(w.container(0).volume_ul, 20000);
  double share[2][4];
  for (int g = 0; g < 2; ++g) {
    double total = 0;
    for (int d = 0; d < 4; ++d) total += static_cast<double>(y.container[g * 4 + d]);
    for (int d = 0; d < 4; ++d) share[g][d] = static_cast<double>(y.container[g * 4 + d]) / total;
    std::printf("%s: glass %d (%.1f mL): shares of the four dyes %.3f %.3f %.3f %.3f\n",
                RealName<R>(), g, static_cast<double>(w.container(g).volume_ul) / 1000.0,
                share[g][0], share[g][1], share[g][2], share[g][3]);
    EXPECT_NEAR(share[g][0], share[g][2], 0.02) << "glass " << g;
    EXPECT_NEAR(share[g][1], share[g][3], 0.02) << "glass " << g;
  }
  EXPECT_GT(share[1][1] + share[1][3], share[0][1] + share[0][3]);
}

// A point release on a wide shallow tank spreads as sigma^2 = sigma0^2 + 4 D t over the
// grid's resolved range (from two columns' width to a fifth of the tank's), within 10 %.
TYPED_TEST(DyeGrid, APointReleaseSpreadsAsFourDT) {
  using R = TypeParam;
  const double D = 2.0;
  const SceneDesc desc = ParseOk(
      "[scene]\nname = spread\nstep_hz = 60\nduration = 20\nfeatures = color\n"
      "dye_grid = 16\ndye_layers = 1\ndye_hz = 60\ndye_sweeps = 1\ndye_diffusion = 2\n"
      "[container tank]\nshape = box\nsize = 48 4 48\nwall = 0.5\nposition = 0 2.5 0\n"
      "volume = 4608\ncolor = 1 1 0.2 0.3\n"
      "[source drop]\nposition = 0 10 0\nrate = 20\ncolor = 0.2 0.3 1 0.6\nopen = 0-0.1\n");
  World<R> w;
  ASSERT_EQ(w.Init(desc, g_buffer, sizeof g_buffer), WorldError::kOk);
  const int b = Dyes_Find(w.dyes()->color, w.dyes()->count, desc.sources[0].color);
  ASSERT_GE(b, 0);
  const double cell = 3.0;  // 48 cm / 16
  double t0 = -1, v0 = 0;
  int checked = 0;
  double worst = 0;
  for (int s = 1; s <= 20 * 60; ++s) {
    w.Step();
    ASSERT_EQ(w.DyeLedgerOf(b).error, 0);
    if (s % 30 != 0 || w.dye_field(0)->asleep) continue;
    const Moments m = MomentsOf(w, 0, b);
    const double sigma = std::sqrt(m.variance), t = s / 60.0;
    if (t0 < 0) {
      if (sigma > 2 * cell / 2 && t > 0.5) t0 = t, v0 = m.variance;  // resolved from here
      continue;
    }
    if (sigma > 48.0 / 5) break;  // the walls start to hold it back
    const double expect = 4 * D * (t - t0);
    const double err = std::fabs((m.variance - v0) - expect) / expect;
    worst = std::max(worst, err);
    ++checked;
    if (s % 120 == 0) {
      std::printf("%s: t %.1f s  sigma^2 - sigma0^2 %.2f cm^2, 4 D t %.2f (error %.1f %%)\n",
                  RealName<R>(), t, m.variance - v0, expect, 100 * err);
    }
  }
  EXPECT_GT(checked, 5);
  EXPECT_LT(worst, 0.10) << "the variance's growth against 4 D t";
}

// Liquid poured soon after dye arrived on the far side carries less of it than the mean:
// a tray of yellow water, blue dropped in at its -x end, tipped at once towards +x.
TYPED_TEST(DyeGrid, LiquidPouredFromTheNearSideCarriesLessOfDyeThatLandedOnTheFarSide) {
  using R = TypeParam;
  const SceneDesc desc = ParseOk(
      "[scene]\nname = far\nstep_hz = 60\nduration = 4\nfeatures = color\n"
      "[container tray]\nshape = box\nsize = 24 6 8\nwall = 0.4\nposition = 0 10 0\n"
      "volume = 700\ncolor = 0.95 0.9 0.3 0.4\nmovable = yes\n"
      "[container catch]\nshape = box\nsize = 20 8 20\nwall = 0.4\nposition = 24 4.4 0\n"
      "[source blue]\nposition = -10 20 0\nrate = 100\ncolor = 0.3 0.4 1 0.6\nopen = 0-0.5\n"
      "[track tray]\n0 0 10 0 0 0 0\n0.9 0 10 0 0 0 0\n1.6 0 10 0 -40 0 0\n4 0 10 0 -40 0 0\n");
  World<R> w;
  ASSERT_EQ(w.Init(desc, g_buffer, sizeof g_buffer), WorldError::kOk);
  const DyeState& y = *w.dyes();
  const int b = Dyes_Find(y.color, y.count, desc.sources[0].color);
  ASSERT_GE(b, 0);
  bool measured = false;
  for (int s = 0; s < 4 * 60 && !measured; ++s) {
    const int64_t before = w.container(1).volume_ul;
    const int64_t before_blue = y.container[1 * y.count + b];
    w.Step();
    CheckGrids(w);
    if (::testing::Test::HasFatalFailure()) return;
    // The first liquid to reach the catch tank: its share of blue against the tray's mean.
    const int64_t got = w.container(1).volume_ul - before;
    if (before > 0 || got <= 0) continue;
    const double poured =
        static_cast<double>(y.container[1 * y.count + b] - before_blue) / static_cast<double>(got);
    const double mean = static_cast<double>(y.container[0 * y.count + b]) /
                        static_cast<double>(w.container(0).volume_ul);
    std::printf("%s: blue in the first poured liquid %.3f, the tray's mean %.3f\n", RealName<R>(),
                poured, mean);
    EXPECT_LT(poured, 0.5 * mean);
    measured = true;
  }
  EXPECT_TRUE(measured) << "nothing was poured";
}

// Stable at any step: a diffusion far too fast for an explicit scheme (D dt / dx^2 = 700 at
// one update a second, where explicit steps blow up above 1/4) stays within [0, 1] and
// obeys the maximum principle: no update widens the range of any dye's concentrations,
// and the ink evens out. (Few sweeps at such a step under-resolve it: the bench measures
// that error, docs/performance.md.)
TYPED_TEST(DyeGrid, DiffusionIsStableAtAnyStep) {
  using R = TypeParam;
  const SceneDesc desc = ParseOk(
      "[scene]\nname = stiff\nstep_hz = 60\nduration = 30\nfeatures = color\n"
      "dye_grid = 16\ndye_layers = 4\ndye_hz = 1\ndye_diffusion = 100\n"
      "[container glass]\nshape = cylinder\nradius = 3\nheight = 8\nposition = 0 4.2 0\n"
      "volume = 150\ncolor = 1 0.5 0.5 0.3\n"
      "[source ink]\nposition = 2 20 0\nrate = 30\ncolor = 0.2 0.2 0.9 0.6\nopen = 0-0.5\n");
  World<R> w;
  ASSERT_EQ(w.Init(desc, g_buffer, sizeof g_buffer), WorldError::kOk);
  const int ink = Dyes_Find(w.dyes()->color, w.dyes()->count, desc.sources[0].color);
  auto range = [&w](int d) {
    const DyeField<R>& f = *w.dye_field(0);
    double lo = 1, hi = 0;
    for (int q = 0; q < f.n * f.n * f.layers; ++q) {
      if (!(ToDouble(f.share[q % (f.n * f.n)]) > 0)) continue;
      const double c = ToDouble(f.c[q * f.count + d]);
      lo = std::min(lo, c), hi = std::max(hi, c);
    }
    return hi - lo;
  };
  RunChecked(w, 2 * 60);  // the ink is in (the tap closed at 0.5 s)
  if (::testing::Test::HasFatalFailure()) return;
  const double first = range(ink);
  double last = first;
  for (int s = 0; s < 28; ++s) {
    RunChecked(w, 60);
    if (::testing::Test::HasFatalFailure()) return;
    const double now = range(ink);
    EXPECT_LE(now, last + 1e-4) << "an update widened the range, at " << w.steps();
    last = now;
  }
  std::printf("%s: the ink's range of concentrations from %.4f to %.4f in 28 s\n", RealName<R>(),
              first, last);
  EXPECT_LT(last, 0.5 * first);
}

// With the vortex on, the swirl carries the dye round the axis: ink dropped on the +z side
// of the built-in stir's glass while the rod spins it moves round in the sense of the spin.
std::string StirWithInk() {
  int index = -1;
  for (int i = 0; i < Scene_BuiltinCount(); ++i) {
    if (std::string(Scene_BuiltinName(i)) == "stir") index = i;
  }
  std::string text = index >= 0 ? Scene_BuiltinText(index) : "";
  auto swap = [&text](const std::string& from, const std::string& to) {
    const size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) text.replace(at, from.size(), to);
  };
  swap("features = waves vortex",
       "features = waves vortex color\ndye_grid = 12\ndye_diffusion = 0.05");
  swap("volume   = 402.1239", "volume   = 402.1239\ncolor = 1 1 0.4 0.3");
  return text +
         "\n[source ink]\nposition = 0 20 2.5\nrate = 20\ncolor = 0.3 0.3 1 0.6\nopen = 3-3.2\n";
}

TYPED_TEST(DyeGrid, TheSwirlTurnsThePlumeRoundTheAxis) {
  using R = TypeParam;
  const SceneDesc desc = ParseOk(StirWithInk());
  World<R> w;
  ASSERT_EQ(w.Init(desc, g_buffer, sizeof g_buffer), WorldError::kOk);
  const int b = Dyes_Find(w.dyes()->color, w.dyes()->count, desc.sources[0].color);
  RunChecked(w, static_cast<int>(3.5 * 60));
  if (::testing::Test::HasFatalFailure()) return;
  const double omega = ToDouble(w.surface(0)->omega);
  const Moments a = MomentsOf(w, 0, b);
  RunChecked(w, 6);  // a tenth of a second: well under a turn at omega of 10 rad/s
  if (::testing::Test::HasFatalFailure()) return;
  const Moments c = MomentsOf(w, 0, b);
  const double turned = std::atan2(a.x * c.z - a.z * c.x, a.x * c.x + a.z * c.z);
  std::printf(
      "%s: omega %.2f rad/s; plume centroid (%.2f, %.2f) -> (%.2f, %.2f): turned %.2f rad\n",
      RealName<R>(), omega, a.x, a.z, c.x, c.z, turned);
  ASSERT_GT(std::fabs(omega), 2.0) << "the rod spun the vortex";
  // The glass is upright with heading 0 (its frame is the world's). The rod circles
  // counter-clockwise seen from above, +x towards -z, and the plume follows it.
  EXPECT_LT(turned, -0.1) << "round in the sense of the stirring";
  EXPECT_GT(turned, -1.5) << "no faster than the spin: at most omega t";
}

}  // namespace
}  // namespace test_dye_field
}  // namespace shizuku
