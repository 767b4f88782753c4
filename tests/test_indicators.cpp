// Indicator colours (render_gles/render_dyes.h): Beer–Lambert from an indicator's two forms
// at 0.1 mM, mixed by the fraction ionised at the pH, added to the dyes' absorbances; and
// the colours of ph-lab's places from the world (World_PlaceTransmittance), which the
// renderer and the report both use.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "platform/demo/demo_hud.h"
#include "real_names.h"
#include "render_gles/render_dyes.h"
#include "shizuku/chemistry.h"
#include "shizuku/scene.h"
#include "shizuku/world.h"

namespace shizuku {
namespace test_indicators {
namespace {

constexpr int64_t kVolumeUl = 1000;         // 1 mL
constexpr int64_t kReferencePmol = 100000;  // 0.1 mM in 1 mL: 1e-4 mol/L x 1e-3 L = 1e-7 mol

const SpeciesDesc& Builtin(const char* name) {
  const SpeciesDesc* s = Species_FindBuiltin(name);
  EXPECT_NE(s, nullptr) << name;
  return *s;
}

// The 1-cm transmittance of `pmol` of one species in 1 mL at this pH.
void Colour(const SpeciesDesc& s, int64_t pmol, double ph, double rgb[3]) {
  double a[3] = {0, 0, 0};
  Indicators_AddAbsorbance(&s, 1, &pmol, kVolumeUl, ph, a);
  Absorbance_Transmittance(a, rgb);
}

void Absorbance(const SpeciesDesc& s, int64_t pmol, double ph, double a[3]) {
  a[0] = a[1] = a[2] = 0;
  Indicators_AddAbsorbance(&s, 1, &pmol, kVolumeUl, ph, a);
}

TEST(Indicators, BaseFractionIsHalfAtThePka) {
  const SpeciesDesc& btb = Builtin("BTB");
  EXPECT_NEAR(Indicator_BaseFraction(btb, 7.1), 0.5, 1e-12);
  EXPECT_NEAR(Indicator_BaseFraction(btb, 8.1), 10.0 / 11.0, 1e-12);
  EXPECT_NEAR(Indicator_BaseFraction(btb, 6.1), 1.0 / 11.0, 1e-12);
  EXPECT_LT(Indicator_BaseFraction(btb, -2), 1e-9);
  EXPECT_GT(Indicator_BaseFraction(btb, 16), 1 - 1e-8);
}

TEST(Indicators, BromothymolBlueIsYellowInAcidAndBlueInBase) {
  const SpeciesDesc& btb = Builtin("BTB");
  double acid[3], base[3];
  Colour(btb, kReferencePmol, 4.0, acid);
  Colour(btb, kReferencePmol, 10.0, base);
  EXPECT_GT(acid[0], acid[2] + 0.3) << "yellow: red above blue";
  EXPECT_GT(acid[1], acid[2] + 0.3) << "yellow: green above blue";
  EXPECT_GT(base[2], base[0] + 0.3) << "blue: blue above red";
  EXPECT_GT(base[2], base[1] + 0.2) << "blue: blue above green";
  // At 0.1 mM, far from the pKa, each form's own colour (T of 1 cm at 0.1 mM).
  EXPECT_NEAR(acid[0], 0.96, 2e-3);
  EXPECT_NEAR(acid[2], 0.40, 2e-3);
  EXPECT_NEAR(base[0], 0.40, 2e-3);
  EXPECT_NEAR(base[2], 0.94, 2e-3);
}

TEST(Indicators, AtThePkaTheAbsorbanceIsHalfway) {
  const SpeciesDesc& btb = Builtin("BTB");
  double acid[3], base[3], mid[3];
  Absorbance(btb, kReferencePmol, -2.0, acid);  // all HIn
  Absorbance(btb, kReferencePmol, 16.0, base);  // all In-
  Absorbance(btb, kReferencePmol, 7.1, mid);
  for (int ch = 0; ch < 3; ++ch) {
    EXPECT_NEAR(mid[ch], 0.5 * (acid[ch] + base[ch]), 1e-8) << "channel " << ch;
    EXPECT_NEAR(acid[ch], -std::log(Tint_Channel(btb.color_acid, ch)), 1e-8);
    EXPECT_NEAR(base[ch], -std::log(Tint_Channel(btb.color_base, ch)), 1e-8);
  }
  // In the decadic absorbance the brief states: the same numbers over ln 10.
  double t[3];
  Colour(btb, kReferencePmol, 7.1, t);
  for (int ch = 0; ch < 3; ++ch) {
    const double a10 = 0.5 * (-std::log10(Tint_Channel(btb.color_acid, ch)) -
                              std::log10(Tint_Channel(btb.color_base, ch)));
    EXPECT_NEAR(t[ch], std::pow(10.0, -a10), 1e-9);
  }
}

TEST(Indicators, PhenolphthaleinIsColourlessAtSevenAndPinkAtEleven) {
  const SpeciesDesc& php = Builtin("phenolphthalein");
  double neutral[3], base[3];
  Colour(php, kReferencePmol, 7.0, neutral);
  Colour(php, kReferencePmol, 11.0, base);
  for (int ch = 0; ch < 3; ++ch) EXPECT_GT(neutral[ch], 0.99) << "channel " << ch;
  EXPECT_GT(base[0], base[1] + 0.3) << "pink: red above green";
  EXPECT_GT(base[2], base[1] + 0.2) << "pink: blue above green";
}

TEST(Indicators, MethylOrangeIsRedAtTwoAndYellowAtSix) {
  const SpeciesDesc& mo = Builtin("methyl_orange");
  double acid[3], base[3];
  Colour(mo, kReferencePmol, 2.0, acid);
  Colour(mo, kReferencePmol, 6.0, base);
  EXPECT_GT(acid[0], acid[1] + 0.3) << "red: red above green";
  EXPECT_GT(acid[0], acid[2] + 0.3) << "red: red above blue";
  EXPECT_GT(base[0], base[2] + 0.3) << "yellow: red above blue";
  EXPECT_GT(base[1], base[2] + 0.3) << "yellow: green above blue";
}

TEST(Indicators, AbsorbanceGrowsWithConcentrationAndOtherSpeciesAbsorbNothing) {
  const SpeciesDesc& btb = Builtin("BTB");
  double one[3], two[3];
  Absorbance(btb, kReferencePmol, 9.0, one);
  Absorbance(btb, 2 * kReferencePmol, 9.0, two);
  for (int ch = 0; ch < 3; ++ch) EXPECT_NEAR(two[ch], 2 * one[ch], 1e-12);
  const SpeciesDesc species[2] = {Builtin("HCl"), Builtin("CH3COOH")};
  const int64_t pmol[2] = {100000000, 100000000};
  double a[3] = {0, 0, 0};
  Indicators_AddAbsorbance(species, 2, pmol, kVolumeUl, 3.0, a);
  EXPECT_EQ(a[0], 0.0);
  EXPECT_EQ(a[1], 0.0);
  EXPECT_EQ(a[2], 0.0);
  // Nothing in no liquid.
  Indicators_AddAbsorbance(&btb, 1, &kReferencePmol, 0, 9.0, a);
  EXPECT_EQ(a[0] + a[1] + a[2], 0.0);
}

TEST(Indicators, AddToTheDyesAbsorbance) {
  // A yellow dye (half its place) and BTB at pH 10 (blue): the transmittances multiply.
  DyeState dyes{};
  dyes.count = 1;
  dyes.color[0] = Rgba{{1000000}, {900000}, {200000}, {1000000}};
  const int64_t dye_ul[1] = {kVolumeUl / 2};
  double dye_only[3], btb_only[3], both[3];
  Dyes_Transmittance(dyes, dye_ul, kVolumeUl, dye_only);
  Colour(Builtin("BTB"), kReferencePmol, 10.0, btb_only);
  double a[3] = {0, 0, 0};
  Dyes_AddAbsorbance(dyes, dye_ul, kVolumeUl, a);
  const SpeciesDesc& btb = Builtin("BTB");
  Indicators_AddAbsorbance(&btb, 1, &kReferencePmol, kVolumeUl, 10.0, a);
  Absorbance_Transmittance(a, both);
  for (int ch = 0; ch < 3; ++ch) EXPECT_NEAR(both[ch], dye_only[ch] * btb_only[ch], 1e-12);
  EXPECT_GT(both[1], both[0]) << "yellow and blue make green";
  EXPECT_GT(both[1], both[2]);
}

// ph-lab from the world: each place's colour as the renderer and the report see it.
template <class R>
class IndicatorWorld : public ::testing::Test {};
using Reals = ::testing::Types<Fixed, float, double>;
TYPED_TEST_SUITE(IndicatorWorld, Reals, RealNames);

template <class R>
struct PhLab {
  SceneDesc desc;
  std::vector<unsigned char> buffer;
  World<R> world;
  PhLab() {
    EXPECT_TRUE(Scene_LoadBuiltin("ph-lab", &desc, nullptr));
    buffer.resize(World<R>::BufferBytes(desc) + 64);
    EXPECT_EQ(world.Init(desc, buffer.data(), buffer.size()), WorldError::kOk);
  }
  int Index(const char* name) const {
    for (int i = 0; i < world.container_count(); ++i) {
      if (strcmp(world.container(i).name, name) == 0) return i;
    }
    ADD_FAILURE() << "no container " << name;
    return 0;
  }
};

TYPED_TEST(IndicatorWorld, PhLabStartsYellowClearAndBlue) {
  PhLab<TypeParam> lab;
  const World<TypeParam>& w = lab.world;
  ASSERT_NE(w.solutes(), nullptr);
  EXPECT_EQ(w.dyes(), nullptr) << "ph-lab's water is clear: no dyes";
  double acid[3], base[3], titrand[3];
  World_PlaceTransmittance(w, WorldPlace::kContainer, lab.Index("acid"), acid);
  World_PlaceTransmittance(w, WorldPlace::kContainer, lab.Index("base"), base);
  World_PlaceTransmittance(w, WorldPlace::kContainer, lab.Index("titrand"), titrand);
  EXPECT_GT(acid[0], acid[2] + 0.15);
  EXPECT_GT(acid[1], acid[2] + 0.1);
  EXPECT_GT(base[2], base[0] + 0.15);
  for (int ch = 0; ch < 3; ++ch) EXPECT_GT(titrand[ch], 0.98) << "channel " << ch;
  double a[3];
  World_IndicatorAbsorbance(w, WorldPlace::kContainer, lab.Index("acid"), a);
  for (int ch = 0; ch < 3; ++ch) EXPECT_NEAR(std::exp(-a[ch]), acid[ch], 1e-12);
}

TYPED_TEST(IndicatorWorld, FallingDropsTakeTheirOwnPh) {
  // After 1.5 s the burette's drops of 0.1 M NaOH are in the air: each at pH 13, with no
  // indicator of their own, so clear; the puddle is none.
  PhLab<TypeParam> lab;
  World<TypeParam>& w = lab.world;
  for (int s = 0; s < 90; ++s) w.Step();
  const SoluteState<TypeParam>& sol = *w.solutes();
  int seen = 0;
  for (uint16_t slot = 1; slot <= w.particles().capacity(); ++slot) {
    if (!w.particles().AliveAt(slot)) continue;
    ++seen;
    EXPECT_NEAR(ToDouble(sol.particle_ph[slot]), 13.0, 0.01);
    double t[3];
    World_PlaceTransmittance(w, WorldPlace::kParticle, slot, t);
    for (int ch = 0; ch < 3; ++ch) EXPECT_NEAR(t[ch], 1.0, 1e-12);
  }
  EXPECT_GT(seen, 0) << "the burette drips from 1 s";
}

// The heads-up text gives each container's pH with `chemistry`, and none without.
TEST(IndicatorHud, TheHeadsUpTextGivesEachContainersPh) {
  PhLab<Fixed> lab;
  for (int s = 0; s < 90; ++s) lab.world.Step();
  HudText hud;
  const HudFacts facts{"ph-lab", true, false, 90, 60, 0, 0, 0, -1, 3};
  const std::string text = Hud_Build(&hud, facts, lab.world);
  EXPECT_NE(text.find("acid          50.0 mL  pH  1.00\n"), std::string::npos) << text;
  EXPECT_NE(text.find("base          60.0 mL  pH 13.00\n"), std::string::npos) << text;
  EXPECT_NE(text.find("titrand       25.3 mL  pH  3.08\n"), std::string::npos) << text;
  SceneDesc desc;
  ASSERT_TRUE(Scene_LoadBuiltin("dye-mix", &desc, nullptr));
  static World<Fixed> w;
  std::vector<unsigned char> buffer(World<Fixed>::BufferBytes(desc) + 64);
  ASSERT_EQ(w.Init(desc, buffer.data(), buffer.size()), WorldError::kOk);
  const std::string plain = Hud_Build(&hud, facts, w);
  EXPECT_EQ(plain.find("pH"), std::string::npos) << plain;
}

}  // namespace
}  // namespace test_indicators
}  // namespace shizuku
