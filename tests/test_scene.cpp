// Tests of the scene-file reader (core/src/scene.cpp) and the built-in scenes.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <memory>
#include <set>
#include <string>

#include "shizuku/scene.h"

namespace test_scene {
namespace {

using shizuku::SceneDesc;
using shizuku::SceneError;
using shizuku::SceneStatus;
using shizuku::Shape;

// CONTRACT.md's example scene, verbatim.
const char kContractExample[] = R"SCENE([scene]
name      = lab
step_hz   = 60                 # 30..240
gravity   = 0 -980.665 0
ground_y  = 0
seed      = 7
duration  = 12                 # seconds, for headless runs
model     = key                # key | conventional
features  = splash waves color # subsystems to run; anything not listed costs nothing

[container beaker]
shape     = cylinder           # cylinder | frustum | box | profile
radius    = 4                  # inner radius (cylinder)
height    = 10                 # inner height
wall      = 0.3                # wall thickness
position  = -20 5.3 0          # the container's centre C (see below)
tilt      = 0 0                # theta phi (see the end of this page)
heading   = 0                  # psi
volume    = 250                # mL at start
color     = 0.1 0.3 0.9 0.5
movable   = yes

[container glass]
shape         = frustum
radius_bottom = 3
radius_top    = 4.5
height        = 12
position      = 0 6 0

[container tank]
shape     = box
size      = 30 15 20           # inner width height depth
position  = 40 7.5 0

[container flask]
shape     = profile            # solid of revolution; may be concave
profile   = 0 5, 6 5, 10 1.5, 16 1.5   # pairs "z r" from the bottom up, comma separated
position  = -40 8 0

[source tap]
position  = 25 30 0            # the outflow point
rate      = 60                 # mL/s while open
velocity  = 0 0 0              # cm/s at the outflow point
color     = 0.8 0.9 1 0.4
open      = 0-4 6-9            # seconds when open; without it, input opens and closes it

[track beaker]                 # scripted motion: "t x y z theta phi psi" per line
0    -20  5.3 0    0  0 0
2     25 12   0    0  0 0
4     25 12   0    0  0 0
6      6 20   0  110  0 0
)SCENE";

// A plain, valid cup, lines 1-5; error tests append to it.
const char kCup[] =
    "[container cup]\n"      // 1
    "shape = cylinder\n"     // 2
    "radius = 3\n"           // 3
    "height = 5\n"           // 4
    "position = 0 5.2 0\n";  // 5

constexpr int64_t kE6 = 1000000;

class SceneTest : public ::testing::Test {
 protected:
  bool Parse(const std::string& text, const char* file = "file.txt") {
    std::memset(&status, 0x55, sizeof status);  // the reader must set every field it reports
    return shizuku::Scene_Parse(text.data(), text.size(), file, desc.get(), &status);
  }

  /// Parses `text` as "file.txt" and checks the whole report of the error.
  void ExpectError(const std::string& text, SceneError code, int line, const char* key) {
    SCOPED_TRACE("scene text:\n" + text);
    ASSERT_FALSE(Parse(text));
    EXPECT_EQ(status.code, code) << status.message;
    EXPECT_EQ(status.line, line) << status.message;
    EXPECT_STREQ(status.key, key) << status.message;
    const std::string message = status.message;
    EXPECT_EQ(message.rfind("file.txt:" + std::to_string(line) + ": ", 0), 0u) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    EXPECT_NE(message.find(shizuku::SceneError_Text(code)), std::string::npos) << message;
  }

  /// Parses "[scene]\ngravity = VALUE 0 0" and returns gravity.x (range -100000..100000).
  bool ParseNumber(const std::string& value, int64_t* e6) {
    const bool ok = Parse("[scene]\ngravity = " + value + " 0 0\n");
    *e6 = desc->gravity.x.e6;
    return ok;
  }

  const shizuku::ContainerDesc* Container(const char* name) const {
    for (int i = 0; i < desc->container_count; ++i) {
      if (std::strcmp(desc->containers[i].name, name) == 0) return &desc->containers[i];
    }
    return nullptr;
  }
  const shizuku::SourceDesc* Source(const char* name) const {
    for (int i = 0; i < desc->source_count; ++i) {
      if (std::strcmp(desc->sources[i].name, name) == 0) return &desc->sources[i];
    }
    return nullptr;
  }
  const shizuku::RodDesc* Rod(const char* name) const {
    for (int i = 0; i < desc->rod_count; ++i) {
      if (std::strcmp(desc->rods[i].name, name) == 0) return &desc->rods[i];
    }
    return nullptr;
  }

