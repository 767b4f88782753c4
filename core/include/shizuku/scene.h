// Scene descriptions: the parsed form of a scene file (CONTRACT.md), fixed size, no heap.
//
// A SceneDesc holds every number exactly as written in the file, as a Dec (value x 10^6,
// an integer), so that one description can build a world of any scalar type and the
// fixed-point world gets bit-identical inputs on every machine. Units are the file's:
// cm, mL, mL/s, seconds, degrees; colours RGBA in 0..1.
#pragma once

#include <cstddef>
#include <cstdint>

namespace shizuku {

/// The world's speed limit, cm/s per component (100 m/s): a source's velocity may not
/// exceed it, and the velocities of containers and of the liquid they pour are limited to
/// it, in every scalar type alike (Q16.16 holds up to 32767).
constexpr int kMaxSpeedCmS = 10000;

/// Build capacities of a scene description (compile-time; a scene above them is an error).
constexpr int kMaxContainers = 16;
constexpr int kMaxSources = 8;
constexpr int kMaxProfilePoints = 16;  ///< "z r" pairs of one profile container
constexpr int kMaxTrackKeys = 256;     ///< track keys of all tracks together
constexpr int kMaxOpenIntervals = 16;  ///< open intervals of one source
constexpr int kNameCapacity = 32;      ///< bytes of a name, including the terminating 0
constexpr int kMaxRods = 4;            ///< [rod NAME] sections of one scene
/// With `chemistry`: species one scene may hold (the built-ins its solutions name and its
/// [species NAME] sections), and species in one `solution =`.
constexpr int kMaxSpecies = 8;
constexpr int kMaxSolutionParts = 4;
/// The most a `solution =` may give of one species, mol/L.
constexpr int kMaxMolar = 20;

/// The surface-wave grid's cells per side (`[scene] wave_grid`), with `waves` or `vortex`.
constexpr int kWaveGridMin = 8;
constexpr int kWaveGridMax = 32;
constexpr int kWaveGridDefault = 16;
/// With `color`, the dye grids (dye_field.h): their knobs' limits and defaults.
constexpr int kDyeGridMin = 2;
constexpr int kDyeGridMax = 16;
constexpr int kDyeGridDefault = 8;  ///< `[scene] dye_grid`
constexpr int kDyeLayersMin = 1;
constexpr int kDyeLayersMax = 4;
constexpr int kDyeLayersDefault = 2;  ///< `[scene] dye_layers`
constexpr int kDyeSweepsMin = 1;
constexpr int kDyeSweepsMax = 16;
constexpr int kDyeSweepsDefault = 2;  ///< `[scene] dye_sweeps`
/// `[scene] dye_diffusion`, cm^2/s x 10^6: 1 cm^2/s. Molecular diffusion of a dye is about
/// 1e-5 cm^2/s; this stands for that plus the mixing a pour's plunge and its currents cause
/// (a plume widening to a glass's width, sigma of 3 cm, in about 2 s, as a poured stream's colour
/// does).
constexpr int64_t kDyeDiffusionDefaultE6 = 1000000;
/// `[scene] dye_hz`: updates of the grids a second (the step rate if it is higher).
constexpr int kDyeHzDefault = 15;

/// A decimal number from a scene file: the value times 10^6, rounded half away from zero.
struct Dec {
  int64_t e6;
};
struct Dec3 {
  Dec x, y, z;
};
/// RGBA, each component in 0..1 (as Dec).
struct Rgba {
  Dec r, g, b, a;
};

enum class Shape : uint8_t { kCylinder, kFrustum, kBox, kProfile };
enum class ModelKind : uint8_t { kKey, kConventional };

/// Subsystems a scene can name in `features`; anything not named costs no memory or time.
enum Feature : uint32_t {
  kFeatureSplash = 1u << 0,
  kFeatureWaves = 1u << 1,
  kFeatureColor = 1u << 2,
  kFeatureVortex = 1u << 3,
  kFeatureFlows = 1u << 4,
  kFeatureChemistry = 1u << 5,  ///< acid-base solutes and pH (chemistry.h); implies color
  kFeatureSplashGroups =
      1u << 6,  ///< `groups`: a splash is one group (splash_groups.h); implies splash
};

/// What a species is to the charge balance (chemistry.h). The salts are the built-ins
/// CH3COONa, NaF (a strong base's cation and a weak acid's anion) and NH4Cl (a strong
/// acid's anion and a weak base's cation); `[species]` takes the first five.
enum class SpeciesKind : uint8_t {
  kStrongAcid,
  kStrongBase,
  kWeakAcid,
  kWeakBase,
  kIndicator,
  kSaltOfWeakAcid,
  kSaltOfWeakBase,
};

/// A species of a `chemistry` scene: built in (chemistry.h) or from a [species NAME].
struct SpeciesDesc {
  char name[kNameCapacity];
  SpeciesKind kind;
  Dec pka;          ///< weak acids and indicators: pKa; weak bases: pKa of the acid BH+
  Rgba color_acid;  ///< indicators: 1-cm transmittance of the acid form at 0.1 mM
  Rgba color_base;  ///< indicators: of the base (ionised) form at 0.1 mM
  int line;         ///< line of its [species] header; 0 for a built-in
};

/// One part of a `solution = SPECIES MOLAR, ...`: which species (index into
/// SceneDesc::species once the file is read) and how much, pmol/L (mol/L x 10^12, exact).
struct SolutionPart {
  int species;
  int64_t pmol_per_l;
};

/// A container's or source's `solution =`: up to kMaxSolutionParts species in its water.
struct SolutionDesc {
  int count;
  SolutionPart part[kMaxSolutionParts];
};

struct ContainerDesc {
  char name[kNameCapacity];
  Shape shape;
  Dec radius;                        ///< cm, inner radius (cylinder)
  Dec radius_bottom, radius_top;     ///< cm, inner radii (frustum)
  Dec height;                        ///< cm, inner height (box: size.y; profile: last z)
  Dec3 size;                         ///< cm, inner width height depth (box)
  int profile_count;                 ///< number of "z r" pairs (profile)
  Dec profile_z[kMaxProfilePoints];  ///< cm from the inner bottom, strictly increasing from 0
  Dec profile_r[kMaxProfilePoints];  ///< cm, inner radius at that z
  Dec wall;                          ///< cm, wall (and bottom) thickness
  Dec3 position;                     ///< cm, world position of the centre C
  Dec theta, phi;                    ///< degrees, tilt (CONTRACT.md)
  Dec heading;                       ///< degrees, spin psi about the container's own axis
  int64_t volume_ul;                 ///< µL at start
  Rgba color;
  SolutionDesc solution;  ///< with `chemistry`: what is dissolved in its liquid at the start
  bool movable;
  int track_first;  ///< index of its first key in SceneDesc::track_keys
  int track_count;  ///< 0: no track
  int line;         ///< line of the section header
};

/// A stirring rod (`[rod NAME]`, CONTRACT.md): a solid cylinder that stirs the liquid it
/// passes through. Its axis runs along its local +y, like a container's.
struct RodDesc {
  char name[kNameCapacity];
  Dec radius;      ///< cm
  Dec length;      ///< cm
  Dec3 position;   ///< cm, world position of the centre of its axis
  Dec theta, phi;  ///< degrees, tilt (CONTRACT.md angles)
  Dec heading;     ///< degrees
  bool movable;
  int track_first;  ///< index of its first key in SceneDesc::track_keys
  int track_count;  ///< 0: no track
  int line;         ///< line of the section header
};

struct OpenInterval {
  Dec from, to;  ///< seconds
};

struct SourceDesc {
  char name[kNameCapacity];
  Dec3 position;  ///< cm, the outflow point
  Dec rate;       ///< mL/s while open
  Dec3 velocity;  ///< cm/s at the outflow point
  Rgba color;
  SolutionDesc solution;  ///< with `chemistry`: what is dissolved in what it pours
  bool has_open;          ///< false: closed until input opens it
  int open_count;
  OpenInterval open[kMaxOpenIntervals];
  int line;
};

/// One key of a scripted track: "t x y z theta phi psi".
struct TrackKey {
  Dec t;                ///< seconds, strictly increasing within a track
  Dec3 position;        ///< cm
  Dec theta, phi, psi;  ///< degrees
};

struct SceneDesc {
  char name[kNameCapacity];
  int step_hz;   ///< steps per second, 30..240
  Dec3 gravity;  ///< cm/s^2
  Dec ground_y;  ///< cm
  uint32_t seed;
  Dec duration;  ///< seconds, for headless runs
  ModelKind model;
  int particles_per_ml;  ///< N of the conventional model: equal particles per mL, 1..1000
  uint32_t features;     ///< Feature bits
  int wave_grid;         ///< surface-wave cells per side, kWaveGridMin..kWaveGridMax
  // With `color`, the dye grids (dye_field.h): columns per side, layers, Gauss-Seidel
  // sweeps per update, diffusion constant (cm^2/s) and updates per second.
  int dye_grid;
  int dye_layers;
  int dye_sweeps;
  Dec dye_diffusion;
  int dye_hz;
  int container_count;
  ContainerDesc containers[kMaxContainers];
  int source_count;
  SourceDesc sources[kMaxSources];
  int rod_count;
  RodDesc rods[kMaxRods];
  int species_count;  ///< with `chemistry`: the species its solutions name or it defines
  SpeciesDesc species[kMaxSpecies];
  int track_key_count;
  TrackKey track_keys[kMaxTrackKeys];
};

// Every error the scene reader can report: code, then the message's fixed text.
#define SHIZUKU_SCENE_ERRORS(X)                                     \
  X(kOk, "ok")                                                      \
  X(kSyntax, "syntax error")                                        \
  X(kLineTooLong, "line too long")                                  \
  X(kUnknownSection, "unknown section")                             \
  X(kUnknownKey, "unknown key")                                     \
  X(kMissingKey, "missing required key")                            \
  X(kDuplicateKey, "key given twice in one section")                \
  X(kDuplicateName, "duplicate name")                               \
  X(kBadName, "bad name")                                           \
  X(kBadNumber, "not a number, or the wrong count of numbers")      \
  X(kOutOfRange, "value out of range")                              \
  X(kBadWord, "unknown word")                                       \
  X(kTooMany, "more than this build's capacity")                    \
  X(kTrackUnknownContainer, "track names no container")             \
  X(kTrackNotMovable, "track on a container without movable = yes") \
  X(kTrackOrder, "track times must increase")                       \
  X(kOverfull, "volume above the container's capacity")             \
  X(kUnknownScene, "no such built-in scene")

enum class SceneError : uint8_t {
#define SHIZUKU_X(code, text) code,
  SHIZUKU_SCENE_ERRORS(SHIZUKU_X)
#undef SHIZUKU_X
};

/// The fixed text of an error code.
const char* SceneError_Text(SceneError e);

/// What went wrong, where. `message` is one line: "FILE:LINE: [section] key: text (detail)".
struct SceneStatus {
  SceneError code;
  int line;                 ///< 1-based; 0 when not tied to a line
  char key[kNameCapacity];  ///< the key or section word at fault, "" if none
  char message[256];
};

/// Parses a scene file's text (need not be 0-terminated). `file_name` is only used in
/// messages; the scene's default name is its stem. On error returns false and fills status
/// (`out` is then incomplete). `status` may be null.
bool Scene_Parse(const char* text, size_t length, const char* file_name, SceneDesc* out,
                 SceneStatus* status);

/// Built-in scenes, shared by the programs, the tests and the benchmarks.
int Scene_BuiltinCount();
const char* Scene_BuiltinName(int index);
const char* Scene_BuiltinText(int index);
/// Parses the built-in scene `name`; kUnknownScene if there is none.
bool Scene_LoadBuiltin(const char* name, SceneDesc* out, SceneStatus* status);

}  // namespace shizuku
