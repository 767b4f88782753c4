// The scene-file reader, private to core/src: byte slices of the text, what each section
// accepts, and the Reader that walks the text line by line (scene.cpp: lines, sections and
// messages; scene_sections.cpp: each section's values; scene_capacity.cpp: capacities).
#pragma once

#include <climits>
#include <cstddef>
#include <cstdint>

#include "shizuku/decimal.h"
#include "shizuku/scene.h"
#include "text_format.h"

namespace shizuku {
namespace scene_detail {

constexpr int64_t kE6 = 1000000;        // one unit as a Dec
constexpr size_t kMaxLineBytes = 1023;  // longer lines are refused (kLineTooLong)
// 2000 L (2 m^3): a container above 30 L measures itself in a coarser unit so that Q16.16
// holds its volumes (ContainerShape::scale); a particle holds at most 2^31 µL.
constexpr int64_t kMaxCapacityUl = INT64_C(2000) * 1000 * 1000;

// ---- Byte slices of the text ------------------------------------------------------------

struct Str {
  const char* p;
  size_t n;
};

inline bool IsSpace(char c) {
  return c == ' ' || c == '\t' || c == '\r';
}
inline bool IsDigit(char c) {
  return c >= '0' && c <= '9';
}
inline bool IsAlpha(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z');
}
inline bool IsNameChar(char c) {
  return IsAlpha(c) || IsDigit(c) || c == '_' || c == '-';
}
inline bool IsKeyChar(char c) {
  return IsAlpha(c) || IsDigit(c) || c == '_';
}

/// Length of a 0-terminated string. The bound (far above any file name) also keeps the
/// compiler from turning the loop into a call of libc's strlen.
inline size_t Length(const char* s) {
  constexpr size_t kBound = size_t{1} << 20;
  size_t n = 0;
  if (s != nullptr) {
    while (n < kBound && s[n] != 0) ++n;
  }
  return n;
}

inline Str Cstr(const char* s) {
  return Str{s, Length(s)};
}

inline Str Sub(Str s, size_t from, size_t to) {
  return Str{s.p + from, to - from};
}

inline Str Trim(Str s) {
  while (s.n > 0 && IsSpace(s.p[0])) {
    ++s.p;
    --s.n;
  }
  while (s.n > 0 && IsSpace(s.p[s.n - 1])) --s.n;
  return s;
}

/// Index of the first `c` in `s`, or s.n.
inline size_t Find(Str s, char c) {
  size_t i = 0;
  while (i < s.n && s.p[i] != c) ++i;
  return i;
}

inline bool Eq(Str s, const char* lit) {
  size_t i = 0;
  for (; i < s.n; ++i) {
    if (lit[i] == 0 || lit[i] != s.p[i]) return false;
  }
  return lit[i] == 0;
}

/// Splits off the next run of non-blank bytes; false when only blanks are left.
inline bool NextToken(Str* rest, Str* token) {
  Str s = *rest;
  while (s.n > 0 && IsSpace(s.p[0])) {
    ++s.p;
    --s.n;
  }
  if (s.n == 0) return false;
  size_t i = 0;
  while (i < s.n && !IsSpace(s.p[i])) ++i;
  *token = Sub(s, 0, i);
  *rest = Sub(s, i, s.n);
  return true;
}

inline int CountTokens(Str s) {
  int n = 0;
  Str token;
  while (NextToken(&s, &token)) ++n;
  return n;
}

inline bool IsValidName(Str s) {
  if (s.n < 1 || s.n >= static_cast<size_t>(kNameCapacity)) return false;
  for (size_t i = 0; i < s.n; ++i) {
    if (!IsNameChar(s.p[i])) return false;
  }
  return true;
}

/// Copies `s` into a 0-terminated buffer of `capacity` bytes, cutting it if needed.
inline void CopyTo(char* dst, size_t capacity, Str s) {
  size_t n = s.n < capacity - 1 ? s.n : capacity - 1;
  for (size_t i = 0; i < n; ++i) dst[i] = s.p[i];
  dst[n] = 0;
}

/// Levenshtein distance of short words (for "did you mean"); large when either is long.
inline int EditDistance(Str a, const char* b) {
  constexpr size_t kMax = 32;
  const size_t bn = Length(b);
  if (a.n > kMax || bn > kMax) return 1000;
  int row[kMax + 1];
  for (size_t j = 0; j <= bn; ++j) row[j] = static_cast<int>(j);
  for (size_t i = 1; i <= a.n; ++i) {
    int diagonal = row[0];
    row[0] = static_cast<int>(i);
    for (size_t j = 1; j <= bn; ++j) {
      const int above = row[j];
      const int cost = a.p[i - 1] == b[j - 1] ? 0 : 1;
      int best = diagonal + cost;
      if (above + 1 < best) best = above + 1;
      if (row[j - 1] + 1 < best) best = row[j - 1] + 1;
      row[j] = best;
      diagonal = above;
    }
  }
  return row[bn];
}

/// The word of `words` closest to `s`, if it is close enough to be a likely typo.
inline const char* Suggest(Str s, const char* const* words, int count) {
  const char* best = nullptr;
  int best_distance = 1000;
  for (int i = 0; i < count; ++i) {
    const int limit = Length(words[i]) >= 6 ? 2 : 1;
    const int d = EditDistance(s, words[i]);
    if (d <= limit && d < best_distance) {
      best = words[i];
      best_distance = d;
    }
  }
  return best;
}

// ---- Numbers ----------------------------------------------------------------------------

// Numbers are read by Decimal_Parse (shizuku/decimal.h), shared with the input-log reader.
using Num = DecimalResult;

inline Num ParseDec(Str s, int64_t* out) {
  return Decimal_Parse(s.p, s.n, out);
}

// ---- Capacities (scene_capacity.cpp) ---------------------------------------------------

/// Upright inner capacity of a container, in µL, exact to the µL (pi = 103993/33102, whose
/// relative error is 2e-10). Dimensions must already be checked (positive, <= 200 cm).
int64_t InnerCapacityUl(const ContainerDesc& c);

// ---- What each section accepts ----------------------------------------------------------

enum class Section : uint8_t { kNone, kScene, kContainer, kSource, kRod, kTrack, kSpecies };

/// A key whose value is numbers (count > 0), or words / a special list (count == 0).
struct KeyInfo {
  const char* name;
  int count;          ///< numbers in the value; 0: not a plain list of numbers
  bool integer;       ///< whole numbers only
  int64_t lo, hi;     ///< allowed range of every number, as Dec
  const char* parts;  ///< names of the numbers, for messages; nullptr for one number
};

enum SceneKey {
  kSkName,
  kSkStepHz,
  kSkGravity,
  kSkGroundY,
  kSkSeed,
  kSkDuration,
  kSkParticlesPerMl,
  kSkModel,
  kSkFeatures,
  kSkWaveGrid,
  kSkDyeGrid,
  kSkDyeLayers,
  kSkDyeSweeps,
  kSkDyeDiffusion,
  kSkDyeHz,
  kSkCount
};
inline constexpr KeyInfo kSceneKeys[kSkCount] = {
    {"name", 0, false, 0, 0, nullptr},
    {"step_hz", 1, true, 30 * kE6, 240 * kE6, nullptr},
    {"gravity", 3, false, -100000 * kE6, 100000 * kE6, "x y z"},
    {"ground_y", 1, false, -1000 * kE6, 1000 * kE6, nullptr},
    {"seed", 1, true, 0, 4294967295 * kE6, nullptr},
    {"duration", 1, false, 0, 86400 * kE6, nullptr},
    {"particles_per_ml", 1, true, 1 * kE6, 1000 * kE6, nullptr},
    {"model", 0, false, 0, 0, nullptr},
    {"features", 0, false, 0, 0, nullptr},
    {"wave_grid", 1, true, int64_t{kWaveGridMin} * kE6, int64_t{kWaveGridMax} * kE6, nullptr},
    {"dye_grid", 1, true, int64_t{kDyeGridMin} * kE6, int64_t{kDyeGridMax} * kE6, nullptr},
    {"dye_layers", 1, true, int64_t{kDyeLayersMin} * kE6, int64_t{kDyeLayersMax} * kE6, nullptr},
    {"dye_sweeps", 1, true, int64_t{kDyeSweepsMin} * kE6, int64_t{kDyeSweepsMax} * kE6, nullptr},
    {"dye_diffusion", 1, false, 0, 100 * kE6, nullptr},
    {"dye_hz", 1, true, 1 * kE6, 240 * kE6, nullptr},
};

enum ContainerKey {
  kCkShape,
  kCkRadius,
  kCkRadiusBottom,
  kCkRadiusTop,
  kCkHeight,
  kCkSize,
  kCkProfile,
  kCkWall,
  kCkPosition,
  kCkTilt,
  kCkHeading,
  kCkVolume,
  kCkColor,
  kCkMovable,
  kCkSolution,
  kCkCount
};
inline constexpr int64_t kMinSize = kE6 / 10, kMaxSize = 200 * kE6;  // 0.1..200 cm
inline constexpr KeyInfo kContainerKeys[kCkCount] = {
    {"shape", 0, false, 0, 0, nullptr},
    {"radius", 1, false, kMinSize, kMaxSize, nullptr},
    {"radius_bottom", 1, false, kMinSize, kMaxSize, nullptr},
    {"radius_top", 1, false, kMinSize, kMaxSize, nullptr},
    {"height", 1, false, kMinSize, kMaxSize, nullptr},
    {"size", 3, false, kMinSize, kMaxSize, "width height depth"},
    {"profile", 0, false, 0, 0, nullptr},
    {"wall", 1, false, kE6 / 100, 20 * kE6, nullptr},
    {"position", 3, false, -10000 * kE6, 10000 * kE6, "x y z"},
    {"tilt", 2, false, -360 * kE6, 360 * kE6, "theta phi"},
    {"heading", 1, false, -360 * kE6, 360 * kE6, nullptr},
    {"volume", 1, false, 0, kMaxCapacityUl / 1000 * kE6, nullptr},
    {"color", 4, false, 0, kE6, "r g b a"},
    {"movable", 0, false, 0, 0, nullptr},
    {"solution", 0, false, 0, 0, nullptr},
};
/// Keys that give a container's dimensions; which of them a shape takes.
inline constexpr uint32_t kDimensionKeys = (1u << kCkRadius) | (1u << kCkRadiusBottom) |
                                           (1u << kCkRadiusTop) | (1u << kCkHeight) |
                                           (1u << kCkSize) | (1u << kCkProfile);
inline constexpr int kShapeCount = 4;
inline constexpr const char* kShapeWords[kShapeCount] = {"cylinder", "frustum", "box", "profile"};
inline constexpr uint32_t kShapeKeys[kShapeCount] = {
    (1u << kCkRadius) | (1u << kCkHeight),
    (1u << kCkRadiusBottom) | (1u << kCkRadiusTop) | (1u << kCkHeight),
    (1u << kCkSize),
    (1u << kCkProfile),
};
inline constexpr const char* kShapeNeeds[kShapeCount] = {
    "a cylinder needs radius and height",
    "a frustum needs radius_bottom, radius_top and height",
    "a box needs size = width height depth",
    "a profile needs profile = z r, z r, ... (from the bottom up)",
};

enum SourceKey { kSoPosition, kSoRate, kSoVelocity, kSoColor, kSoOpen, kSoSolution, kSoCount };
inline constexpr KeyInfo kSourceKeys[kSoCount] = {
    {"position", 3, false, -10000 * kE6, 10000 * kE6, "x y z"},
    {"rate", 1, false, 0, 5000 * kE6, nullptr},
    {"velocity", 3, false, -kMaxSpeedCmS* kE6, kMaxSpeedCmS* kE6, "x y z"},
    {"color", 4, false, 0, kE6, "r g b a"},
    {"open", 0, false, 0, 0, nullptr},
    {"solution", 0, false, 0, 0, nullptr},
};

/// [species NAME] (CONTRACT.md, with `chemistry`): a species beyond the built-ins.
enum SpeciesKey { kSpKind, kSpPka, kSpColorAcid, kSpColorBase, kSpCount };
inline constexpr KeyInfo kSpeciesKeys[kSpCount] = {
    {"kind", 0, false, 0, 0, nullptr},
    {"pka", 1, false, -10 * kE6, 30 * kE6, nullptr},
    {"color_acid", 0, false, 0, kE6, "r g b [a]"},
    {"color_base", 0, false, 0, kE6, "r g b [a]"},
};
inline constexpr int kSpeciesKindCount = 5;
inline constexpr const char* kSpeciesKindWords[kSpeciesKindCount] = {
    "strong_acid", "strong_base", "weak_acid", "weak_base", "indicator"};

/// [rod NAME] (CONTRACT.md): a stirring rod, a solid cylinder; radius 0.05..20 cm.
enum RodKey { kRkRadius, kRkLength, kRkPosition, kRkTilt, kRkHeading, kRkMovable, kRkCount };
inline constexpr KeyInfo kRodKeys[kRkCount] = {
    {"radius", 1, false, kE6 / 20, 20 * kE6, nullptr},
    {"length", 1, false, kMinSize, kMaxSize, nullptr},
    {"position", 3, false, -10000 * kE6, 10000 * kE6, "x y z"},
    {"tilt", 2, false, -360 * kE6, 360 * kE6, "theta phi"},
    {"heading", 1, false, -360 * kE6, 360 * kE6, nullptr},
    {"movable", 0, false, 0, 0, nullptr},
};
// KeyValue's list of key names, seen_ and key_line_ are sized for the longest section.
inline constexpr int kMaxSectionKeys = static_cast<int>(kSkCount) > static_cast<int>(kCkCount)
                                           ? static_cast<int>(kSkCount)
                                           : static_cast<int>(kCkCount);
static_assert(static_cast<int>(kRkCount) <= kMaxSectionKeys &&
                  static_cast<int>(kSoCount) <= kMaxSectionKeys &&
                  static_cast<int>(kSpCount) <= kMaxSectionKeys,
              "the scene's or the container's keys are the most of any section");
static_assert(kMaxSectionKeys <= 32, "seen_ holds one bit per key");

inline constexpr int kTrackColumns = 7;
inline constexpr KeyInfo kTrackColumn[kTrackColumns] = {
    {"t", 1, false, 0, 86400 * kE6, nullptr},
    {"x", 1, false, -10000 * kE6, 10000 * kE6, nullptr},
    {"y", 1, false, -10000 * kE6, 10000 * kE6, nullptr},
    {"z", 1, false, -10000 * kE6, 10000 * kE6, nullptr},
    {"theta", 1, false, -360 * kE6, 360 * kE6, nullptr},
    {"phi", 1, false, -360 * kE6, 360 * kE6, nullptr},
    {"psi", 1, false, -360 * kE6, 360 * kE6, nullptr},
};

inline constexpr const char* kModelWords[] = {"key", "conventional"};
inline constexpr int kFeatureWordCount = 8;
inline constexpr const char* kFeatureWords[kFeatureWordCount] = {
    "splash", "waves", "color", "vortex", "flows", "chemistry", "none", "groups"};
inline constexpr uint32_t kFeatureBits[kFeatureWordCount] = {kFeatureSplash,
                                                             kFeatureWaves,
                                                             kFeatureColor,
                                                             kFeatureVortex,
                                                             kFeatureFlows,
                                                             kFeatureChemistry | kFeatureColor,
                                                             0u,
                                                             kFeatureSplashGroups | kFeatureSplash};
inline constexpr const char* kBoolWords[] = {"yes", "no", "true", "false", "1", "0"};
inline constexpr int kSectionWordCount = 6;
inline constexpr const char* kSectionWords[kSectionWordCount] = {"scene", "container", "source",
                                                                 "rod",   "track",     "species"};

inline constexpr int64_t kMaxOpenTime = 86400 * kE6;
inline constexpr Rgba kWaterColor = {{800000}, {900000}, {1000000}, {350000}};

/// A [track NAME] section, until the end of the file says which container or rod it moves.
struct TrackSection {
  char name[kNameCapacity];
  int line;
  int first;
  int count;
};

/// Tracks of one scene: at most one per container and one per rod.
inline constexpr int kMaxTracks = kMaxContainers + kMaxRods;

// ---- The reader -------------------------------------------------------------------------

class Reader {
 public:
  Reader(const char* text, size_t length, const char* file_name, SceneDesc* out,
         SceneStatus* status)
      : text_(text), length_(text != nullptr ? length : 0), out_(out), st_(status) {
    file_ = Cstr(file_name);
    if (file_.n == 0) file_ = Cstr("scene");
    if (file_.n > 80) {  // keep a long path's tail: its file name
      file_cut_ = true;
      file_ = Sub(file_, file_.n - 77, file_.n);
    }
    stem_ = Stem(Cstr(file_name));
  }