  std::unique_ptr<SceneDesc> desc = std::make_unique<SceneDesc>();
  SceneStatus status{};
};

// ---- Built-in scenes ----------------------------------------------------------------------

TEST_F(SceneTest, EveryBuiltinSceneParses) {
  // The scenes the issues name are there (more may follow).
  ASSERT_GE(shizuku::Scene_BuiltinCount(), 6);
  for (const char* required :
       {"lab", "tap-cup", "spill-tilt", "dunk-scoop", "pause-tap", "trickle"}) {
    EXPECT_TRUE(shizuku::Scene_LoadBuiltin(required, desc.get(), &status)) << required;
  }
  std::set<std::string> names;
  for (int i = 0; i < shizuku::Scene_BuiltinCount(); ++i) {
    const char* name = shizuku::Scene_BuiltinName(i);
    const char* text = shizuku::Scene_BuiltinText(i);
    ASSERT_NE(name, nullptr);
    ASSERT_NE(text, nullptr);
    SCOPED_TRACE(name);
    EXPECT_TRUE(names.insert(name).second) << "two built-in scenes named " << name;
    std::memset(&status, 0x55, sizeof status);
    ASSERT_TRUE(shizuku::Scene_LoadBuiltin(name, desc.get(), &status)) << status.message;
    EXPECT_EQ(status.code, SceneError::kOk);
    EXPECT_STREQ(desc->name, name);
    ASSERT_TRUE(Parse(text, "other.txt")) << status.message;
    EXPECT_STREQ(desc->name, name);

    // Physically sensible: a container that is not carried stands on the table, and a
    // carried one starts where its track starts.
    for (int c = 0; c < desc->container_count; ++c) {
      const shizuku::ContainerDesc& k = desc->containers[c];
      SCOPED_TRACE(k.name);
      if (k.track_count == 0) {
        EXPECT_EQ(k.position.y.e6 - k.height.e6 / 2 - k.wall.e6, desc->ground_y.e6);
      } else {
        EXPECT_TRUE(k.movable);
        const shizuku::TrackKey& first = desc->track_keys[k.track_first];
        EXPECT_EQ(first.t.e6, 0);
        EXPECT_EQ(first.position.x.e6, k.position.x.e6);
        EXPECT_EQ(first.position.y.e6, k.position.y.e6);
        EXPECT_EQ(first.position.z.e6, k.position.z.e6);
        EXPECT_LE(desc->track_keys[k.track_first + k.track_count - 1].t.e6, desc->duration.e6);
      }
    }
  }
  EXPECT_EQ(shizuku::Scene_BuiltinName(-1), nullptr);
  EXPECT_EQ(shizuku::Scene_BuiltinName(shizuku::Scene_BuiltinCount()), nullptr);
  EXPECT_EQ(shizuku::Scene_BuiltinText(shizuku::Scene_BuiltinCount()), nullptr);
}

TEST_F(SceneTest, BuiltinLab) {
  ASSERT_TRUE(shizuku::Scene_LoadBuiltin("lab", desc.get(), &status)) << status.message;
  EXPECT_EQ(desc->duration.e6, 12 * kE6);
  EXPECT_EQ(desc->seed, 7u);
  EXPECT_EQ(desc->features,
            shizuku::kFeatureSplash | shizuku::kFeatureWaves | shizuku::kFeatureColor);
  ASSERT_EQ(desc->container_count, 3);
  const auto* beaker = Container("beaker");
  ASSERT_NE(beaker, nullptr);
  EXPECT_EQ(beaker->shape, Shape::kCylinder);
  EXPECT_EQ(beaker->radius.e6, 4000000);
  EXPECT_EQ(beaker->height.e6, 10000000);
  EXPECT_EQ(beaker->wall.e6, 300000);
  EXPECT_EQ(beaker->position.x.e6, -20000000);
  EXPECT_EQ(beaker->position.y.e6, 5300000);
  EXPECT_TRUE(beaker->movable);
  EXPECT_EQ(beaker->volume_ul, 0);
  EXPECT_EQ(beaker->track_count, 11);
  EXPECT_EQ(desc->track_key_count, 11);
  const shizuku::TrackKey* track = &desc->track_keys[beaker->track_first];
  EXPECT_EQ(track[3].t.e6, 1500000);  // under the tap
  EXPECT_EQ(track[3].position.x.e6, 25000000);
  EXPECT_EQ(track[6].theta.e6, 110000000);  // pouring
  const auto* glass = Container("glass");
  ASSERT_NE(glass, nullptr);
  EXPECT_EQ(glass->shape, Shape::kFrustum);
  EXPECT_EQ(glass->radius_bottom.e6, 3000000);
  EXPECT_EQ(glass->radius_top.e6, 4500000);
  EXPECT_EQ(glass->position.y.e6, 6200000);
  EXPECT_FALSE(glass->movable);
  const auto* tank = Container("tank");
  ASSERT_NE(tank, nullptr);
  EXPECT_EQ(tank->shape, Shape::kBox);
  EXPECT_EQ(tank->size.x.e6, 16000000);
  EXPECT_EQ(tank->position.y.e6, 4500000);
  // The beaker under the tap stays above the tank's rim.
  EXPECT_GT(track[3].position.y.e6 - beaker->height.e6 / 2 - beaker->wall.e6,
            tank->position.y.e6 + tank->size.y.e6 / 2);
  ASSERT_EQ(desc->source_count, 1);
  const auto* tap = Source("tap");
  ASSERT_NE(tap, nullptr);
  EXPECT_EQ(tap->rate.e6, 60000000);
  EXPECT_EQ(tap->position.x.e6, track[3].position.x.e6);  // the beaker catches right under it
  EXPECT_GT(tap->position.y.e6, track[3].position.y.e6 + beaker->height.e6 / 2);
  ASSERT_TRUE(tap->has_open);
  ASSERT_EQ(tap->open_count, 1);
  EXPECT_EQ(tap->open[0].from.e6, 0);
  EXPECT_EQ(tap->open[0].to.e6, 5000000);
}

TEST_F(SceneTest, BuiltinSmallScenes) {
  ASSERT_TRUE(shizuku::Scene_LoadBuiltin("tap-cup", desc.get(), &status)) << status.message;
  ASSERT_EQ(desc->container_count, 1);
  EXPECT_EQ(desc->containers[0].radius.e6, 3500000);
  EXPECT_EQ(desc->containers[0].position.y.e6, 4700000);
  EXPECT_EQ(desc->sources[0].rate.e6, 30000000);
  EXPECT_EQ(desc->duration.e6, 8 * kE6);
  EXPECT_EQ(desc->features, 0u);

  ASSERT_TRUE(shizuku::Scene_LoadBuiltin("spill-tilt", desc.get(), &status)) << status.message;
  ASSERT_EQ(desc->container_count, 1);
  EXPECT_EQ(desc->containers[0].volume_ul, 400000);
  EXPECT_EQ(desc->track_keys[desc->track_key_count - 1].theta.e6, 120000000);
  EXPECT_EQ(desc->source_count, 0);

  ASSERT_TRUE(shizuku::Scene_LoadBuiltin("dunk-scoop", desc.get(), &status)) << status.message;
  ASSERT_NE(Container("tank"), nullptr);
  EXPECT_EQ(Container("tank")->volume_ul, 6000000);
  ASSERT_NE(Container("cup"), nullptr);
  EXPECT_EQ(Container("cup")->track_count, 7);
  // Held under: the cup's rim is below the tank's water surface (6 L in 30 x 20 cm: 10 cm).
  const shizuku::TrackKey& under = desc->track_keys[Container("cup")->track_first + 3];
  EXPECT_LT(under.position.y.e6 + 3 * kE6, 10500000);  // tank C.y 8 - 7.5 + 10

  ASSERT_TRUE(shizuku::Scene_LoadBuiltin("pause-tap", desc.get(), &status)) << status.message;
  ASSERT_EQ(desc->source_count, 1);
  ASSERT_EQ(desc->sources[0].open_count, 3);
  EXPECT_EQ(desc->sources[0].open[1].from.e6, 1500000);
  EXPECT_EQ(desc->sources[0].open[1].to.e6, 2500000);

  ASSERT_TRUE(shizuku::Scene_LoadBuiltin("trickle", desc.get(), &status)) << status.message;
  ASSERT_EQ(desc->source_count, 2);
  EXPECT_EQ(Source("thin")->rate.e6, 2 * kE6);
  EXPECT_EQ(Source("thick")->rate.e6, 200 * kE6);
}

TEST_F(SceneTest, UnknownScene) {
  std::memset(&status, 0x55, sizeof status);
  EXPECT_FALSE(shizuku::Scene_LoadBuiltin("nope", desc.get(), &status));
  EXPECT_EQ(status.code, SceneError::kUnknownScene);
  EXPECT_EQ(status.line, 0);
  EXPECT_STREQ(status.key, "");
  const std::string message = status.message;
  EXPECT_EQ(message.rfind("nope: no such built-in scene", 0), 0u) << message;
  EXPECT_NE(message.find("lab"), std::string::npos) << message;  // lists the known ones
  EXPECT_EQ(message.find('\n'), std::string::npos);
  EXPECT_FALSE(shizuku::Scene_LoadBuiltin(nullptr, desc.get(), &status));
  EXPECT_EQ(status.code, SceneError::kUnknownScene);
}

// ---- The contract's example ---------------------------------------------------------------

TEST_F(SceneTest, ContractExample) {
  ASSERT_TRUE(Parse(kContractExample, "scenes/example.scene")) << status.message;
  EXPECT_EQ(status.code, SceneError::kOk);
  EXPECT_STREQ(desc->name, "lab");
  EXPECT_EQ(desc->step_hz, 60);
  EXPECT_EQ(desc->gravity.x.e6, 0);
  EXPECT_EQ(desc->gravity.y.e6, -980665000);
  EXPECT_EQ(desc->gravity.z.e6, 0);
  EXPECT_EQ(desc->ground_y.e6, 0);
  EXPECT_EQ(desc->seed, 7u);
  EXPECT_EQ(desc->duration.e6, 12 * kE6);
  EXPECT_EQ(desc->model, shizuku::ModelKind::kKey);
  EXPECT_EQ(desc->features,
            shizuku::kFeatureSplash | shizuku::kFeatureWaves | shizuku::kFeatureColor);

  ASSERT_EQ(desc->container_count, 4);
  const shizuku::ContainerDesc& beaker = desc->containers[0];
  EXPECT_STREQ(beaker.name, "beaker");
  EXPECT_EQ(beaker.shape, Shape::kCylinder);
  EXPECT_EQ(beaker.radius.e6, 4000000);
  EXPECT_EQ(beaker.height.e6, 10000000);
  EXPECT_EQ(beaker.wall.e6, 300000);
  EXPECT_EQ(beaker.position.x.e6, -20000000);
  EXPECT_EQ(beaker.position.y.e6, 5300000);
  EXPECT_EQ(beaker.theta.e6, 0);
  EXPECT_EQ(beaker.phi.e6, 0);
  EXPECT_EQ(beaker.heading.e6, 0);
  EXPECT_EQ(beaker.volume_ul, 250000);
  EXPECT_EQ(beaker.color.r.e6, 100000);
  EXPECT_EQ(beaker.color.g.e6, 300000);
  EXPECT_EQ(beaker.color.b.e6, 900000);
  EXPECT_EQ(beaker.color.a.e6, 500000);
  EXPECT_TRUE(beaker.movable);
  EXPECT_EQ(beaker.line, 11);

  const shizuku::ContainerDesc& glass = desc->containers[1];
  EXPECT_STREQ(glass.name, "glass");
  EXPECT_EQ(glass.shape, Shape::kFrustum);
  EXPECT_EQ(glass.radius_bottom.e6, 3000000);
  EXPECT_EQ(glass.radius_top.e6, 4500000);
  EXPECT_EQ(glass.height.e6, 12000000);
  EXPECT_EQ(glass.wall.e6, 200000);  // default
  EXPECT_EQ(glass.position.y.e6, 6000000);
  EXPECT_FALSE(glass.movable);
  EXPECT_EQ(glass.track_count, 0);

  const shizuku::ContainerDesc& tank = desc->containers[2];
  EXPECT_EQ(tank.shape, Shape::kBox);
  EXPECT_EQ(tank.size.x.e6, 30000000);
  EXPECT_EQ(tank.size.y.e6, 15000000);
  EXPECT_EQ(tank.size.z.e6, 20000000);
  EXPECT_EQ(tank.height.e6, 15000000);  // a box's height is its size's y
  EXPECT_EQ(tank.position.x.e6, 40000000);

  const shizuku::ContainerDesc& flask = desc->containers[3];
  EXPECT_STREQ(flask.name, "flask");
  EXPECT_EQ(flask.shape, Shape::kProfile);
  ASSERT_EQ(flask.profile_count, 4);
  const int64_t z[] = {0, 6000000, 10000000, 16000000};
  const int64_t r[] = {5000000, 5000000, 1500000, 1500000};
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(flask.profile_z[i].e6, z[i]);
    EXPECT_EQ(flask.profile_r[i].e6, r[i]);
  }
  EXPECT_EQ(flask.height.e6, 16000000);  // the last z
  EXPECT_EQ(flask.position.y.e6, 8000000);

  ASSERT_EQ(desc->source_count, 1);
  const shizuku::SourceDesc& tap = desc->sources[0];
  EXPECT_STREQ(tap.name, "tap");
  EXPECT_EQ(tap.position.x.e6, 25000000);
  EXPECT_EQ(tap.position.y.e6, 30000000);
  EXPECT_EQ(tap.rate.e6, 60000000);
  EXPECT_EQ(tap.velocity.y.e6, 0);
  EXPECT_EQ(tap.color.a.e6, 400000);
  ASSERT_TRUE(tap.has_open);
  ASSERT_EQ(tap.open_count, 2);
  EXPECT_EQ(tap.open[0].from.e6, 0);
  EXPECT_EQ(tap.open[0].to.e6, 4000000);
  EXPECT_EQ(tap.open[1].from.e6, 6000000);
  EXPECT_EQ(tap.open[1].to.e6, 9000000);

