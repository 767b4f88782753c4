// The scene-file reader (CONTRACT.md "Scene files"): one pass over the text, line by line,
// straight into a caller-provided SceneDesc. No heap, no libc, no floating point: every
// number becomes a Dec (value x 10^6, rounded half away from zero), so that a scene gives
// bit-identical inputs on every machine. The first error stops the reader and is reported
// as one line "FILE:LINE: [section] key: text (detail)".
#include "shizuku/scene.h"

#include <climits>
#include <cstddef>
#include <cstdint>

#include "shizuku/decimal.h"
#include "text_format.h"

namespace shizuku {

const char* SceneError_Text(SceneError e) {
  switch (e) {
#define SHIZUKU_X(code, text) \
  case SceneError::code:      \
    return text;
    SHIZUKU_SCENE_ERRORS(SHIZUKU_X)
#undef SHIZUKU_X
  }
  return "unknown error";
}

namespace {

constexpr int64_t kE6 = 1000000;                  // one unit as a Dec
constexpr size_t kMaxLineBytes = 1023;            // longer lines are refused (kLineTooLong)
constexpr int64_t kMaxCapacityUl = 30000 * 1000;  // 30 L: what Q16.16 volumes can hold

// ---- Byte slices of the text ------------------------------------------------------------

struct Str {
  const char* p;
  size_t n;
};

bool IsSpace(char c) {
  return c == ' ' || c == '\t' || c == '\r';
}
bool IsDigit(char c) {
  return c >= '0' && c <= '9';
}
bool IsAlpha(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z');
}
bool IsNameChar(char c) {
  return IsAlpha(c) || IsDigit(c) || c == '_' || c == '-';
}
bool IsKeyChar(char c) {
  return IsAlpha(c) || IsDigit(c) || c == '_';
}

/// Length of a 0-terminated string. The bound (far above any file name) also keeps the
/// compiler from turning the loop into a call of libc's strlen.
size_t Length(const char* s) {
  constexpr size_t kBound = size_t{1} << 20;
  size_t n = 0;
  if (s != nullptr) {
    while (n < kBound && s[n] != 0) ++n;
  }
  return n;
}

Str Cstr(const char* s) {
  return Str{s, Length(s)};
}

Str Sub(Str s, size_t from, size_t to) {
  return Str{s.p + from, to - from};
}

Str Trim(Str s) {
  while (s.n > 0 && IsSpace(s.p[0])) {
    ++s.p;
    --s.n;
  }
  while (s.n > 0 && IsSpace(s.p[s.n - 1])) --s.n;
  return s;
}

/// Index of the first `c` in `s`, or s.n.
size_t Find(Str s, char c) {
  size_t i = 0;
  while (i < s.n && s.p[i] != c) ++i;
  return i;
}

bool Eq(Str s, const char* lit) {
  size_t i = 0;
  for (; i < s.n; ++i) {
    if (lit[i] == 0 || lit[i] != s.p[i]) return false;
  }
  return lit[i] == 0;
}

/// Splits off the next run of non-blank bytes; false when only blanks are left.
bool NextToken(Str* rest, Str* token) {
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

int CountTokens(Str s) {
  int n = 0;
  Str token;
  while (NextToken(&s, &token)) ++n;
  return n;
}

bool IsValidName(Str s) {
  if (s.n < 1 || s.n >= static_cast<size_t>(kNameCapacity)) return false;
  for (size_t i = 0; i < s.n; ++i) {
    if (!IsNameChar(s.p[i])) return false;
  }
  return true;
}

/// Copies `s` into a 0-terminated buffer of `capacity` bytes, cutting it if needed.
void CopyTo(char* dst, size_t capacity, Str s) {
  size_t n = s.n < capacity - 1 ? s.n : capacity - 1;
  for (size_t i = 0; i < n; ++i) dst[i] = s.p[i];
  dst[n] = 0;
}

/// Levenshtein distance of short words (for "did you mean"); large when either is long.
int EditDistance(Str a, const char* b) {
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
const char* Suggest(Str s, const char* const* words, int count) {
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

Num ParseDec(Str s, int64_t* out) {
  return Decimal_Parse(s.p, s.n, out);
}

// ---- 128-bit products for container capacities (no __int128: 32-bit ARM has none) ------

struct U128 {
  uint64_t hi, lo;
};

U128 Mul64(uint64_t a, uint64_t b) {
  const uint64_t a0 = a & 0xFFFFFFFFu, a1 = a >> 32, b0 = b & 0xFFFFFFFFu, b1 = b >> 32;
  const uint64_t p00 = a0 * b0, p01 = a0 * b1, p10 = a1 * b0, p11 = a1 * b1;
  const uint64_t mid = (p00 >> 32) + (p01 & 0xFFFFFFFFu) + (p10 & 0xFFFFFFFFu);
  return U128{p11 + (p01 >> 32) + (p10 >> 32) + (mid >> 32), (mid << 32) | (p00 & 0xFFFFFFFFu)};
}

U128 Add(U128 a, U128 b) {
  const uint64_t lo = a.lo + b.lo;
  return U128{a.hi + b.hi + (lo < a.lo ? 1u : 0u), lo};
}

/// a x m, when the product fits 128 bits.
U128 Mul(U128 a, uint64_t m) {
  U128 r = Mul64(a.lo, m);
  r.hi += a.hi * m;
  return r;
}

/// floor(a / d) by shift and subtract; needs a.hi < d (the quotient fits 64 bits).
uint64_t Div(U128 a, uint64_t d) {
  uint64_t r = a.hi;
  uint64_t q = 0;
  for (int bit = 63; bit >= 0; --bit) {
    const bool carry = (r >> 63) != 0;
    r = (r << 1) | ((a.lo >> bit) & 1u);
    q <<= 1;
    if (carry || r >= d) {
      r -= d;
      q |= 1u;
    }
  }
  return q;
}

/// Upright inner capacity of a container, in µL, exact to the µL (pi = 103993/33102, whose
/// relative error is 2e-10). Dimensions must already be checked (positive, <= 200 cm).
int64_t InnerCapacityUl(const ContainerDesc& c) {
  // Lengths are Dec (cm x 10^6), so a product of three is in 10^-18 cm^3 = 10^-15 µL.
  constexpr uint64_t kScaleA = 1000000000000u;  // 10^12, then 10^3 x the rest
  if (c.shape == Shape::kBox) {
    const U128 v =
        Mul(Mul64(static_cast<uint64_t>(c.size.x.e6), static_cast<uint64_t>(c.size.y.e6)),
            static_cast<uint64_t>(c.size.z.e6));
    return static_cast<int64_t>((Div(v, kScaleA) + 500u) / 1000u);
  }
  // A solid of revolution is a stack of frustums: pi/3 x sum dz (r1^2 + r1 r2 + r2^2).
  Dec z[kMaxProfilePoints], r[kMaxProfilePoints];
  int n = 2;
  z[0].e6 = 0;
  if (c.shape == Shape::kProfile) {
    n = c.profile_count;
    for (int i = 0; i < n; ++i) {
      z[i] = c.profile_z[i];
      r[i] = c.profile_r[i];
    }
  } else {
    z[1] = c.height;
    r[0] = c.shape == Shape::kCylinder ? c.radius : c.radius_bottom;
    r[1] = c.shape == Shape::kCylinder ? c.radius : c.radius_top;
  }
  U128 sum{0, 0};
  for (int i = 1; i < n; ++i) {
    const uint64_t r1 = static_cast<uint64_t>(r[i - 1].e6), r2 = static_cast<uint64_t>(r[i].e6);
    const uint64_t dz = static_cast<uint64_t>(z[i].e6 - z[i - 1].e6);
    sum = Add(sum, Mul64(r1 * r1 + r1 * r2 + r2 * r2, dz));
  }
  constexpr uint64_t kPiNum = 103993u, kPiDen = 33102u;
  constexpr uint64_t kRest = kPiDen * 3u * 1000u;
  return static_cast<int64_t>((Div(Mul(sum, kPiNum), kScaleA) + kRest / 2u) / kRest);
}

// ---- What each section accepts ----------------------------------------------------------

enum class Section : uint8_t { kNone, kScene, kContainer, kSource, kTrack };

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
  kSkCount
};
constexpr KeyInfo kSceneKeys[kSkCount] = {
    {"name", 0, false, 0, 0, nullptr},
    {"step_hz", 1, true, 30 * kE6, 240 * kE6, nullptr},
    {"gravity", 3, false, -100000 * kE6, 100000 * kE6, "x y z"},
    {"ground_y", 1, false, -1000 * kE6, 1000 * kE6, nullptr},
    {"seed", 1, true, 0, 4294967295 * kE6, nullptr},
    {"duration", 1, false, 0, 86400 * kE6, nullptr},
    {"particles_per_ml", 1, true, 1 * kE6, 1000 * kE6, nullptr},
    {"model", 0, false, 0, 0, nullptr},
    {"features", 0, false, 0, 0, nullptr},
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
  kCkCount
};
constexpr int64_t kMinSize = kE6 / 10, kMaxSize = 200 * kE6;  // 0.1..200 cm
constexpr KeyInfo kContainerKeys[kCkCount] = {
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
    {"volume", 1, false, 0, 30000 * kE6, nullptr},
    {"color", 4, false, 0, kE6, "r g b a"},
    {"movable", 0, false, 0, 0, nullptr},
};
/// Keys that give a container's dimensions; which of them a shape takes.
constexpr uint32_t kDimensionKeys = (1u << kCkRadius) | (1u << kCkRadiusBottom) |
                                    (1u << kCkRadiusTop) | (1u << kCkHeight) | (1u << kCkSize) |
                                    (1u << kCkProfile);
constexpr int kShapeCount = 4;
constexpr const char* kShapeWords[kShapeCount] = {"cylinder", "frustum", "box", "profile"};
constexpr uint32_t kShapeKeys[kShapeCount] = {
    (1u << kCkRadius) | (1u << kCkHeight),
    (1u << kCkRadiusBottom) | (1u << kCkRadiusTop) | (1u << kCkHeight),
    (1u << kCkSize),
    (1u << kCkProfile),
};
constexpr const char* kShapeNeeds[kShapeCount] = {
    "a cylinder needs radius and height",
    "a frustum needs radius_bottom, radius_top and height",
    "a box needs size = width height depth",
    "a profile needs profile = z r, z r, ... (from the bottom up)",
};

enum SourceKey { kSoPosition, kSoRate, kSoVelocity, kSoColor, kSoOpen, kSoCount };
constexpr KeyInfo kSourceKeys[kSoCount] = {
    {"position", 3, false, -10000 * kE6, 10000 * kE6, "x y z"},
    {"rate", 1, false, 0, 5000 * kE6, nullptr},
    {"velocity", 3, false, -100000 * kE6, 100000 * kE6, "x y z"},
    {"color", 4, false, 0, kE6, "r g b a"},
    {"open", 0, false, 0, 0, nullptr},
};

constexpr int kTrackColumns = 7;
constexpr KeyInfo kTrackColumn[kTrackColumns] = {
    {"t", 1, false, 0, 86400 * kE6, nullptr},
    {"x", 1, false, -10000 * kE6, 10000 * kE6, nullptr},
    {"y", 1, false, -10000 * kE6, 10000 * kE6, nullptr},
    {"z", 1, false, -10000 * kE6, 10000 * kE6, nullptr},
    {"theta", 1, false, -360 * kE6, 360 * kE6, nullptr},
    {"phi", 1, false, -360 * kE6, 360 * kE6, nullptr},
    {"psi", 1, false, -360 * kE6, 360 * kE6, nullptr},
};

constexpr const char* kModelWords[] = {"key", "conventional"};
constexpr const char* kFeatureWords[] = {"splash", "waves", "color", "vortex", "flows", "none"};
constexpr uint32_t kFeatureBits[] = {kFeatureSplash, kFeatureWaves, kFeatureColor,
                                     kFeatureVortex, kFeatureFlows, 0u};
constexpr const char* kBoolWords[] = {"yes", "no", "true", "false", "1", "0"};
constexpr const char* kSectionWords[] = {"scene", "container", "source", "track"};

constexpr int64_t kMaxOpenTime = 86400 * kE6;
constexpr Rgba kWaterColor = {{800000}, {900000}, {1000000}, {350000}};

/// A [track NAME] section, until the end of the file says which container it moves.
struct TrackSection {
  char name[kNameCapacity];
  int line;
  int first;
  int count;
};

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

  bool Run() {
    SetDefaults();
    size_t pos = 0;
    while (pos < length_) {
      ++line_;
      const size_t start = pos;
      while (pos < length_ && text_[pos] != '\n') ++pos;
      size_t end = pos;
      if (pos < length_) ++pos;
      if (end > start && text_[end - 1] == '\r') --end;
      Str s{text_ + start, end - start};
      if (s.n > kMaxLineBytes) {
        Detail().Uint(s.n).Text(" bytes; a line may hold at most 1023");
        return FailKey(SceneError::kLineTooLong, line_, Str{nullptr, 0});
      }
      if (line_ == 1 && s.n >= 3 && static_cast<unsigned char>(s.p[0]) == 0xEFu &&
          static_cast<unsigned char>(s.p[1]) == 0xBBu &&
          static_cast<unsigned char>(s.p[2]) == 0xBFu) {
        s = Sub(s, 3, s.n);  // a UTF-8 byte-order mark
      }
      if (!Line(s)) return false;
    }
    if (!EndSection()) return false;
    if (!BindTracks()) return false;
    st_->code = SceneError::kOk;
    st_->line = 0;
    st_->key[0] = 0;
    TextBuilder(st_->message, sizeof st_->message).Text(SceneError_Text(SceneError::kOk));
    return true;
  }

 private:
  // -- Messages --

  /// Clears and returns the detail of the next error (the text in parentheses).
  TextBuilder Detail() { return TextBuilder(detail_, sizeof detail_); }

  /// An error about `key` (may be empty) on `line`.
  bool FailKey(SceneError code, int line, Str key) { return Fail(code, line, key, false); }
  /// An error about the section as a whole; `word` is the section word ("container").
  bool FailSection(SceneError code, int line, const char* word) {
    return Fail(code, line, Cstr(word), true);
  }

  bool Fail(SceneError code, int line, Str key, bool section_level) {
    st_->code = code;
    st_->line = line;
    CopyTo(st_->key, sizeof st_->key, key);
    TextBuilder m(st_->message, sizeof st_->message);
    if (file_cut_) m.Text("...");
    m.Text(file_.p, file_.n);
    if (line > 0) m.Char(':').Int(line);
    m.Text(": ");
    if (label_[0] != 0) m.Text(label_).Char(' ');
    if (key.n > 0 && !section_level) m.Text(key.p, key.n).Text(": ");
    m.Text(SceneError_Text(code));
    if (detail_[0] != 0) m.Text(" (").Text(detail_).Char(')');
    return false;
  }

  void SetLabel(const char* kind, const char* name) {
    TextBuilder b(label_, sizeof label_);
    b.Char('[').Text(kind);
    if (name != nullptr) b.Char(' ').Text(name);
    b.Char(']');
  }

  void SetLabelRaw(Str header) {
    TextBuilder b(label_, sizeof label_);
    if (header.n > 48) {
      b.Text(header.p, 44).Text("...");
    } else {
      b.Text(header.p, header.n);
    }
  }

  /// Lists words for a message: "a, b or c".
  static void ListWords(TextBuilder& b, const char* const* words, int count) {
    for (int i = 0; i < count; ++i) {
      if (i > 0) b.Text(i + 1 == count ? " or " : ", ");
      b.Text(words[i]);
    }
  }

  // -- Defaults --

  static Str Stem(Str path) {
    size_t base = 0;
    for (size_t i = 0; i < path.n; ++i) {
      if (path.p[i] == '/' || path.p[i] == '\\') base = i + 1;
    }
    Str name = Sub(path, base, path.n);
    size_t dot = name.n;
    for (size_t i = 1; i < name.n; ++i) {
      if (name.p[i] == '.') dot = i;
    }
    name.n = dot;
    return IsValidName(name) ? name : Cstr("scene");
  }

  void SetDefaults() {
    unsigned char* bytes = reinterpret_cast<unsigned char*>(out_);
    for (size_t i = 0; i < sizeof(SceneDesc); ++i) bytes[i] = 0;
    CopyTo(out_->name, sizeof out_->name, stem_);
    out_->step_hz = 60;
    out_->gravity = Dec3{{0}, {-980665000}, {0}};
    out_->ground_y.e6 = 0;
    out_->seed = 1;
    out_->particles_per_ml = 10;
    out_->duration.e6 = 10 * kE6;
    out_->model = ModelKind::kKey;
    out_->features = 0;
  }

  // -- Lines --

  bool Line(Str s) {
    const size_t hash = Find(s, '#');
    s = Trim(Sub(s, 0, hash));
    if (s.n == 0) return true;
    if (s.p[0] == '[') return EndSection() && Header(s);
    if (kind_ == Section::kTrack) return TrackRow(s);
    return KeyValue(s);
  }

  bool Header(Str s) {
    SetLabelRaw(s);
    kind_ = Section::kNone;
    const size_t close = Find(s, ']');
    if (close == s.n || close + 1 != s.n) {
      label_[0] = 0;  // not a header: quote the line instead
      TextBuilder d = Detail();
      d.Quoted(s.p, s.n).Text(close == s.n ? " has no closing ]" : " goes on after ]");
      d.Text("; a section header is [kind] or [kind NAME]");
      return FailKey(SceneError::kSyntax, line_, Str{nullptr, 0});
    }
    Str inner = Trim(Sub(s, 1, close));
    Str word{inner.p, 0};
    Str rest = inner;
    NextToken(&rest, &word);
    rest = Trim(rest);

    if (Eq(word, "scene")) {
      if (rest.n > 0) {
        Detail().Text("[scene] takes no name; give the scene's name as name = ...");
        return FailSection(SceneError::kSyntax, line_, "scene");
      }
      if (scene_line_ > 0) {
        Detail().Text("the first [scene] is on line ").Int(scene_line_);
        return FailSection(SceneError::kDuplicateName, line_, "scene");
      }
      scene_line_ = line_;
      return Begin(Section::kScene, "scene", nullptr);
    }
    const bool container = Eq(word, "container"), source = Eq(word, "source"),
               track = Eq(word, "track");
    if (!container && !source && !track) {
      TextBuilder d = Detail();
      if (const char* guess = Suggest(word, kSectionWords, 4)) {
        d.Text("did you mean [").Text(guess).Text("]? ");
      }
      d.Text("sections are [scene], [container NAME], [source NAME] and [track NAME]");
      return Fail(SceneError::kUnknownSection, line_, word, true);
    }
    const char* kind = container ? "container" : source ? "source" : "track";
    if (rest.n == 0) {
      Detail().Text("a [").Text(kind).Text("] needs a name: [").Text(kind).Text(" NAME]");
      return FailSection(SceneError::kBadName, line_, kind);
    }
    if (!IsValidName(rest)) {
      Detail()
          .Quoted(rest.p, rest.n)
          .Text(": a name is 1..31 characters from A-Z a-z 0-9 _ - (no spaces)");
      return FailSection(SceneError::kBadName, line_, kind);
    }
    if (track) return BeginTrack(rest);
    for (int i = 0; i < out_->container_count; ++i) {
      if (Eq(rest, out_->containers[i].name)) {
        Detail()
            .Text("[container ")
            .Text(rest.p, rest.n)
            .Text("] is on line ")
            .Int(out_->containers[i].line)
            .Text("; containers and sources share one set of names");
        return FailSection(SceneError::kDuplicateName, line_, kind);
      }
    }
    for (int i = 0; i < out_->source_count; ++i) {
      if (Eq(rest, out_->sources[i].name)) {
        Detail()
            .Text("[source ")
            .Text(rest.p, rest.n)
            .Text("] is on line ")
            .Int(out_->sources[i].line)
            .Text("; containers and sources share one set of names");
        return FailSection(SceneError::kDuplicateName, line_, kind);
      }
    }
    if (container) {
      if (out_->container_count >= kMaxContainers) {
        Detail().Text("this build holds at most ").Int(kMaxContainers).Text(" containers");
        return FailSection(SceneError::kTooMany, line_, kind);
      }
      index_ = out_->container_count++;
      ContainerDesc& c = out_->containers[index_];
      CopyTo(c.name, sizeof c.name, rest);
      c.wall.e6 = kE6 / 5;
      c.color = kWaterColor;
      c.line = line_;
      return Begin(Section::kContainer, kind, c.name);
    }
    if (out_->source_count >= kMaxSources) {
      Detail().Text("this build holds at most ").Int(kMaxSources).Text(" sources");
      return FailSection(SceneError::kTooMany, line_, kind);
    }
    index_ = out_->source_count++;
    SourceDesc& src = out_->sources[index_];
    CopyTo(src.name, sizeof src.name, rest);
    src.color = kWaterColor;
    src.line = line_;
    return Begin(Section::kSource, kind, src.name);
  }

  bool BeginTrack(Str name) {
    for (int i = 0; i < track_count_; ++i) {
      if (Eq(name, tracks_[i].name)) {
        Detail()
            .Text("container ")
            .Text(name.p, name.n)
            .Text(" already has a track (line ")
            .Int(tracks_[i].line)
            .Text("); a container has at most one");
        return FailSection(SceneError::kDuplicateName, line_, "track");
      }
    }
    if (track_count_ >= kMaxContainers) {
      Detail().Text("at most ").Int(kMaxContainers).Text(" tracks, one per container");
      return FailSection(SceneError::kTooMany, line_, "track");
    }
    index_ = track_count_++;
    TrackSection& t = tracks_[index_];
    CopyTo(t.name, sizeof t.name, name);
    t.line = line_;
    t.first = out_->track_key_count;
    t.count = 0;
    return Begin(Section::kTrack, "track", t.name);
  }

  bool Begin(Section kind, const char* word, const char* name) {
    kind_ = kind;
    header_line_ = line_;
    seen_ = 0;
    SetLabel(word, name);
    return true;
  }

  bool KeyValue(Str s) {
    const size_t eq = Find(s, '=');
    if (eq == s.n) {
      TextBuilder d = Detail();
      d.Text("expected ");
      if (kind_ == Section::kNone) d.Text("a [section] header or ");
      d.Text("key = value, found ").Quoted(s.p, s.n);
      return FailKey(SceneError::kSyntax, line_, Str{nullptr, 0});
    }
    const Str key = Trim(Sub(s, 0, eq));
    const Str value = Trim(Sub(s, eq + 1, s.n));
    bool word = key.n > 0;
    for (size_t i = 0; i < key.n; ++i) word = word && IsKeyChar(key.p[i]);
    if (!word) {
      Detail().Quoted(key.p, key.n).Text(" is not a key; keys are words such as radius or step_hz");
      return FailKey(SceneError::kSyntax, line_, Str{nullptr, 0});
    }
    if (kind_ == Section::kNone) {
      Detail().Text(
          "a key before any section; put it under [scene], [container NAME] or [source NAME]");
      return FailKey(SceneError::kSyntax, line_, key);
    }
    const KeyInfo* keys = kind_ == Section::kScene       ? kSceneKeys
                          : kind_ == Section::kContainer ? kContainerKeys
                                                         : kSourceKeys;
    const int count = kind_ == Section::kScene       ? static_cast<int>(kSkCount)
                      : kind_ == Section::kContainer ? static_cast<int>(kCkCount)
                                                     : static_cast<int>(kSoCount);
    int id = -1;
    for (int i = 0; i < count && id < 0; ++i) {
      if (Eq(key, keys[i].name)) id = i;
    }
    if (id < 0) {
      const char* names[kCkCount];
      for (int i = 0; i < count; ++i) names[i] = keys[i].name;
      TextBuilder d = Detail();
      if (const char* guess = Suggest(key, names, count)) {
        d.Text("did you mean ").Text(guess).Text("?");
      } else {
        d.Text("known: ");
        for (int i = 0; i < count; ++i) d.Text(i > 0 ? " " : "").Text(names[i]);
      }
      return FailKey(SceneError::kUnknownKey, line_, key);
    }
    if ((seen_ & (1u << id)) != 0) {
      Detail().Text("already given on line ").Int(key_line_[id]);
      return FailKey(SceneError::kDuplicateKey, line_, key);
    }
    seen_ |= 1u << id;
    key_line_[id] = line_;
    switch (kind_) {
      case Section::kScene:
        return SceneValue(id, key, value);
      case Section::kContainer:
        return ContainerValue(id, key, value);
      default:
        return SourceValue(id, key, value);
    }
  }

  // -- Values --

  /// Reads exactly k.count numbers from `value` into v[], checking whole-ness and range.
  bool Numbers(const KeyInfo& k, Str key, Str value, int64_t* v) {
    Str rest = value, token;
    int n = 0;
    while (NextToken(&rest, &token)) {
      if (n < k.count) {
        const Num r = ParseDec(token, &v[n]);
        if (r == Num::kBad) {
          Detail().Quoted(token.p, token.n).Text(" is not a number");
          return FailKey(SceneError::kBadNumber, line_, key);
        }
        if (r == Num::kTooBig) {
          Detail()
              .Quoted(token.p, token.n)
              .Text(" is far outside ")
              .Micro(k.lo)
              .Text("..")
              .Micro(k.hi);
          return FailKey(SceneError::kOutOfRange, line_, key);
        }
      }
      ++n;
    }
    if (n != k.count) {
      TextBuilder d = Detail();
      d.Text("expected ").Int(k.count).Text(k.count == 1 ? " number" : " numbers");
      if (k.parts != nullptr) d.Text(" (").Text(k.parts).Text(")");
      d.Text(", found ").Int(n);
      return FailKey(SceneError::kBadNumber, line_, key);
    }
    for (int i = 0; i < n; ++i) {
      if (k.integer && v[i] % kE6 != 0) {
        Detail().Micro(v[i]).Text(" is not a whole number");
        return FailKey(SceneError::kBadNumber, line_, key);
      }
      if (v[i] < k.lo || v[i] > k.hi) {
        TextBuilder d = Detail();
        if (k.parts == nullptr) {
          d.Micro(k.lo).Text("..").Micro(k.hi);
        } else {
          Str part{nullptr, 0}, parts = Cstr(k.parts);
          for (int j = 0; j <= i; ++j) NextToken(&parts, &part);
          d.Text("each of ").Text(k.parts).Text(" in ").Micro(k.lo).Text("..").Micro(k.hi);
          d.Text("; ").Text(part.p, part.n).Text(" is ").Micro(v[i]);
        }
        return FailKey(SceneError::kOutOfRange, line_, key);
      }
    }
    return true;
  }

  /// The index of the one word of `words` that `value` is; fails (kBadWord) otherwise.
  bool OneWord(Str key, Str value, const char* const* words, int count, int* index) {
    for (int i = 0; i < count; ++i) {
      if (Eq(value, words[i])) {
        *index = i;
        return true;
      }
    }
    return BadWord(key, value, words, count);
  }

  bool BadWord(Str key, Str word, const char* const* words, int count) {
    TextBuilder d = Detail();
    if (word.n == 0) {
      d.Text("no value");
    } else {
      d.Quoted(word.p, word.n);
    }
    if (Find(word, ',') != word.n) {
      d.Text("; separate words with spaces, not commas");
    } else if (const char* guess = word.n > 0 ? Suggest(word, words, count) : nullptr) {
      d.Text("; did you mean ").Text(guess).Text("?");
    } else {
      d.Text("; expected ");
      ListWords(d, words, count);
    }
    return FailKey(SceneError::kBadWord, line_, key);
  }

  bool SceneValue(int id, Str key, Str value) {
    int64_t v[3] = {};
    const KeyInfo& k = kSceneKeys[id];
    if (k.count > 0 && !Numbers(k, key, value, v)) return false;
    switch (id) {
      case kSkName:
        if (!IsValidName(value)) {
          Detail()
              .Quoted(value.p, value.n)
              .Text(": a name is 1..31 characters from A-Z a-z 0-9 _ - (no spaces)");
          return FailKey(SceneError::kBadName, line_, key);
        }
        CopyTo(out_->name, sizeof out_->name, value);
        return true;
      case kSkStepHz:
        out_->step_hz = static_cast<int>(v[0] / kE6);
        return true;
      case kSkGravity:
        out_->gravity = Dec3{{v[0]}, {v[1]}, {v[2]}};
        return true;
      case kSkGroundY:
        out_->ground_y.e6 = v[0];
        return true;
      case kSkSeed:
        out_->seed = static_cast<uint32_t>(v[0] / kE6);
        return true;
      case kSkDuration:
        out_->duration.e6 = v[0];
        return true;
      case kSkParticlesPerMl:
        out_->particles_per_ml = static_cast<int>(v[0] / kE6);
        return true;
      case kSkModel: {
        int m = 0;
        if (!OneWord(key, value, kModelWords, 2, &m)) return false;
        out_->model = m == 0 ? ModelKind::kKey : ModelKind::kConventional;
        return true;
      }
      default: {  // features
        uint32_t bits = 0;
        Str rest = value, token;
        while (NextToken(&rest, &token)) {
          int f = -1;
          for (int i = 0; i < 6 && f < 0; ++i) {
            if (Eq(token, kFeatureWords[i])) f = i;
          }
          if (f < 0) return BadWord(key, token, kFeatureWords, 6);
          bits |= kFeatureBits[f];
        }
        out_->features = bits;
        return true;
      }
    }
  }

  bool ContainerValue(int id, Str key, Str value) {
    if (!ContainerKeyValue(id, key, value)) return false;
    return !Seen(kCkShape) || ForeignDimension(out_->containers[index_]);
  }

  bool ContainerKeyValue(int id, Str key, Str value) {
    ContainerDesc& c = out_->containers[index_];
    int64_t v[4] = {};
    const KeyInfo& k = kContainerKeys[id];
    if (k.count > 0 && !Numbers(k, key, value, v)) return false;
    switch (id) {
      case kCkShape: {
        int s = 0;
        if (!OneWord(key, value, kShapeWords, kShapeCount, &s)) return false;
        c.shape = static_cast<Shape>(s);
        return true;
      }
      case kCkRadius:
        c.radius.e6 = v[0];
        return true;
      case kCkRadiusBottom:
        c.radius_bottom.e6 = v[0];
        return true;
      case kCkRadiusTop:
        c.radius_top.e6 = v[0];
        return true;
      case kCkHeight:
        c.height.e6 = v[0];
        return true;
      case kCkSize:
        c.size = Dec3{{v[0]}, {v[1]}, {v[2]}};
        return true;
      case kCkProfile:
        return Profile(c, key, value);
      case kCkWall:
        c.wall.e6 = v[0];
        return true;
      case kCkPosition:
        c.position = Dec3{{v[0]}, {v[1]}, {v[2]}};
        return true;
      case kCkTilt:
        c.theta.e6 = v[0];
        c.phi.e6 = v[1];
        return true;
      case kCkHeading:
        c.heading.e6 = v[0];
        return true;
      case kCkVolume:
        c.volume_ul = (v[0] + 500) / 1000;  // mL x 10^6 -> µL, half away from zero (v >= 0)
        return true;
      case kCkColor:
        c.color = Rgba{{v[0]}, {v[1]}, {v[2]}, {v[3]}};
        return true;
      default: {  // movable
        int b = 0;
        if (!OneWord(key, value, kBoolWords, 6, &b)) return false;
        c.movable = b % 2 == 0;
        return true;
      }
    }
  }

  /// profile = z r, z r, ...: from the inner bottom (z = 0) up, z strictly increasing.
  bool Profile(ContainerDesc& c, Str key, Str value) {
    constexpr KeyInfo kPair = {"profile", 2, false, 0, kMaxSize, "z r"};
    int n = 0;
    Str rest = value;
    for (;;) {
      const size_t comma = Find(rest, ',');
      const Str piece = Sub(rest, 0, comma);
      if (n == kMaxProfilePoints) {
        Detail().Text("this build holds at most ").Int(kMaxProfilePoints).Text(" \"z r\" pairs");
        return FailKey(SceneError::kTooMany, line_, key);
      }
      if (CountTokens(piece) != 2) {
        Detail()
            .Text("pair ")
            .Int(n + 1)
            .Text(" is ")
            .Quoted(Trim(piece).p, Trim(piece).n)
            .Text("; a profile is pairs \"z r\" separated by commas, e.g. 0 5, 6 5, 10 1.5");
        return FailKey(SceneError::kBadNumber, line_, key);
      }
      int64_t zr[2] = {};
      if (!Numbers(kPair, key, piece, zr)) return false;
      if (n == 0 && zr[0] != 0) {
        Detail().Text("the first z must be 0 (the inner bottom), not ").Micro(zr[0]);
        return FailKey(SceneError::kOutOfRange, line_, key);
      }
      if (n > 0 && zr[0] <= c.profile_z[n - 1].e6) {
        Detail()
            .Text("z must increase from pair to pair: ")
            .Micro(zr[0])
            .Text(" after ")
            .Micro(c.profile_z[n - 1].e6);
        return FailKey(SceneError::kOutOfRange, line_, key);
      }
      if (zr[1] < kMinSize) {
        Detail().Text("r in 0.1..200; pair ").Int(n + 1).Text(" has r ").Micro(zr[1]);
        return FailKey(SceneError::kOutOfRange, line_, key);
      }
      c.profile_z[n].e6 = zr[0];
      c.profile_r[n].e6 = zr[1];
      ++n;
      if (comma == rest.n) break;
      rest = Sub(rest, comma + 1, rest.n);
    }
    if (n < 2) {
      Detail().Text("a profile needs at least 2 pairs \"z r\", e.g. 0 5, 10 5");
      return FailKey(SceneError::kBadNumber, line_, key);
    }
    if (c.profile_z[n - 1].e6 < kMinSize) {
      Detail().Text("the last z is the inner height, 0.1..200; here ").Micro(c.profile_z[n - 1].e6);
      return FailKey(SceneError::kOutOfRange, line_, key);
    }
    c.profile_count = n;
    return true;
  }

  bool SourceValue(int id, Str key, Str value) {
    SourceDesc& src = out_->sources[index_];
    int64_t v[4] = {};
    const KeyInfo& k = kSourceKeys[id];
    if (k.count > 0 && !Numbers(k, key, value, v)) return false;
    switch (id) {
      case kSoPosition:
        src.position = Dec3{{v[0]}, {v[1]}, {v[2]}};
        return true;
      case kSoRate:
        src.rate.e6 = v[0];
        return true;
      case kSoVelocity:
        src.velocity = Dec3{{v[0]}, {v[1]}, {v[2]}};
        return true;
      case kSoColor:
        src.color = Rgba{{v[0]}, {v[1]}, {v[2]}, {v[3]}};
        return true;
      default:
        return Open(src, key, value);
    }
  }

  /// open = a-b c-d ...: seconds, 0 <= a < b <= 86400, in order, not overlapping.
  bool Open(SourceDesc& src, Str key, Str value) {
    Str rest = value, token;
    int n = 0;
    while (NextToken(&rest, &token)) {
      // The separator is the first '-' that is neither a leading sign nor an exponent's.
      size_t dash = 1;
      while (dash < token.n &&
             !(token.p[dash] == '-' && token.p[dash - 1] != 'e' && token.p[dash - 1] != 'E')) {
        ++dash;
      }
      int64_t a = 0, b = 0;
      const Num ra = dash < token.n ? ParseDec(Sub(token, 0, dash), &a) : Num::kBad;
      const Num rb = dash < token.n ? ParseDec(Sub(token, dash + 1, token.n), &b) : Num::kBad;
      if (ra == Num::kBad || rb == Num::kBad) {
        Detail()
            .Quoted(token.p, token.n)
            .Text(" is not an interval a-b; write the open times as e.g. open = 0-4 6-9.5");
        return FailKey(SceneError::kBadNumber, line_, key);
      }
      if (ra == Num::kTooBig || rb == Num::kTooBig || a < 0 || b > kMaxOpenTime || a >= b) {
        Detail().Quoted(token.p, token.n).Text(": each interval a-b needs 0 <= a < b <= 86400");
        return FailKey(SceneError::kOutOfRange, line_, key);
      }
      if (n > 0 && a < src.open[n - 1].to.e6) {
        Detail()
            .Quoted(token.p, token.n)
            .Text(" starts before the interval ahead of it ends (")
            .Micro(src.open[n - 1].to.e6)
            .Text(" s); intervals go in order, without overlap");
        return FailKey(SceneError::kOutOfRange, line_, key);
      }
      if (n == kMaxOpenIntervals) {
        Detail()
            .Text("this build holds at most ")
            .Int(kMaxOpenIntervals)
            .Text(" open intervals per source");
        return FailKey(SceneError::kTooMany, line_, key);
      }
      src.open[n].from.e6 = a;
      src.open[n].to.e6 = b;
      ++n;
    }
    if (n == 0) {
      Detail().Text("expected intervals a-b in seconds, e.g. open = 0-4 6-9.5");
      return FailKey(SceneError::kBadNumber, line_, key);
    }
    src.has_open = true;
    src.open_count = n;
    return true;
  }

  /// One line of a [track]: "t x y z theta phi psi".
  bool TrackRow(Str s) {
    const Str no_key{nullptr, 0};
    if (Find(s, '=') != s.n) {
      Detail().Text("a [track] holds rows \"t x y z theta phi psi\", not key = value");
      return FailKey(SceneError::kSyntax, line_, no_key);
    }
    int64_t v[kTrackColumns] = {};
    Str rest = s, token;
    int n = 0;
    while (NextToken(&rest, &token)) {
      if (n < kTrackColumns) {
        const KeyInfo& col = kTrackColumn[n];
        const Num r = ParseDec(token, &v[n]);
        if (r == Num::kBad) {
          Detail().Quoted(token.p, token.n).Text(" is not a number");
          return FailKey(SceneError::kBadNumber, line_, Cstr(col.name));
        }
        if (r == Num::kTooBig || v[n] < col.lo || v[n] > col.hi) {
          Detail().Micro(col.lo).Text("..").Micro(col.hi);
          return FailKey(SceneError::kOutOfRange, line_, Cstr(col.name));
        }
      }
      ++n;
    }
    if (n != kTrackColumns) {
      Detail().Text("a track row is 7 numbers \"t x y z theta phi psi\"; found ").Int(n);
      return FailSection(SceneError::kBadNumber, line_, "track");
    }
    TrackSection& t = tracks_[index_];
    if (t.count > 0 && v[0] <= out_->track_keys[t.first + t.count - 1].t.e6) {
      Detail()
          .Text("t = ")
          .Micro(v[0])
          .Text(" comes after t = ")
          .Micro(out_->track_keys[t.first + t.count - 1].t.e6)
          .Text(" on line ")
          .Int(last_row_line_);
      return FailKey(SceneError::kTrackOrder, line_, Cstr("t"));
    }
    if (out_->track_key_count >= kMaxTrackKeys) {
      Detail()
          .Text("this build holds at most ")
          .Int(kMaxTrackKeys)
          .Text(" track rows, all tracks together");
      return FailSection(SceneError::kTooMany, line_, "track");
    }
    TrackKey& key = out_->track_keys[out_->track_key_count++];
    key.t.e6 = v[0];
    key.position = Dec3{{v[1]}, {v[2]}, {v[3]}};
    key.theta.e6 = v[4];
    key.phi.e6 = v[5];
    key.psi.e6 = v[6];
    ++t.count;
    last_row_line_ = line_;
    return true;
  }

  // -- Ends of sections --

  bool Seen(int id) const { return (seen_ & (1u << id)) != 0; }

  bool Missing(const char* key) {
    return FailKey(SceneError::kMissingKey, header_line_, Cstr(key));
  }

  bool EndSection() {
    const Section kind = kind_;
    kind_ = Section::kNone;
    switch (kind) {
      case Section::kContainer:
        return EndContainer();
      case Section::kSource:
        if (!Seen(kSoPosition)) {
          Detail().Text("a source needs position = x y z, its outflow point");
          return Missing("position");
        }
        if (!Seen(kSoRate)) {
          Detail().Text("a source needs rate = mL/s while open");
          return Missing("rate");
        }
        return true;
      case Section::kTrack:
        if (tracks_[index_].count == 0) {
          Detail().Text("a [track] needs at least one row \"t x y z theta phi psi\"");
          return FailSection(SceneError::kMissingKey, header_line_, "track");
        }
        return true;
      default:
        return true;
    }
  }

  /// Fails (kUnknownKey) on a dimension that the container's shape does not take, e.g. a
  /// radius on a box; checked as soon as both are known, and again at the section's end.
  bool ForeignDimension(const ContainerDesc& c) {
    const int shape = static_cast<int>(c.shape);
    const uint32_t foreign = seen_ & kDimensionKeys & ~kShapeKeys[shape];
    if (foreign == 0) return true;
    int first = -1;
    for (int id = 0; id < kCkCount; ++id) {
      if ((foreign & (1u << id)) != 0 && (first < 0 || key_line_[id] < key_line_[first])) {
        first = id;
      }
    }
    TextBuilder d = Detail();
    if (c.shape == Shape::kProfile && first == kCkHeight) {
      d.Text("a profile's height is given by the profile (its last z)");
    } else {
      d.Text(kShapeNeeds[shape]).Text(", not ").Text(kContainerKeys[first].name);
    }
    return FailKey(SceneError::kUnknownKey, key_line_[first], Cstr(kContainerKeys[first].name));
  }

  bool EndContainer() {
    ContainerDesc& c = out_->containers[index_];
    if (!Seen(kCkShape)) {
      Detail().Text("shape = cylinder, frustum, box or profile");
      return Missing("shape");
    }
    if (!ForeignDimension(c)) return false;
    const int shape = static_cast<int>(c.shape);
    const uint32_t takes = kShapeKeys[shape];
    for (int id = 0; id < kCkCount; ++id) {
      if ((takes & (1u << id)) != 0 && !Seen(id)) {
        Detail().Text(kShapeNeeds[shape]);
        return Missing(kContainerKeys[id].name);
      }
    }
    if (!Seen(kCkPosition)) {
      Detail().Text("position = x y z, the centre of the container's inner space");
      return Missing("position");
    }
    if (c.shape == Shape::kProfile) c.height = c.profile_z[c.profile_count - 1];
    if (c.shape == Shape::kBox) c.height = c.size.y;

    const int64_t capacity = InnerCapacityUl(c);
    if (capacity > kMaxCapacityUl) {
      int last = -1;  // blame the dimension given last
      for (int id = 0; id < kCkCount; ++id) {
        if ((takes & (1u << id)) != 0 && (last < 0 || key_line_[id] > key_line_[last])) last = id;
      }
      Detail()
          .Text("container holds more than 30 L (the Q16.16 limit): its inner volume is ")
          .Micro(capacity * 1000)
          .Text(" mL");
      return FailKey(SceneError::kOutOfRange, key_line_[last], Cstr(kContainerKeys[last].name));
    }
    if (c.volume_ul > capacity) {
      Detail()
          .Micro(c.volume_ul * 1000)
          .Text(" mL given; upright, the container holds ")
          .Micro(capacity * 1000)
          .Text(" mL");
      return FailKey(SceneError::kOverfull, key_line_[kCkVolume], Cstr("volume"));
    }
    return true;
  }

  /// After the whole file: every track names a movable container; keys stay in file order,
  /// which is already contiguous per track (a container has at most one track section).
  bool BindTracks() {
    for (int i = 0; i < track_count_; ++i) {
      const TrackSection& t = tracks_[i];
      SetLabel("track", t.name);
      ContainerDesc* c = nullptr;
      for (int j = 0; j < out_->container_count && c == nullptr; ++j) {
        if (Eq(Cstr(t.name), out_->containers[j].name)) c = &out_->containers[j];
      }
      if (c == nullptr) {
        TextBuilder d = Detail();
        d.Text("there is no [container ").Text(t.name).Text("]");
        for (int j = 0; j < out_->source_count; ++j) {
          if (Eq(Cstr(t.name), out_->sources[j].name)) d.Text(" (a source cannot move)");
        }
        if (out_->container_count > 0) {
          d.Text("; containers:");
          for (int j = 0; j < out_->container_count; ++j)
            d.Char(' ').Text(out_->containers[j].name);
        }
        return FailSection(SceneError::kTrackUnknownContainer, t.line, "track");
      }
      if (!c->movable) {
        Detail()
            .Text("add movable = yes to [container ")
            .Text(t.name)
            .Text("] on line ")
            .Int(c->line);
        return FailSection(SceneError::kTrackNotMovable, t.line, "track");
      }
      c->track_first = t.first;
      c->track_count = t.count;
    }
    return true;
  }

  const char* text_;
  size_t length_;
  SceneDesc* out_;
  SceneStatus* st_;
  Str file_{nullptr, 0};
  bool file_cut_ = false;
  Str stem_{nullptr, 0};

  int line_ = 0;
  Section kind_ = Section::kNone;
  int index_ = 0;        // of the current container, source or track
  int header_line_ = 0;  // of the current section
  uint32_t seen_ = 0;    // keys given in the current section
  int key_line_[kCkCount] = {};
  int scene_line_ = 0;
  int last_row_line_ = 0;
  int track_count_ = 0;
  TrackSection tracks_[kMaxContainers] = {};

  char label_[64] = {};
  char detail_[200] = {};
};

}  // namespace

bool Scene_Parse(const char* text, size_t length, const char* file_name, SceneDesc* out,
                 SceneStatus* status) {
  SceneStatus ignored;
  if (status == nullptr) status = &ignored;
  if (out == nullptr) {
    status->code = SceneError::kSyntax;
    status->line = 0;
    status->key[0] = 0;
    TextBuilder(status->message, sizeof status->message).Text("Scene_Parse: no SceneDesc to fill");
    return false;
  }
  Reader reader(text, length, file_name, out, status);
  return reader.Run();
}

}  // namespace shizuku