  bool Run();

 private:
  // -- Messages --

  /// Clears and returns the detail of the next error (the text in parentheses).
  TextBuilder Detail() { return TextBuilder(detail_, sizeof detail_); }

  /// An error about `key` (may be empty) on `line`.
  bool FailKey(SceneError code, int line, Str key) { return Fail(code, line, key, false); }
  /// An error about the section as a whole; `word` is the section word ("container").
  bool FailSection(SceneError code, int line, const char* word);
  bool Fail(SceneError code, int line, Str key, bool section_level);
  void SetLabel(const char* kind, const char* name);
  void SetLabelRaw(Str header);

  /// Lists words for a message: "a, b or c".
  static void ListWords(TextBuilder& b, const char* const* words, int count);

  // -- Defaults --

  static Str Stem(Str path);
  void SetDefaults();

  // -- Lines --

  bool Line(Str s);
  bool Header(Str s);
  bool BeginTrack(Str name);
  bool BeginSpecies(Str name);
  bool Begin(Section kind, const char* word, const char* name);
  bool KeyValue(Str s);

  // -- Values --

  /// Reads exactly k.count numbers from `value` into v[], checking whole-ness and range.
  bool Numbers(const KeyInfo& k, Str key, Str value, int64_t* v);

  /// The index of the one word of `words` that `value` is; fails (kBadWord) otherwise.
  bool OneWord(Str key, Str value, const char* const* words, int count, int* index);
  bool BadWord(Str key, Str word, const char* const* words, int count);
  bool SceneValue(int id, Str key, Str value);
  bool ContainerValue(int id, Str key, Str value);
  bool ContainerKeyValue(int id, Str key, Str value);