  ASSERT_EQ(desc->track_key_count, 4);
  EXPECT_EQ(beaker.track_first, 0);
  EXPECT_EQ(beaker.track_count, 4);
  const shizuku::TrackKey& last = desc->track_keys[3];
  EXPECT_EQ(last.t.e6, 6000000);
  EXPECT_EQ(last.position.x.e6, 6000000);
  EXPECT_EQ(last.position.y.e6, 20000000);
  EXPECT_EQ(last.theta.e6, 110000000);
  EXPECT_EQ(last.phi.e6, 0);
  EXPECT_EQ(last.psi.e6, 0);
  EXPECT_EQ(desc->track_keys[1].position.y.e6, 12000000);
}

TEST_F(SceneTest, CrlfAndByteOrderMarkReadLikeLf) {
  ASSERT_TRUE(Parse(kContractExample)) << status.message;
  auto lf = std::make_unique<SceneDesc>(*desc);
  std::string crlf = "\xEF\xBB\xBF";
  for (const char* p = kContractExample; *p != 0; ++p) {
    if (*p == '\n') crlf += '\r';
    crlf += *p;
  }
  ASSERT_TRUE(Parse(crlf)) << status.message;
  EXPECT_EQ(std::memcmp(lf.get(), desc.get(), sizeof(SceneDesc)), 0);
  // An error's line number counts CRLF lines the same way.
  ExpectError("[container cup]\r\nshape = cylinder\r\nradius = 300\r\n", SceneError::kOutOfRange, 3,
              "radius");
}

TEST_F(SceneTest, CommentsAtEndOfLine) {
  ASSERT_TRUE(
      Parse("# a scene\n"
            "   # indented comment\n"
            "[scene]# right after the header\n"
            "name = commented#no space\n"
            "[container cup]   # a cup\n"
            "shape = cylinder  # its shape\n"
            "radius = 3 # cm\n"
            "height = 5\t# cm, after a tab\n"
            "position = 0 5.2 0 # C\n"
            "movable = yes # carried\n"
            "#\n"
            "[track cup] # motion\n"
            "0 0 5.2 0 0 0 0   # first key\n"
            "1 0 9 0 0 0 0#second key\n"))
      << status.message;
  EXPECT_STREQ(desc->name, "commented");
  ASSERT_EQ(desc->container_count, 1);
  EXPECT_EQ(desc->containers[0].radius.e6, 3 * kE6);
  EXPECT_EQ(desc->containers[0].height.e6, 5 * kE6);
  EXPECT_EQ(desc->containers[0].track_count, 2);
  EXPECT_EQ(desc->track_keys[1].position.y.e6, 9 * kE6);
}

// ---- Defaults -----------------------------------------------------------------------------

TEST_F(SceneTest, DefaultsApply) {
  ASSERT_TRUE(Parse(std::string(kCup) + "[source tap]\n"
                                        "position = 0 20 0\n"
                                        "rate = 10\n",
                    "foo/bar/my-scene.txt"))
      << status.message;
  EXPECT_STREQ(desc->name, "my-scene");
  EXPECT_EQ(desc->step_hz, 60);
  EXPECT_EQ(desc->gravity.x.e6, 0);
  EXPECT_EQ(desc->gravity.y.e6, -980665000);
  EXPECT_EQ(desc->gravity.z.e6, 0);
  EXPECT_EQ(desc->ground_y.e6, 0);
  EXPECT_EQ(desc->seed, 1u);
  EXPECT_EQ(desc->duration.e6, 10 * kE6);
  EXPECT_EQ(desc->model, shizuku::ModelKind::kKey);
  EXPECT_EQ(desc->features, 0u);
  EXPECT_EQ(desc->wave_grid, shizuku::kWaveGridDefault);
  EXPECT_EQ(desc->rod_count, 0);
  const shizuku::ContainerDesc& cup = desc->containers[0];
  EXPECT_EQ(cup.wall.e6, 200000);
  EXPECT_EQ(cup.theta.e6, 0);
  EXPECT_EQ(cup.phi.e6, 0);
  EXPECT_EQ(cup.heading.e6, 0);
  EXPECT_EQ(cup.volume_ul, 0);
  EXPECT_EQ(cup.color.r.e6, 800000);
  EXPECT_EQ(cup.color.g.e6, 900000);
  EXPECT_EQ(cup.color.b.e6, 1000000);
  EXPECT_EQ(cup.color.a.e6, 350000);
  EXPECT_FALSE(cup.movable);
  EXPECT_EQ(cup.track_count, 0);
  EXPECT_EQ(desc->track_key_count, 0);
  const shizuku::SourceDesc& tap = desc->sources[0];
  EXPECT_EQ(tap.velocity.x.e6, 0);
  EXPECT_EQ(tap.velocity.y.e6, 0);
  EXPECT_EQ(tap.velocity.z.e6, 0);
  EXPECT_EQ(tap.color.a.e6, 350000);
  EXPECT_FALSE(tap.has_open);
  EXPECT_EQ(tap.open_count, 0);
}

TEST_F(SceneTest, NameFromFileStem) {
  const struct {
    const char* file;
    const char* name;
  } cases[] = {
      {"foo/bar/my-scene.txt", "my-scene"},
      {"my-scene", "my-scene"},
      {"C:\\scenes\\lab2.ini", "lab2"},
      {"a.b.c", "scene"},           // the stem "a.b" is not a name
      {"dir/.hidden", "scene"},     // nor ".hidden"
      {"with space.txt", "scene"},  // nor "with space"
      {"", "scene"},
      {"x/0123456789012345678901234567890.txt", "0123456789012345678901234567890"},  // 31
      {"x/01234567890123456789012345678901.txt", "scene"},                           // 32
  };
  for (const auto& c : cases) {
    ASSERT_TRUE(Parse("", c.file)) << status.message;
    EXPECT_STREQ(desc->name, c.name) << c.file;
  }
  ASSERT_TRUE(shizuku::Scene_Parse("", 0, nullptr, desc.get(), &status));
  EXPECT_STREQ(desc->name, "scene");
  ASSERT_TRUE(Parse("[scene]\nname = given\n", "stem.txt"));
  EXPECT_STREQ(desc->name, "given");
}

TEST_F(SceneTest, EmptyAndNullInputs) {
  EXPECT_TRUE(Parse(""));
  EXPECT_EQ(status.code, SceneError::kOk);
  EXPECT_EQ(desc->container_count, 0);
  EXPECT_TRUE(Parse("\n\n   \n# nothing\n"));
  EXPECT_TRUE(shizuku::Scene_Parse(nullptr, 0, "f.txt", desc.get(), &status));
  const std::string text = kCup;
  EXPECT_TRUE(shizuku::Scene_Parse(text.data(), text.size(), "f.txt", desc.get(), nullptr));
  EXPECT_FALSE(shizuku::Scene_Parse(text.data(), text.size(), "f.txt", nullptr, &status));
  // Only `length` bytes are read: without its last newline the cup is still whole, but cut
  // inside "position = 0 5.2 0" it has too few numbers.
  EXPECT_TRUE(shizuku::Scene_Parse(text.data(), text.size() - 1, "f.txt", desc.get(), &status))
      << status.message;
  EXPECT_FALSE(shizuku::Scene_Parse(text.data(), text.size() - 5, "f.txt", desc.get(), &status));
  EXPECT_EQ(status.code, SceneError::kBadNumber);
}

// ---- Numbers ------------------------------------------------------------------------------

TEST_F(SceneTest, NumbersParseToMicroUnits) {
  const struct {
    const char* text;
    int64_t e6;
  } good[] = {
      {"1.5", 1500000},
      {"-0.25", -250000},
      {"+3", 3000000},
      {"1e-3", 1000},
      {"2.5E2", 250000000},
      {".5", 500000},
      {"5.", 5000000},
      {"-.5", -500000},
      {"1.0000005", 1000001},  // half away from zero
      {"-1.0000005", -1000001},
      {"1.00000049999", 1000000},
      {"0.0000005", 1},
      {"0.00000049", 0},
      {"0", 0},
      {"-0", 0},
      {"0e999", 0},
      {"1e-999", 0},
      {"000012.50", 12500000},
      {"1E+2", 100000000},
      {"12e-1", 1200000},
      {"0.49999999999999999999999999", 500000},
      {"123456789012345678901234e-21", 123456789},  // more digits than 64 bits hold
      {"99999.9999995", 100000000000},
      {"-100000", -100000000000},
      {"1000000e-1", 100000000000},
  };
  for (const auto& c : good) {
    int64_t e6 = 0;
    EXPECT_TRUE(ParseNumber(c.text, &e6)) << c.text << ": " << status.message;
    EXPECT_EQ(e6, c.e6) << c.text;
  }
  const char* bad[] = {"1.2.3", "abc",  "-",   "+",     ".",   "e5",  "1e",    "1e+", "0x10",
                       "1,5",   "1..2", "--1", "1e5.5", "inf", "nan", "1_000", "1e-", "5f"};
  for (const char* text : bad) {
    int64_t e6 = 0;
    EXPECT_FALSE(ParseNumber(text, &e6)) << text;
    EXPECT_EQ(status.code, SceneError::kBadNumber) << text << ": " << status.message;
    EXPECT_STREQ(status.key, "gravity");
  }
  const char* huge[] = {"1e999",          "-1e999", "99999999999999999999999",
                        "100000.0000005", "1e20",   "-100000.000001"};
  for (const char* text : huge) {
    int64_t e6 = 0;
    EXPECT_FALSE(ParseNumber(text, &e6)) << text;
    EXPECT_EQ(status.code, SceneError::kOutOfRange) << text << ": " << status.message;
  }
  // Rounding comes before the range check: 100000.0000004 is 100000.
  int64_t e6 = 0;
  EXPECT_TRUE(ParseNumber("100000.0000004", &e6)) << status.message;
  EXPECT_EQ(e6, 100000 * kE6);
}

