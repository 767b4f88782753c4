// The scene-file reader, part two: the values of each section (scene, container, source,
// rod, track) and the checks when a section ends (scene_reader.h).
#include "scene_reader.h"
#include "shizuku/parts.h"

namespace shizuku {
namespace scene_detail {

void Reader::SetDefaults() {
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
  out_->wave_grid = kWaveGridDefault;
  out_->dye_grid = kDyeGridDefault;
  out_->dye_layers = kDyeLayersDefault;
  out_->dye_sweeps = kDyeSweepsDefault;
  out_->dye_diffusion.e6 = kDyeDiffusionDefaultE6;
  out_->dye_hz = kDyeHzDefault;
}

bool Reader::SceneValue(int id, Str key, Str value) {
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
    case kSkWaveGrid:
      out_->wave_grid = static_cast<int>(v[0] / kE6);
      return true;
    case kSkDyeGrid:
      out_->dye_grid = static_cast<int>(v[0] / kE6);
      return true;
    case kSkDyeLayers:
      out_->dye_layers = static_cast<int>(v[0] / kE6);
      return true;
    case kSkDyeSweeps:
      out_->dye_sweeps = static_cast<int>(v[0] / kE6);
      return true;
    case kSkDyeDiffusion:
      out_->dye_diffusion.e6 = v[0];
      return true;
    case kSkDyeHz:
      out_->dye_hz = static_cast<int>(v[0] / kE6);
      return true;
    case kSkStreamShed:
      out_->stream_shed.e6 = v[0];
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
        for (int i = 0; i < kFeatureWordCount && f < 0; ++i) {
          if (Eq(token, kFeatureWords[i])) f = i;
        }
        if (f < 0) return BadWord(key, token, kFeatureWords, kFeatureWordCount);
        bits |= kFeatureBits[f];
      }
      out_->features = bits;
      return true;
    }
  }
}

bool Reader::ContainerValue(int id, Str key, Str value) {
  if (!ContainerKeyValue(id, key, value)) return false;
  return !Seen(kCkShape) || ForeignDimension(out_->containers[index_]);
}

bool Reader::ContainerKeyValue(int id, Str key, Str value) {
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
    case kCkSolution:
      return Solution(c.solution, key, value);
    default: {  // movable
      int b = 0;
      if (!OneWord(key, value, kBoolWords, 6, &b)) return false;
      c.movable = b % 2 == 0;
      return true;
    }
  }
}

bool Reader::Profile(ContainerDesc& c, Str key, Str value) {
  constexpr KeyInfo kPair = {"profile", 2, false, 0, kMaxSize, "z r"};
  const Str t = Trim(value);
  if (t.n > 0 && IsAlpha(t.p[0])) {
    if (!GlasswareProfile(c, key, t)) return false;
    return ConcaveParts(c, key);
  }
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
  return ConcaveParts(c, key);
}

bool Reader::ConcaveParts(const ContainerDesc& c, Str key) {
  ContainerDesc probe = c;
  probe.shape = Shape::kProfile;
  int starts[kMaxParts + 1];
  if (Container_SplitProfile(probe, starts) > kMaxParts) {
    Detail()
        .Text("the profile turns outwards more than ")
        .Int(kMaxParts - 1)
        .Text(" times: this build splits a concave profile into at most ")
        .Int(kMaxParts)
        .Text(" convex parts");
    return FailKey(SceneError::kTooMany, line_, key);
  }
  return true;
}

bool Reader::SourceValue(int id, Str key, Str value) {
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
    case kSoSolution:
      return Solution(src.solution, key, value);
    default:
      return Open(src, key, value);
  }
}

bool Reader::RodValue(int id, Str key, Str value) {
  RodDesc& r = out_->rods[index_];
  int64_t v[3] = {};
  const KeyInfo& k = kRodKeys[id];
  if (k.count > 0 && !Numbers(k, key, value, v)) return false;
  switch (id) {
    case kRkRadius:
      r.radius.e6 = v[0];
      return true;
    case kRkLength:
      r.length.e6 = v[0];
      return true;
    case kRkPosition:
      r.position = Dec3{{v[0]}, {v[1]}, {v[2]}};
      return true;
    case kRkTilt:
      r.theta.e6 = v[0];
      r.phi.e6 = v[1];
      return true;
    case kRkHeading:
      r.heading.e6 = v[0];
      return true;
    default: {  // movable
      int b = 0;
      if (!OneWord(key, value, kBoolWords, 6, &b)) return false;
      r.movable = b % 2 == 0;
      return true;
    }
  }
}

bool Reader::Open(SourceDesc& src, Str key, Str value) {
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

bool Reader::TrackRow(Str s) {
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

bool Reader::ForeignDimension(const ContainerDesc& c) {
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

bool Reader::EndContainer() {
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
        .Text("container holds more than 2000 L: its inner volume is ")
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

bool Reader::EndRod() {
  if (!Seen(kRkRadius)) {
    Detail().Text("a rod needs radius = cm, 0.05..20");
    return Missing("radius");
  }
  if (!Seen(kRkLength)) {
    Detail().Text("a rod needs length = cm, 0.1..200");
    return Missing("length");
  }
  if (!Seen(kRkPosition)) {
    Detail().Text("a rod needs position = x y z, the centre of its axis");
    return Missing("position");
  }
  return true;
}

bool Reader::BindTracks() {
  for (int i = 0; i < track_count_; ++i) {
    const TrackSection& t = tracks_[i];
    SetLabel("track", t.name);
    ContainerDesc* c = nullptr;
    for (int j = 0; j < out_->container_count && c == nullptr; ++j) {
      if (Eq(Cstr(t.name), out_->containers[j].name)) c = &out_->containers[j];
    }
    RodDesc* r = nullptr;
    for (int j = 0; j < out_->rod_count && c == nullptr && r == nullptr; ++j) {
      if (Eq(Cstr(t.name), out_->rods[j].name)) r = &out_->rods[j];
    }
    if (c == nullptr && r == nullptr) {
      TextBuilder d = Detail();
      d.Text("there is no [container ").Text(t.name).Text("] or [rod ").Text(t.name).Text("]");
      for (int j = 0; j < out_->source_count; ++j) {
        if (Eq(Cstr(t.name), out_->sources[j].name)) d.Text(" (a source cannot move)");
      }
      if (out_->container_count > 0) {
        d.Text("; containers:");
        for (int j = 0; j < out_->container_count; ++j) d.Char(' ').Text(out_->containers[j].name);
      }
      if (out_->rod_count > 0) {
        d.Text("; rods:");
        for (int j = 0; j < out_->rod_count; ++j) d.Char(' ').Text(out_->rods[j].name);
      }
      return FailSection(SceneError::kTrackUnknownContainer, t.line, "track");
    }
    const bool movable = c != nullptr ? c->movable : r->movable;
    if (!movable) {
      Detail()
          .Text(c != nullptr ? "add movable = yes to [container " : "add movable = yes to [rod ")
          .Text(t.name)
          .Text("] on line ")
          .Int(c != nullptr ? c->line : r->line);
      return FailSection(SceneError::kTrackNotMovable, t.line, "track");
    }
    if (c != nullptr) {
      c->track_first = t.first;
      c->track_count = t.count;
    } else {
      r->track_first = t.first;
      r->track_count = t.count;
    }
  }
  return true;
}

}  // namespace scene_detail
}  // namespace shizuku