  /// profile = z r, z r, ...: from the inner bottom (z = 0) up, z strictly increasing.
  bool Profile(ContainerDesc& c, Str key, Str value);
  /// `profile = NAME [SCALE]`: a built-in glassware profile (scene_glassware.cpp).
  bool GlasswareProfile(ContainerDesc& c, Str key, Str value);
  /// A profile with more convex parts than kMaxParts is refused (parts.h).
  bool ConcaveParts(const ContainerDesc& c, Str key);
  bool SourceValue(int id, Str key, Str value);
  bool RodValue(int id, Str key, Str value);
  bool SpeciesValue(int id, Str key, Str value);

  /// solution = SPECIES MOLAR, ...: names are bound to species when the file has been read
  /// (a [species] may come later), by BindSpecies.
  bool Solution(SolutionDesc& sol, Str key, Str value);
  /// color_acid / color_base = r g b [a], each 0..1.
  bool Transmittance(Rgba* out, Str key, Str value);

  /// open = a-b c-d ...: seconds, 0 <= a < b <= 86400, in order, not overlapping.
  bool Open(SourceDesc& src, Str key, Str value);

  /// One line of a [track]: "t x y z theta phi psi".
  bool TrackRow(Str s);

  // -- Ends of sections --

  bool Seen(int id) const { return (seen_ & (1u << id)) != 0; }