TEST_F(SceneTest, WholeNumbers) {
  ASSERT_TRUE(Parse("[scene]\nseed = 4294967295\nstep_hz = 2.4e2\n")) << status.message;
  EXPECT_EQ(desc->seed, 4294967295u);
  EXPECT_EQ(desc->step_hz, 240);
  ASSERT_TRUE(Parse("[scene]\nseed = 0\nstep_hz = 30\n")) << status.message;
  EXPECT_EQ(desc->seed, 0u);
  EXPECT_EQ(desc->step_hz, 30);
  ExpectError("[scene]\nseed = 4294967296\n", SceneError::kOutOfRange, 2, "seed");
  ExpectError("[scene]\nseed = -1\n", SceneError::kOutOfRange, 2, "seed");
  ExpectError("[scene]\nstep_hz = 29\n", SceneError::kOutOfRange, 2, "step_hz");
  ExpectError("[scene]\nstep_hz = 241\n", SceneError::kOutOfRange, 2, "step_hz");
  ExpectError("[scene]\nstep_hz = 60.5\n", SceneError::kBadNumber, 2, "step_hz");
}

TEST_F(SceneTest, VolumeInMicrolitres) {
  ASSERT_TRUE(Parse(std::string(kCup) + "volume = 100.0005\n")) << status.message;
  EXPECT_EQ(desc->containers[0].volume_ul, 100001);  // 100000.5 µL, half away from zero
  ASSERT_TRUE(Parse(std::string(kCup) + "volume = 0.0004\n")) << status.message;
  EXPECT_EQ(desc->containers[0].volume_ul, 0);
  ASSERT_TRUE(Parse(std::string(kCup) + "volume = 12.345\n")) << status.message;
  EXPECT_EQ(desc->containers[0].volume_ul, 12345);
}

TEST_F(SceneTest, WordsAndLists) {
  ASSERT_TRUE(Parse("[scene]\nmodel = conventional\nfeatures = vortex flows splash vortex\n"));
  EXPECT_EQ(desc->model, shizuku::ModelKind::kConventional);
  EXPECT_EQ(desc->features,
            shizuku::kFeatureVortex | shizuku::kFeatureFlows | shizuku::kFeatureSplash);
  ASSERT_TRUE(Parse("[scene]\nfeatures = none\n"));
  EXPECT_EQ(desc->features, 0u);
  ASSERT_TRUE(Parse("[scene]\nfeatures =\n"));
  EXPECT_EQ(desc->features, 0u);
  const struct {
    const char* word;
    bool movable;
  } booleans[] = {{"yes", true}, {"true", true},   {"1", true},
                  {"no", false}, {"false", false}, {"0", false}};
  for (const auto& b : booleans) {
    ASSERT_TRUE(Parse(std::string(kCup) + "movable = " + b.word + "\n")) << status.message;
    EXPECT_EQ(desc->containers[0].movable, b.movable) << b.word;
  }
  ASSERT_TRUE(Parse("[source s]\nposition = 0 0 0\nrate = 1\nopen = 0-4 4-4.5 1.5e1-16 20-86400\n"))
      << status.message;
  const shizuku::SourceDesc& s = desc->sources[0];
  ASSERT_EQ(s.open_count, 4);
  EXPECT_EQ(s.open[1].from.e6, 4000000);  // touching the interval before is not overlapping
  EXPECT_EQ(s.open[1].to.e6, 4500000);
  EXPECT_EQ(s.open[2].from.e6, 15000000);
  EXPECT_EQ(s.open[3].to.e6, 86400 * kE6);
  ASSERT_TRUE(Parse("[source s]\nposition = 0 0 0\nrate = 1\nopen = 1e-3-1 1.5-2.25\n"))
      << status.message;  // the dash of an exponent is not the interval's
  ASSERT_EQ(desc->sources[0].open_count, 2);
  EXPECT_EQ(desc->sources[0].open[0].from.e6, 1000);
  EXPECT_EQ(desc->sources[0].open[0].to.e6, 1000000);
  EXPECT_EQ(desc->sources[0].open[1].from.e6, 1500000);
  EXPECT_EQ(desc->sources[0].open[1].to.e6, 2250000);
}

TEST_F(SceneTest, ShapesAndCapacities) {
  // Capacities are exact to the µL: pi 3^2 5 mL = 141371.67 µL; a frustum of radii 3 and 4.5
  // and height 12 holds 537212.34 µL; the contract's flask 659210.86 µL; a box 2048 mL.
  EXPECT_TRUE(Parse(std::string(kCup) + "volume = 141.372\n")) << status.message;
  ExpectError(std::string(kCup) + "volume = 141.373\n", SceneError::kOverfull, 6, "volume");
  const std::string glass =
      "[container glass]\nshape = frustum\nradius_top = 4.5\nheight = 12\nradius_bottom = 3\n"
      "position = 0 6.2 0\n";
  EXPECT_TRUE(Parse(glass + "volume = 537.212\n")) << status.message;
  ExpectError(glass + "volume = 537.213\n", SceneError::kOverfull, 7, "volume");
  const std::string flask =
      "[container flask]\nshape = profile\nprofile = 0 5, 6 5, 10 1.5, 16 1.5\n"
      "position = 0 8 0\n";
  EXPECT_TRUE(Parse(flask + "volume = 659.211\n")) << status.message;
  ExpectError(flask + "volume = 659.212\n", SceneError::kOverfull, 5, "volume");
  const std::string box = "[container box]\nshape = box\nsize = 16 8 16\nposition = 0 4.5 0\n";
  EXPECT_TRUE(Parse(box + "volume = 2048\n")) << status.message;
  ExpectError(box + "volume = 2048.001\n", SceneError::kOverfull, 5, "volume");

  // The 2000 L limit (a particle holds at most 2^31 uL), on the line of the dimension given
  // last. (Up to 30 L a container measures itself in cm; above, in a coarser unit.)
  EXPECT_TRUE(Parse("[container t]\nshape = box\nsize = 200 200 50\nposition = 0 20 0\n"))
      << status.message;
  ExpectError("[container t]\nshape = box\nsize = 200 200 50.001\nposition = 0 20 0\n",
              SceneError::kOutOfRange, 3, "size");
  EXPECT_NE(std::string(status.message).find("container holds more than 2000 L"), std::string::npos)
      << status.message;
  ExpectError("[container t]\nshape = cylinder\nradius = 200\nheight = 200\nposition = 0 0 0\n",
              SceneError::kOutOfRange, 4, "height");
  ExpectError("[container t]\nshape = profile\nposition = 0 0 0\nprofile = 0 200, 200 200\n",
              SceneError::kOutOfRange, 4, "profile");

  // The largest profile; its height is the last z.
  std::string many = "[container p]\nshape = profile\nposition = 0 0 0\nprofile = 0 1";
  for (int i = 1; i < shizuku::kMaxProfilePoints; ++i) many += ", " + std::to_string(i) + " 1";
  ASSERT_TRUE(Parse(many + "\n")) << status.message;
  EXPECT_EQ(desc->containers[0].profile_count, shizuku::kMaxProfilePoints);
  EXPECT_EQ(desc->containers[0].height.e6, (shizuku::kMaxProfilePoints - 1) * kE6);
  // Keys may come in any order; tilt and heading are read as theta phi and psi.
  ASSERT_TRUE(
      Parse("[container c]\nposition = 1 2 3\ntilt = 10 -20\nheading = 30\n"
            "height = 4\nradius = 2\nshape = cylinder\n"))
      << status.message;
  EXPECT_EQ(desc->containers[0].theta.e6, 10 * kE6);
  EXPECT_EQ(desc->containers[0].phi.e6, -20 * kE6);
  EXPECT_EQ(desc->containers[0].heading.e6, 30 * kE6);
  EXPECT_EQ(desc->containers[0].position.z.e6, 3 * kE6);
}

TEST_F(SceneTest, TracksBindToTheirContainers) {
  ASSERT_TRUE(
      Parse("[track b]\n"
            "0 1 2 3 4 5 6\n"
            "[container a]\nshape = box\nsize = 1 1 1\nposition = 0 0 0\nmovable = yes\n"
            "[track a]\n"
            "0 0 0 0 0 0 0\n"
            "0.5 0 0 0 0 0 0\n"
            "1 0 0 0 -360 360 0\n"
            "[container b]\nshape = box\nsize = 1 1 1\nposition = 0 0 0\nmovable = 1\n"))
      << status.message;
  ASSERT_EQ(desc->track_key_count, 4);
  const shizuku::ContainerDesc* a = Container("a");
  const shizuku::ContainerDesc* b = Container("b");
  EXPECT_EQ(b->track_first, 0);
  EXPECT_EQ(b->track_count, 1);
  EXPECT_EQ(a->track_first, 1);
  EXPECT_EQ(a->track_count, 3);
  EXPECT_EQ(desc->track_keys[0].psi.e6, 6 * kE6);
  EXPECT_EQ(desc->track_keys[0].position.z.e6, 3 * kE6);
  EXPECT_EQ(desc->track_keys[3].theta.e6, -360 * kE6);
  EXPECT_EQ(desc->track_keys[3].phi.e6, 360 * kE6);

  std::string full = std::string(kCup) + "movable = yes\n[track cup]\n";
  for (int i = 0; i < shizuku::kMaxTrackKeys; ++i) full += std::to_string(i) + " 0 0 0 0 0 0\n";
  ASSERT_TRUE(Parse(full)) << status.message;
  EXPECT_EQ(desc->containers[0].track_count, shizuku::kMaxTrackKeys);
}

