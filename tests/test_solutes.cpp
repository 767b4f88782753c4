// Solutes (`features = chemistry`, chemistry.h): `solution =` and [species] read from scene
// files, every species conserved exactly through every transfer, and the pH of a container
// after liquids are poured or tapped together, in every scalar type.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "real_names.h"
#include "shizuku/chemistry.h"
#include "shizuku/scene.h"
#include "shizuku/world.h"

namespace shizuku {
namespace test_solutes {
namespace {

alignas(16) unsigned char g_buffer[8 << 20];

SceneDesc ParseOk(const std::string& text) {
  SceneDesc desc{};
  SceneStatus status{};
  EXPECT_TRUE(Scene_Parse(text.data(), text.size(), "solutes.scene", &desc, &status))
      << status.message << "\n"
      << text;
  return desc;
}

std::string ParseError(const std::string& text) {
  SceneDesc desc{};
  SceneStatus status{};
  EXPECT_FALSE(Scene_Parse(text.data(), text.size(), "bad.scene", &desc, &status)) << text;
  return status.message;
}

template <class R>
class Solutes : public ::testing::Test {};
using Reals = ::testing::Types<Fixed, float, double>;
TYPED_TEST_SUITE(Solutes, Reals, RealNames);

// Every species' ledger error is 0 and no place holds a negative amount.
template <class R>
void CheckSolutes(const World<R>& w) {
  const SoluteState<R>* s = w.solutes();
  ASSERT_NE(s, nullptr);
  const int k = s->count;
  for (int j = 0; j < k; ++j) {
    const SoluteLedger l = w.SoluteLedgerOf(j);
    ASSERT_EQ(l.error, 0) << s->species[j].name << " at step " << w.steps();
    ASSERT_GE(l.ground, 0);
  }
  for (int i = 0; i < w.container_count() * k; ++i) ASSERT_GE(s->container[i], 0);
  auto rows = [&](const int64_t* a, const auto& pool) {
    for (uint16_t t = 1; t <= pool.capacity(); ++t) {
      for (int j = 0; j < k; ++j) {
        if (pool.AliveAt(t)) {
          ASSERT_GE(a[t * k + j], 0);
        } else {
          ASSERT_EQ(a[t * k + j], 0) << "a free slot holds solute";
        }
      }
    }
  };
  rows(s->particle, w.particles());
  rows(s->droplet, w.droplets());
  rows(s->grain, w.grains());
}

template <class R>
void RunChecked(World<R>& w, int steps) {
  for (int i = 0; i < steps; ++i) {
    w.Step();
    ASSERT_EQ(w.Ledger().error_ul, 0) << "step " << w.steps();
    CheckSolutes(w);
    if (::testing::Test::HasFatalFailure()) return;
  }
}

template <class R>
World<R> Build(const SceneDesc& desc) {
  World<R> w;
  EXPECT_EQ(w.Init(desc, g_buffer, sizeof g_buffer), WorldError::kOk);
  return w;
}

int ContainerNamed(const SceneDesc& d, const char* name) {
  for (int i = 0; i < d.container_count; ++i) {
    if (std::string(d.containers[i].name) == name) return i;
  }
  return -1;
}

TEST(SolutesScene, ReadsSolutionsAndSpecies) {
  const SceneDesc d = ParseOk(R"([scene]
features = chemistry
[container a]
shape = cylinder
radius = 3
height = 10
position = 0 5 0
volume = 25
solution = HCl 0.01, BTB 5e-5
[source tap]
position = 0 20 0
rate = 1
solution = NaOH 1e-8, dye 0.0001
[species dye]
kind = indicator
pka = 5.5
color_acid = 1 0.5 0.5
color_base = 0.5 0.5 1 1
)");
  EXPECT_NE(d.features & kFeatureColor, 0u) << "chemistry implies color";
  ASSERT_EQ(d.species_count, 4);
  EXPECT_STREQ(d.species[0].name, "dye");  // the [species] sections first
  EXPECT_EQ(d.species[0].kind, SpeciesKind::kIndicator);
  EXPECT_EQ(d.species[0].pka.e6, 5500000);
  EXPECT_EQ(d.species[0].color_acid.g.e6, 500000);
  EXPECT_EQ(d.species[0].color_base.r.e6, 500000);
  const SolutionDesc& a = d.containers[0].solution;
  ASSERT_EQ(a.count, 2);
  EXPECT_STREQ(d.species[a.part[0].species].name, "HCl");
  EXPECT_EQ(a.part[0].pmol_per_l, 10000000000);  // 0.01 M
  EXPECT_STREQ(d.species[a.part[1].species].name, "BTB");
  EXPECT_EQ(a.part[1].pmol_per_l, 50000000);
  const SolutionDesc& t = d.sources[0].solution;
  ASSERT_EQ(t.count, 2);
  EXPECT_STREQ(d.species[t.part[0].species].name, "NaOH");
  EXPECT_EQ(t.part[0].pmol_per_l, 10000);  // 1e-8 M, exact
  EXPECT_STREQ(d.species[t.part[1].species].name, "dye");
}

TEST(SolutesScene, BadSolutionsAreOneLineErrors) {
  const std::string head =
      "[scene]\nfeatures = chemistry\n[container a]\nshape = cylinder\nradius = 3\nheight = "
      "10\nposition = 0 5 0\nvolume = 25\n";
  struct Case {
    std::string text, expect;
  };
  const Case cases[] = {
      {head + "solution = HCL 0.1\n", "no species HCL"},
      {head + "solution = HCl\n", "SPECIES MOLAR"},
      {head + "solution = HCl x\n", "not a number"},
      {head + "solution = HCl 21\n", "0..20 mol/L"},
      {head + "solution = HCl -1\n", "0..20 mol/L"},
      {head + "solution = HCl 0.1, HCl 0.2\n", "given twice"},
      {head + "solution = HCl 0.1, NaOH 0.1, BTB 1, HF 1, NaF 1\n", "at most 4"},
      {head + "solution = HCl 0.1\n[species q]\npka = 3\n", "kind"},
      {head + "solution = q 0.1\n[species q]\nkind = weak_acid\n", "pka"},
      {head + "solution = q 0.1\n[species q]\nkind = strong_acid\npka = 3\n", "no pka"},
      {head + "solution = q 0.1\n[species q]\nkind = weak_acid\npka = 3\ncolor_acid = 1 1 1\n",
       "only an indicator"},
      {head + "[species q]\nkind = acid\n", "unknown word"},
      {head + "[species q]\nkind = indicator\npka = 3\ncolor_base = 1 1\n", "3 numbers"},
      {"[container a]\nshape = cylinder\nradius = 3\nheight = 10\nposition = 0 5 0\nsolution = "
       "HCl 0.1\n",
       "features = chemistry"},
  };
  for (const Case& c : cases) {
    const std::string m = ParseError(c.text);
    EXPECT_NE(m.find(c.expect), std::string::npos) << m << "\nexpected: " << c.expect;
    EXPECT_EQ(m.find('\n'), std::string::npos) << m;
  }
}

// The issue's mixtures, made in the engine: 25 mL of 0.1 M HCl with 24.9 or 25.1 mL of 0.1 M
// NaOH tapped in (3.698, 10.300), and 25 mL of 0.1 M acetic acid with 25 mL of NaOH (8.728).
// The tap lands in the beaker from 10 cm; every µL and every pmol arrives.
std::string TapScene(const char* solution, const char* added, const char* rate) {
  return std::string(R"([scene]
features = chemistry
[container beaker]
shape = cylinder
radius = 4
height = 10
position = 0 5.2 0
volume = 25
solution = )") +
         solution + "\n[source tap]\nposition = 0.5 20 0\nrate = " + rate +
         "\nsolution = " + added + "\nopen = 0-2.5\n";
}

TYPED_TEST(Solutes, TappedTogetherTheIssuesValues) {
  using R = TypeParam;
  struct Case {
    const char* solution;
    const char* added;
    const char* rate;  // mL/s for 2.5 s
    double ph;
  };
  const Case cases[] = {
      {"HCl 0.1", "NaOH 0.1", "9.96", 3.698},
      {"HCl 0.1", "NaOH 0.1", "10.04", 10.300},
      {"CH3COOH 0.1", "NaOH 0.1", "10", 8.728},
  };
  for (const Case& c : cases) {
    const SceneDesc d = ParseOk(TapScene(c.solution, c.added, c.rate));
    World<R> w = Build<R>(d);
    RunChecked(w, 5 * d.step_hz);
    if (::testing::Test::HasFatalFailure()) return;
    const double ph = ToDouble(w.ContainerPh(0));
    std::printf("%s: 25 mL %s + %lld uL %s: pH %.4f (the issue's %.3f), %lld solves\n",
                RealName<R>(), c.solution, static_cast<long long>(w.container(0).volume_ul - 25000),
                c.added, ph, c.ph, static_cast<long long>(w.solutes()->solves));
    EXPECT_NEAR(ph, c.ph, 0.01) << c.solution << " + " << c.added;
    EXPECT_EQ(w.Ledger().ground_ul, 0) << "all of it landed in the beaker";
  }
}

// Poured: a second beaker of 24.9 mL of 0.1 M NaOH is tipped over the first; every µL and
// pmol of it goes in (nothing spills), and the pH is the issue's 3.698.
TYPED_TEST(Solutes, PouredTogetherTheIssuesValue) {
  using R = TypeParam;
  const SceneDesc d = ParseOk(R"([scene]
features = chemistry
[container acid]
shape = cylinder
radius = 5
height = 10
position = 0 5.2 0
volume = 25
solution = HCl 0.1
[container base]
shape = cylinder
radius = 2
height = 6
position = -8 3.2 0
volume = 24.9
solution = NaOH 0.1
movable = yes
[track base]
0 -8 3.2 0 0 0 0
1 -3 14 0 0 0 0
2.5 -1.5 14 0 -120 0 0
6 -1.5 14 0 -120 0 0
)");
  World<R> w = Build<R>(d);
  RunChecked(w, 6 * d.step_hz);
  if (::testing::Test::HasFatalFailure()) return;
  const int acid = ContainerNamed(d, "acid"), base = ContainerNamed(d, "base");
  const double ph = ToDouble(w.ContainerPh(acid));
  std::printf("%s: poured: acid holds %lld uL, base %lld uL, ground %lld uL: pH %.4f\n",
              RealName<R>(), static_cast<long long>(w.container(acid).volume_ul),
              static_cast<long long>(w.container(base).volume_ul),
              static_cast<long long>(w.Ledger().ground_ul), ph);
  ASSERT_EQ(w.container(acid).volume_ul, 49900) << "all of the base poured in, none spilled";
  EXPECT_NEAR(ph, 3.698, 0.01);
}

// A busy scene: splashes, the conventional model, spills on the ground; solutes balance at
// every step, and a container's pH follows from its amounts (solved again where it changed).
TYPED_TEST(Solutes, ConservedThroughSplashesSpillsAndTheConventionalModel) {
  using R = TypeParam;
  for (const char* model : {"key", "conventional"}) {
    const SceneDesc d = ParseOk(std::string(R"([scene]
features = chemistry splash
model = )") + model + R"(
particles_per_ml = 20
[container a]
shape = frustum
radius_bottom = 2
radius_top = 3
height = 8
position = 0 4.2 0
volume = 100
solution = NH3 0.05, methyl_orange 0.0001
movable = yes
[container b]
shape = cylinder
radius = 2.5
height = 6
position = 9 3.2 0
[source tap]
position = 1 30 0
velocity = 20 0 0
rate = 30
solution = HF 0.2, NaF 0.1, NH4Cl 0.01
open = 0-1.5
[track a]
0 0 4.2 0 0 0 0
1 3 12 0 0 0 0
2 5 12 0 -130 0 0
3 5 12 0 -130 0 0
)");
    World<R> w = Build<R>(d);
    RunChecked(w, 4 * d.step_hz);
    if (::testing::Test::HasFatalFailure()) return;
    const SoluteState<R>* s = w.solutes();
    EXPECT_GT(w.Ledger().ground_ul, 0) << model << ": some of it spilled";
    for (int i = 0; i < w.container_count(); ++i) {
      const double solved = ToDouble(w.ContainerPh(i));
      const double fresh =
          ToDouble(Chem_PhOfAmounts(*s, s->container + i * s->count, w.container(i).volume_ul));
      EXPECT_EQ(solved, fresh) << model << ": container " << i << " is up to date";
    }
    EXPECT_EQ(ToDouble(s->ground_ph),
              ToDouble(Chem_PhOfAmounts(*s, s->ground, w.Ledger().ground_ul)))
        << model << ": the ground's pH (the puddle's colour) is up to date";
    std::printf("%s %s: %lld solves in %d steps\n", RealName<R>(), model,
                static_cast<long long>(s->solves), 4 * d.step_hz);
  }
}

// Other species than the issue's, each alone and mixed, made by `solution =` in a scene:
// the container's pH at the start against the charge balance worked out independently
// (Python, libm, bisection to 1e-12; indicators of negligible amount).
TYPED_TEST(Solutes, EverySpeciesInAContainer) {
  using R = TypeParam;
  struct Case {
    const char* solution;
    double ph;
  };
  const Case cases[] = {
      {"NH3 0.1", 11.1221},
      {"NH4Cl 0.1", 5.1250},
      {"HF 0.1", 2.1028},
      {"NaF 0.1", 8.0865},
      {"CH3COONa 0.1", 8.8780},
      {"CH3COOH 0.1, CH3COONa 0.1", 4.7562},
      {"NH3 0.05, NH4Cl 0.05", 9.2497},
      {"HF 0.001, NaOH 0.0005", 3.6218},
      {"HCl 1e-8", 6.9783},
      {"NaOH 1e-7, BTB 0.0001", 7.2090},
      {"HCl 2", -0.3010},
      {"NaOH 5", 14.6990},
      {"HCl 0.05, NH3 0.05", 5.2755},
      {"phenolphthalein 0.001", 7.0},
  };
  for (const Case& c : cases) {
    const SceneDesc d = ParseOk(std::string("[scene]\nfeatures = chemistry\n[container a]\nshape = "
                                            "cylinder\nradius = 3\nheight = 10\nposition = 0 5 0\n"
                                            "volume = 200\nsolution = ") +
                                c.solution + "\n");
    World<R> w = Build<R>(d);
    const double ph = ToDouble(w.ContainerPh(0));
    EXPECT_NEAR(ph, c.ph, 0.01) << c.solution;
    EXPECT_NEAR(ph, c.ph, 0.002) << c.solution << ": within the solve's own accuracy";
  }
}

// A burette's drops merge on the way down; two parts of one tap's solution merge with no
// solve, so the only solves are the beaker's, once for each arrival (ph-lab solved three
// times as often before falling liquid remembered its tap).
TYPED_TEST(Solutes, DropsOfOneTapMergeWithNoSolve) {
  using R = TypeParam;
  const SceneDesc d = ParseOk(R"([scene]
features = chemistry
[container beaker]
shape = cylinder
radius = 3
height = 8
position = 0 4.2 0
volume = 25
solution = CH3COOH 0.1, phenolphthalein 5e-5
[source burette]
position = 0 30 0
rate = 1
solution = NaOH 0.1
open = 0-4
)");
  World<R> w = Build<R>(d);
  const int64_t at_init = w.solutes()->solves;
  int arrivals = 0;
  int64_t last = w.container(0).volume_ul;
  for (int i = 0; i < 5 * d.step_hz; ++i) {
    w.Step();
    if (w.container(0).volume_ul != last) ++arrivals;
    last = w.container(0).volume_ul;
  }
  const int64_t solves = w.solutes()->solves - at_init;
  std::printf("%s: %d arrivals into the beaker, %lld solves\n", RealName<R>(), arrivals,
              static_cast<long long>(solves));
  EXPECT_EQ(w.container(0).volume_ul, 29000);
  EXPECT_GT(arrivals, 20);
  EXPECT_EQ(solves, arrivals) << "one solve per arrival, none for the drops merging";
}

// Without `chemistry` a scene carries no solutes: no memory, no state, the same hash.
TEST(SolutesScene, NoChemistryNoCost) {
  SceneDesc d{};
  SceneStatus st{};
  ASSERT_TRUE(Scene_LoadBuiltin("lab", &d, &st)) << st.message;
  World<Fixed> w;
  ASSERT_EQ(w.Init(d, g_buffer, sizeof g_buffer), WorldError::kOk);
  EXPECT_EQ(w.solutes(), nullptr);
  EXPECT_EQ(ToDouble(w.ContainerPh(0)), 7.0);
  d.features |= kFeatureChemistry;  // chemistry named, but no species: still nothing
  EXPECT_EQ(World<Fixed>::BufferBytes(d), [&] {
    SceneDesc plain = d;
    plain.features &= ~kFeatureChemistry;
    return World<Fixed>::BufferBytes(plain);
  }());
}

}  // namespace
}  // namespace test_solutes
}  // namespace shizuku
