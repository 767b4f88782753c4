// The docs say what the code does: keys, accepted values, defaults and buffer sizes that
// docs/*.md state are checked against the code's own constants, so that a change of one
// without the other fails here.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>
#include <string>

#include "platform/input/input_tracker.h"
#include "shizuku/chemistry.h"
#include "shizuku/scene.h"
#include "shizuku/world.h"
#include "tests/test_files.h"
#if SHIZUKU_TEST_RENDER
#include "render_gles/renderer.h"
#endif

namespace shizuku {
namespace test_docs {
namespace {

std::string ReadDoc(const char* name) {
  return Test_ReadFile(std::string(SHIZUKU_SOURCE_DIR) + "/docs/" + name);
}

TEST(Docs, ScenesMdHasEveryKeyTheBuiltinScenesUseAndParticlesPerMl) {
  const std::string doc = ReadDoc("scenes.md");
  ASSERT_FALSE(doc.empty());
  EXPECT_NE(doc.find("| scene | `particles_per_ml` |"), std::string::npos);
  EXPECT_NE(doc.find("shizuku-sim --print"), std::string::npos);
  for (int k = 0; k < Scene_BuiltinCount(); ++k) {
    const char* text = Scene_BuiltinText(k);
    for (const char* line = text; *line != 0;) {
      const size_t len = strcspn(line, "\n");
      const std::string l(line, strcspn(line, "#\n"));  // without its comment
      const size_t eq = l.find('=');
      std::string key = l.substr(0, eq == std::string::npos ? 0 : eq);
      key.erase(key.find_last_not_of(' ') + 1);
      if (!key.empty() &&
          key.find_first_not_of("abcdefghijklmnopqrstuvwxyz_") == std::string::npos) {
        EXPECT_NE(doc.find("`" + key + "`"), std::string::npos)
            << Scene_BuiltinName(k) << " uses key '" << key << "'";
      }
      line += len + (line[len] != 0 ? 1 : 0);
    }
  }
}

TEST(Docs, ControlsMdListsEveryBaudTheTrackerAccepts) {
  const std::string doc = ReadDoc("controls.md");
  ASSERT_FALSE(doc.empty());
  int accepted = 0;
  for (int baud :
       {50,   75,    110,   134,   150,    200,    300,    600,    1200,   1800,   2400,   4800,
        9600, 19200, 38400, 57600, 115200, 230400, 460800, 500000, 576000, 921600, 1000000}) {
    if (Tracker_BaudConstant(baud) == 0) continue;
    ++accepted;
    EXPECT_NE(doc.find(std::to_string(baud) + "`"), std::string::npos)  // `2400`, `--... 9600`
        << "--tracker-baud " << baud << " is accepted but not in controls.md";
  }
  EXPECT_EQ(accepted, 7);
}

TEST(Docs, ModelMdGivesTheDefaultSplitRatioOnce) {
  // Every place model.md names split_ratio's default gives World_DefaultParams' value.
  const std::string doc = ReadDoc("model.md");
  ASSERT_FALSE(doc.empty());
  char value[32];
  snprintf(value, sizeof value, "%g", World_DefaultParams<double>().split_ratio);
  int mentions = 0;
  for (size_t at = doc.find("`split_ratio`"); at != std::string::npos;
       at = doc.find("`split_ratio`", at + 1)) {
    const std::string after = doc.substr(at + 13, 40);
    for (const char* lead : {", default ", " S = "}) {
      if (after.compare(0, strlen(lead), lead) != 0) continue;
      ++mentions;
      const std::string given =
          after.substr(strlen(lead), strcspn(after.c_str() + strlen(lead), ";,) "));
      EXPECT_EQ(given, value) << "model.md: `split_ratio`" << after.substr(0, 20);
    }
  }
  EXPECT_GE(mentions, 2);
}

TEST(Docs, ChemistryMdListsEveryBuiltinSpecies) {
  // Each built-in species has a row of chemistry.md's table with its kind, its pKa and, for
  // an indicator, its two forms' colours as solutes.cpp gives them.
  const std::string doc = ReadDoc("chemistry.md");
  ASSERT_FALSE(doc.empty());
  auto kind_text = [](SpeciesKind k) {
    switch (k) {
      case SpeciesKind::kStrongAcid:
        return "strong acid";
      case SpeciesKind::kStrongBase:
        return "strong base";
      case SpeciesKind::kWeakAcid:
        return "weak acid";
      case SpeciesKind::kWeakBase:
        return "weak base";
      case SpeciesKind::kSaltOfWeakAcid:
        return "salt of a weak acid";
      case SpeciesKind::kSaltOfWeakBase:
        return "salt of a weak base";
      case SpeciesKind::kIndicator:
        break;
    }
    return "indicator";
  };
  auto colour = [](const Rgba& c) {
    char t[32];
    snprintf(t, sizeof t, "%.2f %.2f %.2f", static_cast<double>(c.r.e6) * 1e-6,
             static_cast<double>(c.g.e6) * 1e-6, static_cast<double>(c.b.e6) * 1e-6);
    return std::string(t);
  };
  for (int i = 0; i < Species_BuiltinCount(); ++i) {
    const SpeciesDesc& sp = Species_Builtin(i);
    const size_t at = doc.find(std::string("| `") + sp.name + "`");
    ASSERT_NE(at, std::string::npos) << sp.name << " has no row in chemistry.md";
    const std::string row = doc.substr(at, doc.find('\n', at) - at);
    EXPECT_NE(row.find(std::string("| ") + kind_text(sp.kind) + " |"), std::string::npos) << row;
    if (sp.pka.e6 != 0) {
      char pka[32];
      snprintf(pka, sizeof pka, "| %g", static_cast<double>(sp.pka.e6) * 1e-6);
      EXPECT_NE(row.find(pka), std::string::npos) << row << " (pKa " << pka << ")";
    }
    if (sp.kind == SpeciesKind::kIndicator) {
      EXPECT_NE(row.find(colour(sp.color_acid)), std::string::npos) << row;
      EXPECT_NE(row.find(colour(sp.color_base)), std::string::npos) << row;
    }
  }
}

#if SHIZUKU_TEST_RENDER
TEST(Docs, RenderingMdGivesTheRenderersBufferSizes) {
  const std::string doc = ReadDoc("rendering.md");
  ASSERT_FALSE(doc.empty());
  const std::string falling = "at least " + std::to_string(kRenderEnvelopeVertices) +
                              " vertices and " + std::to_string(6 * kRenderEnvelopeVertices) +
                              " indices";
  EXPECT_NE(doc.find(falling), std::string::npos) << falling;
  const std::string range = "within " + std::to_string(kRenderEnvelopeVertices) + " to " +
                            std::to_string(kRenderEnvelopeMaxVertices) + " vertices";
  EXPECT_NE(doc.find(range), std::string::npos) << range;
  const std::string bodies = "(" + std::to_string(kRenderLiquidVertices) + " vertices)";
  EXPECT_NE(doc.find(bodies), std::string::npos) << bodies;
  const std::string text = "(" + std::to_string(kRenderHudChars) + " characters)";
  EXPECT_NE(doc.find(text), std::string::npos) << text;
}
#endif

}  // namespace
}  // namespace test_docs
}  // namespace shizuku