// ---- Rods and the wave grid ----------------------------------------------------------------

// A rod with every key, lines 1-7.
const char kRod[] =
    "[rod stirrer]\n"         // 1
    "radius = 0.4\n"          // 2
    "length = 20\n"           // 3
    "position = 1 12 -2.5\n"  // 4
    "tilt = 15 -30\n"         // 5
    "heading = 90\n"          // 6
    "movable = yes\n";        // 7

TEST_F(SceneTest, RodParsesWithAllKeys) {
  ASSERT_TRUE(Parse(std::string(kCup) + kRod)) << status.message;
  ASSERT_EQ(desc->rod_count, 1);
  ASSERT_EQ(desc->container_count, 1);
  const shizuku::RodDesc* rod = Rod("stirrer");
  ASSERT_NE(rod, nullptr);
  EXPECT_EQ(rod->radius.e6, 400000);
  EXPECT_EQ(rod->length.e6, 20 * kE6);
  EXPECT_EQ(rod->position.x.e6, 1 * kE6);
  EXPECT_EQ(rod->position.y.e6, 12 * kE6);
  EXPECT_EQ(rod->position.z.e6, -2500000);
  EXPECT_EQ(rod->theta.e6, 15 * kE6);
  EXPECT_EQ(rod->phi.e6, -30 * kE6);
  EXPECT_EQ(rod->heading.e6, 90 * kE6);
  EXPECT_TRUE(rod->movable);
  EXPECT_EQ(rod->track_count, 0);
  EXPECT_EQ(rod->line, 6);
  // The rod's section ended the cup's: the cup is unchanged.
  EXPECT_EQ(desc->containers[0].radius.e6, 3 * kE6);
}

TEST_F(SceneTest, RodDefaults) {
  ASSERT_TRUE(Parse("[rod r]\nradius = 0.05\nlength = 0.1\nposition = 0 0 0\n")) << status.message;
  ASSERT_EQ(desc->rod_count, 1);
  const shizuku::RodDesc& rod = desc->rods[0];
  EXPECT_STREQ(rod.name, "r");
  EXPECT_EQ(rod.radius.e6, kE6 / 20);
  EXPECT_EQ(rod.length.e6, kE6 / 10);
  EXPECT_EQ(rod.theta.e6, 0);
  EXPECT_EQ(rod.phi.e6, 0);
  EXPECT_EQ(rod.heading.e6, 0);
  EXPECT_FALSE(rod.movable);
  EXPECT_EQ(rod.track_first, 0);
  EXPECT_EQ(rod.track_count, 0);
  EXPECT_EQ(desc->container_count, 0);
  // The upper ends of the ranges, and movable's other words.
  ASSERT_TRUE(
      Parse("[rod r]\nradius = 20\nlength = 200\nposition = -10000 10000 0\nmovable = 1\n"
            "[rod s]\nradius = 1\nlength = 1\nposition = 0 0 0\nmovable = false\n"))
      << status.message;
  ASSERT_EQ(desc->rod_count, 2);
  EXPECT_TRUE(Rod("r")->movable);
  EXPECT_FALSE(Rod("s")->movable);
}

TEST_F(SceneTest, ErrorRodMissingKey) {
  ExpectError("[rod r]\nlength = 10\nposition = 0 0 0\n", SceneError::kMissingKey, 1, "radius");
  ExpectError("[scene]\n[rod r]\nradius = 1\nposition = 0 0 0\n[scene]\n", SceneError::kMissingKey,
              2, "length");
  ExpectError("[rod r]\nradius = 1\nlength = 10\n" + std::string(kCup), SceneError::kMissingKey, 1,
              "position");
  EXPECT_STREQ(status.message,
               "file.txt:1: [rod r] position: missing required key (a rod needs position = x y "
               "z, the centre of its axis)");
}

TEST_F(SceneTest, ErrorRodOutOfRange) {
  ExpectError("[rod r]\nradius = 0.04\n", SceneError::kOutOfRange, 2, "radius");
  EXPECT_STREQ(status.message, "file.txt:2: [rod r] radius: value out of range (0.05..20)");
  ExpectError("[rod r]\nradius = 20.5\n", SceneError::kOutOfRange, 2, "radius");
  ExpectError("[rod r]\nlength = 0.09\n", SceneError::kOutOfRange, 2, "length");
  ExpectError("[rod r]\nlength = 201\n", SceneError::kOutOfRange, 2, "length");
  ExpectError("[rod r]\nposition = 0 0 -10001\n", SceneError::kOutOfRange, 2, "position");
  EXPECT_NE(std::string(status.message).find("z is -10001"), std::string::npos) << status.message;
  ExpectError("[rod r]\ntilt = 361 0\n", SceneError::kOutOfRange, 2, "tilt");
  ExpectError("[rod r]\nheading = -360.5\n", SceneError::kOutOfRange, 2, "heading");
  // And the other errors of a value, as in any section.
  ExpectError("[rod r]\nradius = thin\n", SceneError::kBadNumber, 2, "radius");
  ExpectError("[rod r]\nposition = 0 0\n", SceneError::kBadNumber, 2, "position");
  ExpectError("[rod r]\nmovable = maybe\n", SceneError::kBadWord, 2, "movable");
  ExpectError("[rod r]\nradius = 1\nradius = 2\n", SceneError::kDuplicateKey, 3, "radius");
  ExpectError("[rod r]\nshape = cylinder\n", SceneError::kUnknownKey, 2, "shape");
  EXPECT_NE(std::string(status.message).find("radius length position tilt heading movable"),
            std::string::npos)
      << status.message;
  ExpectError("[rod r]\nlenght = 3\n", SceneError::kUnknownKey, 2, "lenght");
  EXPECT_NE(std::string(status.message).find("did you mean length?"), std::string::npos)
      << status.message;
  ExpectError("[rod]\n", SceneError::kBadName, 1, "rod");
  ExpectError("[rod a b]\n", SceneError::kBadName, 1, "rod");
}

TEST_F(SceneTest, ErrorTooManyRods) {
  std::string rods;
  for (int i = 0; i < shizuku::kMaxRods; ++i) {
    rods += "[rod r" + std::to_string(i) + "]\nradius = 1\nlength = 10\nposition = 0 0 0\n";
  }
  ASSERT_TRUE(Parse(rods)) << status.message;
  EXPECT_EQ(desc->rod_count, shizuku::kMaxRods);
  ExpectError(rods + "[rod extra]\n", SceneError::kTooMany, 4 * shizuku::kMaxRods + 1, "rod");
  EXPECT_NE(
      std::string(status.message).find("at most " + std::to_string(shizuku::kMaxRods) + " rods"),
      std::string::npos)
      << status.message;
}

TEST_F(SceneTest, ErrorRodDuplicateName) {
  // A rod after a container of its name, and a container after a rod.
  ExpectError(std::string(kCup) + "[rod cup]\nradius = 1\n", SceneError::kDuplicateName, 6, "rod");
  EXPECT_NE(std::string(status.message).find("[container cup] is on line 1"), std::string::npos)
      << status.message;
  ExpectError("[rod cup]\nradius = 1\nlength = 10\nposition = 0 0 0\n" + std::string(kCup),
              SceneError::kDuplicateName, 5, "container");
  EXPECT_NE(std::string(status.message).find("[rod cup] is on line 1"), std::string::npos)
      << status.message;
  ExpectError(
      "[rod s]\nradius = 1\nlength = 10\nposition = 0 0 0\n"
      "[source s]\nposition = 0 0 0\nrate = 1\n",
      SceneError::kDuplicateName, 5, "source");
  ExpectError("[source s]\nposition = 0 0 0\nrate = 1\n[rod s]\n", SceneError::kDuplicateName, 4,
              "rod");
  ExpectError("[rod r]\nradius = 1\nlength = 10\nposition = 0 0 0\n[rod r]\n",
              SceneError::kDuplicateName, 5, "rod");
  // A rod has at most one track, like a container.
  ExpectError(std::string(kRod) + "[track stirrer]\n0 0 0 0 0 0 0\n[track stirrer]\n",
              SceneError::kDuplicateName, 10, "track");
}

TEST_F(SceneTest, TrackBindsToARod) {
  ASSERT_TRUE(
      Parse("[track stirrer]\n"
            "0 1 12 -2.5 0 0 0\n"
            "2 3 12 -2.5 0 0 360\n"
            "[container cup]\nshape = box\nsize = 1 1 1\nposition = 0 0 0\nmovable = yes\n"
            "[track cup]\n"
            "0 0 0 0 0 0 0\n" +
            std::string(kRod)))
      << status.message;
  ASSERT_EQ(desc->track_key_count, 3);
  const shizuku::RodDesc* rod = Rod("stirrer");
  ASSERT_NE(rod, nullptr);
  EXPECT_EQ(rod->track_first, 0);
  EXPECT_EQ(rod->track_count, 2);
  EXPECT_EQ(desc->track_keys[1].position.x.e6, 3 * kE6);
  EXPECT_EQ(desc->track_keys[1].psi.e6, 360 * kE6);
  const shizuku::ContainerDesc* cup = Container("cup");
  EXPECT_EQ(cup->track_first, 2);
  EXPECT_EQ(cup->track_count, 1);

  // Every container and every rod with a track of its own.
  std::string all;
  for (int i = 0; i < shizuku::kMaxContainers; ++i) {
    const std::string n = "c" + std::to_string(i);
    all += "[container " + n + "]\nshape = box\nsize = 1 1 1\nposition = 0 0 0\nmovable = yes\n";
    all += "[track " + n + "]\n0 0 0 0 0 0 0\n";
  }
  for (int i = 0; i < shizuku::kMaxRods; ++i) {
    const std::string n = "r" + std::to_string(i);
    all += "[rod " + n + "]\nradius = 1\nlength = 10\nposition = 0 0 0\nmovable = yes\n";
    all += "[track " + n + "]\n0 0 0 0 0 0 0\n1 0 1 0 0 0 0\n";
  }
  ASSERT_TRUE(Parse(all)) << status.message;
  for (int i = 0; i < shizuku::kMaxRods; ++i) {
    EXPECT_EQ(desc->rods[i].track_first, shizuku::kMaxContainers + 2 * i);
    EXPECT_EQ(desc->rods[i].track_count, 2);
  }
}