  bool Missing(const char* key);
  bool EndSection();

  /// Fails (kUnknownKey) on a dimension that the container's shape does not take, e.g. a
  /// radius on a box; checked as soon as both are known, and again at the section's end.
  bool ForeignDimension(const ContainerDesc& c);
  bool EndContainer();
  bool EndRod();
  bool EndSpecies();

  /// After the whole file: every species a solution names is a [species] or a built-in;
  /// SceneDesc::species becomes the [species] sections, then the built-ins in use.
  bool BindSpecies();

  /// After the whole file: every track names a movable container or rod; keys stay in file
  /// order, which is already contiguous per track (a container or rod has at most one track
  /// section, as names are unique among containers, sources and rods).
  bool BindTracks();

  const char* text_;
  size_t length_;
  SceneDesc* out_;
  SceneStatus* st_;
  Str file_{nullptr, 0};
  bool file_cut_ = false;
  Str stem_{nullptr, 0};

  int line_ = 0;
  Section kind_ = Section::kNone;
  int index_ = 0;        // of the current container, source, rod or track
  int header_line_ = 0;  // of the current section
  uint32_t seen_ = 0;    // keys given in the current section
  int key_line_[kMaxSectionKeys] = {};
  int scene_line_ = 0;
  int last_row_line_ = 0;
  int track_count_ = 0;
  TrackSection tracks_[kMaxTracks] = {};
  // Species names the solutions use, in order of first use (SolutionPart::species indexes
  // them until BindSpecies), and the [species] sections (in SceneDesc::species as read).
  char species_ref_[kMaxSpecies][kNameCapacity] = {};
  int species_ref_line_[kMaxSpecies] = {};
  int species_ref_count_ = 0;
  int solution_line_ = 0;  // the first solution = (refused without `chemistry`)

  char label_[64] = {};
  char detail_[200] = {};
};

}  // namespace scene_detail
}  // namespace shizuku