TEST_F(SceneTest, ErrorTrackOnNonMovableRod) {
  const std::string rod = "[rod stirrer]\nradius = 0.4\nlength = 20\nposition = 0 10 0\n";
  ExpectError(rod + "[track stirrer]\n0 0 10 0 0 0 0\n", SceneError::kTrackNotMovable, 5, "track");
  EXPECT_STREQ(status.message,
               "file.txt:5: [track stirrer] track on a container without movable = yes (add "
               "movable = yes to [rod stirrer] on line 1)");
  ExpectError(std::string(kCup) + rod + "movable = no\n[track stirrer]\n0 0 10 0 0 0 0\n",
              SceneError::kTrackNotMovable, 11, "track");
  EXPECT_NE(std::string(status.message).find("[rod stirrer] on line 6"), std::string::npos)
      << status.message;
  // A track naming neither a container nor a rod lists both.
  ExpectError(std::string(kCup) + rod + "[track spoon]\n0 0 10 0 0 0 0\n",
              SceneError::kTrackUnknownContainer, 10, "track");
  EXPECT_NE(std::string(status.message).find("containers: cup; rods: stirrer"), std::string::npos)
      << status.message;
}

TEST_F(SceneTest, WaveGrid) {
  ASSERT_TRUE(Parse("[scene]\nfeatures = waves\n")) << status.message;
  EXPECT_EQ(desc->wave_grid, shizuku::kWaveGridDefault);
  EXPECT_EQ(desc->wave_grid, 16);
  for (int n : {shizuku::kWaveGridMin, 12, shizuku::kWaveGridMax}) {
    ASSERT_TRUE(Parse("[scene]\nfeatures = vortex\nwave_grid = " + std::to_string(n) + "\n"))
        << status.message;
    EXPECT_EQ(desc->wave_grid, n);
  }
  ASSERT_TRUE(Parse("[scene]\nwave_grid = 2.4e1\n")) << status.message;  // a whole number
  EXPECT_EQ(desc->wave_grid, 24);
  // A later parse starts again from the default.
  ASSERT_TRUE(Parse("")) << status.message;
  EXPECT_EQ(desc->wave_grid, shizuku::kWaveGridDefault);

  ExpectError("[scene]\nwave_grid = 7\n", SceneError::kOutOfRange, 2, "wave_grid");
  EXPECT_STREQ(status.message, "file.txt:2: [scene] wave_grid: value out of range (8..32)");
  ExpectError("[scene]\nwave_grid = 33\n", SceneError::kOutOfRange, 2, "wave_grid");
  ExpectError("[scene]\nwave_grid = -16\n", SceneError::kOutOfRange, 2, "wave_grid");
  ExpectError("[scene]\nwave_grid = 1e30\n", SceneError::kOutOfRange, 2, "wave_grid");
  ExpectError("[scene]\nwave_grid = 16.5\n", SceneError::kBadNumber, 2, "wave_grid");
  EXPECT_NE(std::string(status.message).find("16.5 is not a whole number"), std::string::npos)
      << status.message;
  ExpectError("[scene]\nwave_grid = fine\n", SceneError::kBadNumber, 2, "wave_grid");
  ExpectError("[scene]\nwave_grid = 16 16\n", SceneError::kBadNumber, 2, "wave_grid");
  ExpectError("[scene]\nwave_grid =\n", SceneError::kBadNumber, 2, "wave_grid");
  ExpectError("[scene]\nwave_grid = 16\nwave_grid = 16\n", SceneError::kDuplicateKey, 3,
              "wave_grid");
  ExpectError("[container c]\nwave_grid = 16\n", SceneError::kUnknownKey, 2, "wave_grid");
}

// ---- One test per error -------------------------------------------------------------------

TEST_F(SceneTest, ErrorSyntax) {
  ExpectError(std::string(kCup) + "radius 3\n", SceneError::kSyntax, 6, "");
  ExpectError("radius = 3\n[container cup]\n", SceneError::kSyntax, 1, "radius");
  ExpectError("\n# comment\nhello\n", SceneError::kSyntax, 3, "");
  ExpectError("[container cup\n", SceneError::kSyntax, 1, "");
  ExpectError("[container cup] x\n", SceneError::kSyntax, 1, "");
  ExpectError("[scene lab]\n", SceneError::kSyntax, 1, "scene");
  ExpectError(std::string(kCup) + "= 5\n", SceneError::kSyntax, 6, "");
  ExpectError(std::string(kCup) + "max volume = 5\n", SceneError::kSyntax, 6, "");
  ExpectError(std::string(kCup) + "movable = yes\n[track cup]\n0 0 0 0 0 0 0\nspeed = 2\n",
              SceneError::kSyntax, 9, "");
  EXPECT_NE(std::string(status.message).find("not key = value"), std::string::npos);
}

TEST_F(SceneTest, ErrorLineTooLong) {
  const std::string ok_line = "# " + std::string(1021, 'x');  // 1023 bytes
  EXPECT_TRUE(Parse("[scene]\n" + ok_line + "\r\n" + ok_line)) << status.message;
  ExpectError("[scene]\nname = a\n" + ok_line + "x\n", SceneError::kLineTooLong, 3, "");
  EXPECT_NE(std::string(status.message).find("1024 bytes"), std::string::npos);
}

TEST_F(SceneTest, ErrorUnknownSection) {
  ExpectError("[scene]\n\n[cylinder cup]\n", SceneError::kUnknownSection, 3, "cylinder");
  ExpectError("[contaner cup]\n", SceneError::kUnknownSection, 1, "contaner");
  EXPECT_NE(std::string(status.message).find("did you mean [container]"), std::string::npos)
      << status.message;
  ExpectError("[]\n", SceneError::kUnknownSection, 1, "");
  EXPECT_NE(std::string(status.message).find("[rod NAME]"), std::string::npos) << status.message;
  ExpectError("[rood stirrer]\n", SceneError::kUnknownSection, 1, "rood");
  EXPECT_NE(std::string(status.message).find("did you mean [rod]"), std::string::npos)
      << status.message;
}

TEST_F(SceneTest, ErrorUnknownKey) {
  ExpectError(std::string(kCup) + "radiuss = 3\n", SceneError::kUnknownKey, 6, "radiuss");
  EXPECT_NE(std::string(status.message).find("did you mean radius?"), std::string::npos)
      << status.message;
  ExpectError("[scene]\nfps = 60\n", SceneError::kUnknownKey, 2, "fps");
  ExpectError("[source s]\nradius = 1\n", SceneError::kUnknownKey, 2, "radius");
  // A dimension that is not the shape's.
  ExpectError("[container b]\nshape = box\nsize = 1 1 1\nradius = 1\nposition = 0 0 0\n",
              SceneError::kUnknownKey, 4, "radius");
  ExpectError("[container b]\nradius = 1\nshape = box\nsize = 1 1 1\nposition = 0 0 0\n",
              SceneError::kUnknownKey, 2, "radius");
  // ... as soon as the shape is known, before any later error of the section.
  ExpectError("[container b]\nradius = 1\nshape = box\nfoo = 1\n", SceneError::kUnknownKey, 2,
              "radius");
  ExpectError(
      "[container f]\nshape = profile\nprofile = 0 1, 2 1\nheight = 2\n"
      "position = 0 0 0\n",
      SceneError::kUnknownKey, 4, "height");
  EXPECT_NE(std::string(status.message).find("given by the profile"), std::string::npos)
      << status.message;
}

TEST_F(SceneTest, ErrorMissingKey) {
  ExpectError("[scene]\n[container cup]\nshape = cylinder\nradius = 3\nposition = 0 0 0\n",
              SceneError::kMissingKey, 2, "height");
  ExpectError("[container cup]\nradius = 3\nheight = 3\nposition = 0 0 0\n[scene]\n",
              SceneError::kMissingKey, 1, "shape");
  ExpectError("[container cup]\nshape = frustum\nradius_bottom = 3\nheight = 3\n",
              SceneError::kMissingKey, 1, "radius_top");
  ExpectError("[container cup]\nshape = box\nsize = 1 1 1\n", SceneError::kMissingKey, 1,
              "position");
  ExpectError("[container cup]\nshape = profile\nposition = 0 0 0\n", SceneError::kMissingKey, 1,
              "profile");
  ExpectError("[source s]\nposition = 0 0 0\n\n", SceneError::kMissingKey, 1, "rate");
  ExpectError("[source s]\nrate = 1\n", SceneError::kMissingKey, 1, "position");
  ExpectError(std::string(kCup) + "movable = yes\n[track cup]\n# no rows\n",
              SceneError::kMissingKey, 7, "track");
}

TEST_F(SceneTest, ErrorDuplicateKey) {
  ExpectError(std::string(kCup) + "radius = 4\n", SceneError::kDuplicateKey, 6, "radius");
  EXPECT_NE(std::string(status.message).find("line 3"), std::string::npos) << status.message;
  ExpectError("[scene]\nseed = 1\nseed = 1\n", SceneError::kDuplicateKey, 3, "seed");
}

TEST_F(SceneTest, ErrorDuplicateName) {
  ExpectError(std::string(kCup) + "[source cup]\nposition = 0 9 0\nrate = 1\n",
              SceneError::kDuplicateName, 6, "source");
  ExpectError(std::string(kCup) + "[container cup]\n", SceneError::kDuplicateName, 6, "container");
  ExpectError("[scene]\nseed = 2\n[scene]\n", SceneError::kDuplicateName, 3, "scene");
  ExpectError(std::string(kCup) + "movable = yes\n[track cup]\n0 0 0 0 0 0 0\n[track cup]\n",
              SceneError::kDuplicateName, 9, "track");
}

TEST_F(SceneTest, ErrorBadName) {
  ExpectError("[container my cup]\n", SceneError::kBadName, 1, "container");
  ExpectError("[source]\n", SceneError::kBadName, 1, "source");
  ExpectError("[track a.b]\n", SceneError::kBadName, 1, "track");
  ExpectError("[scene]\nname = my lab\n", SceneError::kBadName, 2, "name");
  ExpectError("[scene]\nname =\n", SceneError::kBadName, 2, "name");
  const std::string name31(31, 'n');
  EXPECT_TRUE(Parse("[scene]\nname = " + name31 + "\n")) << status.message;
  EXPECT_STREQ(desc->name, name31.c_str());
  ExpectError("[scene]\nname = " + name31 + "n\n", SceneError::kBadName, 2, "name");
  ExpectError("[container caf\xC3\xA9]\n", SceneError::kBadName, 1, "container");
}

TEST_F(SceneTest, ErrorBadNumber) {
  ExpectError("[container cup]\nposition = 0 5.2\n", SceneError::kBadNumber, 2, "position");
  EXPECT_NE(std::string(status.message).find("expected 3 numbers (x y z), found 2"),
            std::string::npos)
      << status.message;
  ExpectError("[container cup]\nradius = 3cm\n", SceneError::kBadNumber, 2, "radius");
  ExpectError("[container cup]\ncolor = 1 1 1\n", SceneError::kBadNumber, 2, "color");
  ExpectError("[container cup]\nheight =\n", SceneError::kBadNumber, 2, "height");
  ExpectError("[container f]\nprofile = 0 5, 6\n", SceneError::kBadNumber, 2, "profile");
  ExpectError("[container f]\nprofile = 0 5,\n", SceneError::kBadNumber, 2, "profile");
  ExpectError("[container f]\nprofile = 0 5\n", SceneError::kBadNumber, 2, "profile");
  ExpectError("[source s]\nopen = 0to4\n", SceneError::kBadNumber, 2, "open");
  ExpectError("[source s]\nopen = 0 - 4\n", SceneError::kBadNumber, 2, "open");
  ExpectError("[source s]\nopen =\n", SceneError::kBadNumber, 2, "open");
  ExpectError(std::string(kCup) + "movable = yes\n[track cup]\n0 0 0 0 0 0\n",
              SceneError::kBadNumber, 8, "track");
  ExpectError(std::string(kCup) + "movable = yes\n[track cup]\n0 0 0 0 0 0 0 0\n",
              SceneError::kBadNumber, 8, "track");
  ExpectError(std::string(kCup) + "movable = yes\n[track cup]\n0 0 up 0 0 0 0\n",
              SceneError::kBadNumber, 8, "y");
}

TEST_F(SceneTest, ErrorOutOfRange) {
  ExpectError(std::string(kCup) + "[container beaker]\nradius = 250\n", SceneError::kOutOfRange, 7,
              "radius");
  EXPECT_STREQ(status.message,
               "file.txt:7: [container beaker] radius: value out of range (0.1..200)");
  ExpectError("[container c]\nradius = 0.09\n", SceneError::kOutOfRange, 2, "radius");
  ExpectError("[container c]\nposition = 0 20000 0\n", SceneError::kOutOfRange, 2, "position");
  EXPECT_NE(std::string(status.message).find("y is 20000"), std::string::npos) << status.message;
  ExpectError("[container c]\ncolor = 1 1 1.5 1\n", SceneError::kOutOfRange, 2, "color");
  ExpectError("[container c]\nwall = 0.001\n", SceneError::kOutOfRange, 2, "wall");
  ExpectError("[container c]\ntilt = 0 361\n", SceneError::kOutOfRange, 2, "tilt");
  ExpectError("[container c]\nvolume = -1\n", SceneError::kOutOfRange, 2, "volume");
  ExpectError("[scene]\ngravity = 0 -1e6 0\n", SceneError::kOutOfRange, 2, "gravity");
  ExpectError("[scene]\nduration = 86401\n", SceneError::kOutOfRange, 2, "duration");
  ExpectError("[scene]\nground_y = -1000.1\n", SceneError::kOutOfRange, 2, "ground_y");
  ExpectError("[source s]\nrate = 5001\n", SceneError::kOutOfRange, 2, "rate");
  ExpectError("[source s]\nvelocity = 0 0 1e999\n", SceneError::kOutOfRange, 2, "velocity");
  // Profiles: start at z = 0, z strictly increasing, r in 0.1..200, height 0.1..200.
  ExpectError("[container f]\nprofile = 1 5, 6 5\n", SceneError::kOutOfRange, 2, "profile");
  ExpectError("[container f]\nprofile = 0 5, 6 5, 6 4\n", SceneError::kOutOfRange, 2, "profile");
  ExpectError("[container f]\nprofile = 0 5, 6 0.05\n", SceneError::kOutOfRange, 2, "profile");
  ExpectError("[container f]\nprofile = 0 5, 201 5\n", SceneError::kOutOfRange, 2, "profile");
  ExpectError("[container f]\nprofile = 0 5, 0.05 5\n", SceneError::kOutOfRange, 2, "profile");
  // Open intervals: 0 <= a < b <= 86400, in order, not overlapping.
  ExpectError("[source s]\nopen = 4-2\n", SceneError::kOutOfRange, 2, "open");
  ExpectError("[source s]\nopen = 3-3\n", SceneError::kOutOfRange, 2, "open");
  ExpectError("[source s]\nopen = -1-2\n", SceneError::kOutOfRange, 2, "open");
  ExpectError("[source s]\nopen = 0-86401\n", SceneError::kOutOfRange, 2, "open");
  ExpectError("[source s]\nopen = 0-4 3-5\n", SceneError::kOutOfRange, 2, "open");
  ExpectError("[source s]\nopen = 6-9 0-4\n", SceneError::kOutOfRange, 2, "open");
  // Track rows: t 0..86400, positions -10000..10000, angles -360..360.
  const std::string track = std::string(kCup) + "movable = yes\n[track cup]\n";
  ExpectError(track + "-1 0 0 0 0 0 0\n", SceneError::kOutOfRange, 8, "t");
  ExpectError(track + "0 0 0 10001 0 0 0\n", SceneError::kOutOfRange, 8, "z");
  ExpectError(track + "0 0 0 0 0 0 -400\n", SceneError::kOutOfRange, 8, "psi");
  // The 2000 L limit (more in ShapesAndCapacities); a 36 L lab tank is fine.
  EXPECT_TRUE(Parse("[container t]\nshape = box\nsize = 40 30 30\nposition = 0 0 0\n"))
      << status.message;
  ExpectError("[container t]\nshape = cylinder\nradius = 80\nheight = 100\nposition = 0 0 0\n",
              SceneError::kOutOfRange, 4, "height");
  EXPECT_NE(std::string(status.message).find("container holds more than 2000 L"), std::string::npos)
      << status.message;
}

TEST_F(SceneTest, ErrorBadWord) {
  ExpectError("[container c]\nshape = cylindre\n", SceneError::kBadWord, 2, "shape");
  EXPECT_NE(std::string(status.message).find("did you mean cylinder?"), std::string::npos)
      << status.message;
  ExpectError("[container c]\nshape = sphere\n", SceneError::kBadWord, 2, "shape");
  EXPECT_NE(std::string(status.message).find("cylinder, frustum, box or profile"),
            std::string::npos)
      << status.message;
  ExpectError("[container c]\nshape = box box\n", SceneError::kBadWord, 2, "shape");
  ExpectError("[container c]\nmovable = maybe\n", SceneError::kBadWord, 2, "movable");
  ExpectError("[scene]\nmodel = fast\n", SceneError::kBadWord, 2, "model");
  ExpectError("[scene]\nfeatures = splash foam\n", SceneError::kBadWord, 2, "features");
  EXPECT_NE(std::string(status.message).find("\"foam\""), std::string::npos) << status.message;
  ExpectError("[scene]\nfeatures = splash, waves\n", SceneError::kBadWord, 2, "features");
  EXPECT_NE(std::string(status.message).find("not commas"), std::string::npos) << status.message;
}

TEST_F(SceneTest, ErrorTooMany) {
  std::string containers;
  for (int i = 0; i <= shizuku::kMaxContainers; ++i) {
    containers +=
        "[container c" + std::to_string(i) + "]\nshape = box\nsize = 1 1 1\nposition = 0 0 0\n";
  }
  ExpectError(containers, SceneError::kTooMany, 4 * shizuku::kMaxContainers + 1, "container");

  std::string sources;
  for (int i = 0; i <= shizuku::kMaxSources; ++i) {
    sources += "[source s" + std::to_string(i) + "]\nposition = 0 0 0\nrate = 1\n";
  }
  ExpectError(sources, SceneError::kTooMany, 3 * shizuku::kMaxSources + 1, "source");

  std::string profile = "[container p]\nprofile = 0 1";
  for (int i = 1; i <= shizuku::kMaxProfilePoints; ++i) profile += ", " + std::to_string(i) + " 1";
  ExpectError(profile + "\n", SceneError::kTooMany, 2, "profile");

  std::string open = "[source s]\nopen =";
  for (int i = 0; i <= shizuku::kMaxOpenIntervals; ++i) {
    open += " " + std::to_string(2 * i) + "-" + std::to_string(2 * i + 1);
  }
  ExpectError(open + "\n", SceneError::kTooMany, 2, "open");

  std::string keys = std::string(kCup) + "movable = yes\n[track cup]\n";
  for (int i = 0; i <= shizuku::kMaxTrackKeys; ++i) keys += std::to_string(i) + " 0 0 0 0 0 0\n";
  ExpectError(keys, SceneError::kTooMany, 8 + shizuku::kMaxTrackKeys, "track");

  // One track per container and one per rod.
  constexpr int kMaxTracks = shizuku::kMaxContainers + shizuku::kMaxRods;
  std::string tracks;
  for (int i = 0; i <= kMaxTracks; ++i) {
    tracks += "[track c" + std::to_string(i) + "]\n0 0 0 0 0 0 0\n";
  }
  ExpectError(tracks, SceneError::kTooMany, 2 * kMaxTracks + 1, "track");
}

TEST_F(SceneTest, ErrorTrackUnknownContainer) {
  ExpectError("[track ghost]\n0 0 0 0 0 0 0\n" + std::string(kCup),
              SceneError::kTrackUnknownContainer, 1, "track");
  EXPECT_NE(std::string(status.message).find("[track ghost]"), std::string::npos) << status.message;
  EXPECT_NE(std::string(status.message).find("containers: cup"), std::string::npos)
      << status.message;
}

TEST_F(SceneTest, ErrorTrackNotMovable) {
  ExpectError(std::string(kCup) + "[track cup]\n0 0 5.2 0 0 0 0\n", SceneError::kTrackNotMovable, 6,
              "track");
  EXPECT_NE(std::string(status.message).find("movable = yes"), std::string::npos) << status.message;
  ExpectError(std::string(kCup) + "movable = no\n[track cup]\n0 0 5.2 0 0 0 0\n",
              SceneError::kTrackNotMovable, 7, "track");
}

TEST_F(SceneTest, ErrorTrackOrder) {
  const std::string track = std::string(kCup) + "movable = yes\n[track cup]\n";
  ExpectError(track + "0 0 0 0 0 0 0\n1 0 0 0 0 0 0\n\n1 0 0 0 0 0 0\n", SceneError::kTrackOrder,
              11, "t");
  EXPECT_NE(std::string(status.message).find("line 9"), std::string::npos) << status.message;
  ExpectError(track + "2 0 0 0 0 0 0\n1.5 0 0 0 0 0 0\n", SceneError::kTrackOrder, 9, "t");
}

TEST_F(SceneTest, ErrorOverfull) {
  ExpectError(std::string(kCup) + "volume = 142\n", SceneError::kOverfull, 6, "volume");
  EXPECT_NE(std::string(status.message).find("141.372 mL"), std::string::npos) << status.message;
  ExpectError(
      "[container cup]\nvolume = 600\nshape = cylinder\nradius = 4\nheight = 10\n"
      "position = 0 0 0\n",
      SceneError::kOverfull, 2, "volume");
}

TEST_F(SceneTest, EveryErrorHasText) {
  std::set<std::string> texts;
#define SHIZUKU_X(code, text) texts.insert(shizuku::SceneError_Text(SceneError::code));
  SHIZUKU_SCENE_ERRORS(SHIZUKU_X)
#undef SHIZUKU_X
  EXPECT_EQ(texts.size(), static_cast<size_t>(SceneError::kUnknownScene) + 1);
  EXPECT_EQ(texts.count(""), 0u);
}

TEST_F(SceneTest, MessagesStayOneBoundedLine) {
  // A long path keeps its tail; control bytes in echoed text become '?'.
  const std::string path = std::string(300, 'd') + "/file.txt";
  ASSERT_FALSE(Parse("[scene]\nmodel = a\x01\x7F" + std::string(200, 'b') + "\n", path.c_str()));
  const std::string message = status.message;
  EXPECT_LT(message.size(), sizeof status.message);
  EXPECT_NE(message.find("file.txt:2:"), std::string::npos) << message;
  EXPECT_EQ(message.find('\x01'), std::string::npos);
  EXPECT_EQ(message.find('\x7F'), std::string::npos);
  EXPECT_STREQ(status.key, "model");
  // A key longer than status.key is cut.
  ASSERT_FALSE(Parse("[scene]\n" + std::string(100, 'k') + " = 1\n"));
  EXPECT_EQ(status.code, SceneError::kUnknownKey);
  EXPECT_EQ(std::strlen(status.key), sizeof status.key - 1);
}

// ---- Robustness ---------------------------------------------------------------------------

struct XorShift {
  uint32_t state;
  uint32_t Next() {
    state ^= state << 13;
    state ^= state >> 17;
    state ^= state << 5;
    return state;
  }
  uint32_t Below(uint32_t n) { return Next() % n; }
};

/// Whatever the input, the reader answers true with kOk or false with a one-line message.
void CheckOutcome(bool ok, const SceneStatus& status, const std::string& input) {
  const void* end = std::memchr(status.message, 0, sizeof status.message);
  const bool sane =
      ok ? status.code == SceneError::kOk
         : status.code != SceneError::kOk && end != nullptr && status.message[0] != 0 &&
               std::memchr(status.message, '\n', sizeof status.message) == nullptr &&
               std::memchr(status.key, 0, sizeof status.key) != nullptr && status.line >= 0;
  if (!sane) ADD_FAILURE() << "bad outcome for input (" << input.size() << " bytes): " << input;
}

TEST_F(SceneTest, RandomInputsNeverCrash) {
  static const char* const kPieces[] = {"[scene]",
                                        "[container a]",
                                        "[container b]",
                                        "[source s]",
                                        "[track a]",
                                        "[track b]",
                                        "[rod r]",
                                        "[track r]",
                                        "length = ",
                                        "heading = ",
                                        "wave_grid = ",
                                        "[",
                                        "]",
                                        "shape = ",
                                        "cylinder",
                                        "frustum",
                                        "box",
                                        "profile",
                                        "radius = ",
                                        "height = ",
                                        "size = ",
                                        "profile = ",
                                        "position = ",
                                        "volume = ",
                                        "movable = yes",
                                        "open = ",
                                        "rate = ",
                                        "tilt = ",
                                        "name = ",
                                        "features = ",
                                        "splash",
                                        "=",
                                        "#",
                                        "\n",
                                        "\n",
                                        "\n",
                                        "\r\n",
                                        " ",
                                        "\t",
                                        ",",
                                        "-",
                                        ".",
                                        "e",
                                        "0",
                                        "1",
                                        "5",
                                        "1.5",
                                        "-3",
                                        "1e9",
                                        "0-4",
                                        "1e-3",
                                        "200",
                                        "0.1"};
  constexpr uint32_t kPieceCount = sizeof kPieces / sizeof kPieces[0];
  XorShift rng{0x2545F491u};
  for (int iteration = 0; iteration < 3000; ++iteration) {
    std::string text;
    const uint32_t parts = rng.Below(60);
    for (uint32_t i = 0; i < parts; ++i) {
      if (iteration % 3 == 0 || rng.Below(8) == 0) {
        text += static_cast<char>(rng.Below(256));  // any byte, 0 included
      } else {
        text += kPieces[rng.Below(kPieceCount)];
      }
    }
    std::memset(&status, 0x55, sizeof status);
    const bool ok = shizuku::Scene_Parse(text.data(), text.size(), "fuzz.txt", desc.get(), &status);
    CheckOutcome(ok, status, text);
  }
}

TEST_F(SceneTest, EveryTruncationOfTheLabParses) {
  const std::string lab = shizuku::Scene_BuiltinText(0);
  ASSERT_EQ(std::string(shizuku::Scene_BuiltinName(0)), "lab");
  for (size_t n = 0; n <= lab.size(); ++n) {
    std::memset(&status, 0x55, sizeof status);
    const bool ok = shizuku::Scene_Parse(lab.data(), n, "lab.txt", desc.get(), &status);
    CheckOutcome(ok, status, lab.substr(0, n));
  }
  // And single-byte damage anywhere in it.
  XorShift rng{12345u};
  for (int iteration = 0; iteration < 2000; ++iteration) {
    std::string damaged = lab;
    damaged[rng.Below(static_cast<uint32_t>(damaged.size()))] = static_cast<char>(rng.Below(256));
    std::memset(&status, 0x55, sizeof status);
    const bool ok =
        shizuku::Scene_Parse(damaged.data(), damaged.size(), "lab.txt", desc.get(), &status);
    CheckOutcome(ok, status, damaged);
  }
}

}  // namespace
}  // namespace test_scene
