// The scene-file reader (CONTRACT.md "Scene files"): one pass over the text, line by line,
// straight into a caller-provided SceneDesc. No heap, no libc, no floating point: every
// number becomes a Dec (value x 10^6, rounded half away from zero), so that a scene gives
// bit-identical inputs on every machine. The first error stops the reader and is reported
// as one line "FILE:LINE: [section] key: text (detail)".
#include "shizuku/scene.h"

#include "scene_reader.h"
#include "shizuku/dyes.h"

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

namespace scene_detail {

bool Reader::Run() {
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
  if (!BindSpecies()) return false;
  if ((out_->features & kFeatureColor) != 0) {
    const int dyes = Dyes_Collect(*out_, nullptr);
    if (dyes > kMaxDyes) {
      SetLabel("scene", nullptr);
      Detail()
          .Text("color: ")
          .Int(dyes)
          .Text(" distinct liquid colours of sources and filled containers; at most ")
          .Int(kMaxDyes)
          .Text(" dyes");
      return Fail(SceneError::kTooMany, scene_line_, Cstr("features"), false);
    }
  }
  st_->code = SceneError::kOk;
  st_->line = 0;
  st_->key[0] = 0;
  TextBuilder(st_->message, sizeof st_->message).Text(SceneError_Text(SceneError::kOk));
  return true;
}

bool Reader::FailSection(SceneError code, int line, const char* word) {
  return Fail(code, line, Cstr(word), true);
}

bool Reader::Fail(SceneError code, int line, Str key, bool section_level) {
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

void Reader::SetLabel(const char* kind, const char* name) {
  TextBuilder b(label_, sizeof label_);
  b.Char('[').Text(kind);
  if (name != nullptr) b.Char(' ').Text(name);
  b.Char(']');
}

void Reader::SetLabelRaw(Str header) {
  TextBuilder b(label_, sizeof label_);
  if (header.n > 48) {
    b.Text(header.p, 44).Text("...");
  } else {
    b.Text(header.p, header.n);
  }
}

void Reader::ListWords(TextBuilder& b, const char* const* words, int count) {
  for (int i = 0; i < count; ++i) {
    if (i > 0) b.Text(i + 1 == count ? " or " : ", ");
    b.Text(words[i]);
  }
}

Str Reader::Stem(Str path) {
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

bool Reader::Line(Str s) {
  const size_t hash = Find(s, '#');
  s = Trim(Sub(s, 0, hash));
  if (s.n == 0) return true;
  if (s.p[0] == '[') return EndSection() && Header(s);
  if (kind_ == Section::kTrack) return TrackRow(s);
  return KeyValue(s);
}

bool Reader::Header(Str s) {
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
  const bool container = Eq(word, "container"), source = Eq(word, "source"), rod = Eq(word, "rod"),
             track = Eq(word, "track"), species = Eq(word, "species");
  if (!container && !source && !rod && !track && !species) {
    TextBuilder d = Detail();
    if (const char* guess = Suggest(word, kSectionWords, kSectionWordCount)) {
      d.Text("did you mean [").Text(guess).Text("]? ");
    }
    d.Text(
        "sections are [scene], [container NAME], [source NAME], [rod NAME], [track NAME] and "
        "[species NAME]");
    return Fail(SceneError::kUnknownSection, line_, word, true);
  }
  const char* kind = container ? "container"
                     : source  ? "source"
                     : rod     ? "rod"
                     : track   ? "track"
                               : "species";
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
  if (species) return BeginSpecies(rest);
  for (int i = 0; i < out_->container_count; ++i) {
    if (Eq(rest, out_->containers[i].name)) {
      Detail()
          .Text("[container ")
          .Text(rest.p, rest.n)
          .Text("] is on line ")
          .Int(out_->containers[i].line)
          .Text("; containers, sources and rods share one set of names");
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
          .Text("; containers, sources and rods share one set of names");
      return FailSection(SceneError::kDuplicateName, line_, kind);
    }
  }
  for (int i = 0; i < out_->rod_count; ++i) {
    if (Eq(rest, out_->rods[i].name)) {
      Detail()
          .Text("[rod ")
          .Text(rest.p, rest.n)
          .Text("] is on line ")
          .Int(out_->rods[i].line)
          .Text("; containers, sources and rods share one set of names");
      return FailSection(SceneError::kDuplicateName, line_, kind);
    }
  }
  if (rod) {
    if (out_->rod_count >= kMaxRods) {
      Detail().Text("this build holds at most ").Int(kMaxRods).Text(" rods");
      return FailSection(SceneError::kTooMany, line_, kind);
    }
    index_ = out_->rod_count++;
    RodDesc& r = out_->rods[index_];
    CopyTo(r.name, sizeof r.name, rest);
    r.line = line_;
    return Begin(Section::kRod, kind, r.name);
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

bool Reader::BeginTrack(Str name) {
  for (int i = 0; i < track_count_; ++i) {
    if (Eq(name, tracks_[i].name)) {
      Detail()
          .Text(name.p, name.n)
          .Text(" already has a track (line ")
          .Int(tracks_[i].line)
          .Text("); a container or rod has at most one");
      return FailSection(SceneError::kDuplicateName, line_, "track");
    }
  }
  if (track_count_ >= kMaxTracks) {
    Detail().Text("at most ").Int(kMaxTracks).Text(" tracks, one per container or rod");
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

bool Reader::BeginSpecies(Str name) {
  for (int i = 0; i < out_->species_count; ++i) {
    if (Eq(name, out_->species[i].name)) {
      Detail()
          .Text("[species ")
          .Text(name.p, name.n)
          .Text("] is on line ")
          .Int(out_->species[i].line);
      return FailSection(SceneError::kDuplicateName, line_, "species");
    }
  }
  if (out_->species_count >= kMaxSpecies) {
    Detail().Text("this build holds at most ").Int(kMaxSpecies).Text(" species in one scene");
    return FailSection(SceneError::kTooMany, line_, "species");
  }
  index_ = out_->species_count++;
  SpeciesDesc& sp = out_->species[index_];
  CopyTo(sp.name, sizeof sp.name, name);
  sp.color_acid = sp.color_base = Rgba{{kE6}, {kE6}, {kE6}, {kE6}};
  sp.line = line_;
  return Begin(Section::kSpecies, "species", sp.name);
}

bool Reader::Begin(Section kind, const char* word, const char* name) {
  kind_ = kind;
  header_line_ = line_;
  seen_ = 0;
  SetLabel(word, name);
  return true;
}

bool Reader::KeyValue(Str s) {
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
        "a key before any section; put it under [scene], [container NAME], [source NAME] or "
        "[rod NAME]");
    return FailKey(SceneError::kSyntax, line_, key);
  }
  const KeyInfo* keys = kind_ == Section::kScene       ? kSceneKeys
                        : kind_ == Section::kContainer ? kContainerKeys
                        : kind_ == Section::kRod       ? kRodKeys
                        : kind_ == Section::kSpecies   ? kSpeciesKeys
                                                       : kSourceKeys;
  const int count = kind_ == Section::kScene       ? static_cast<int>(kSkCount)
                    : kind_ == Section::kContainer ? static_cast<int>(kCkCount)
                    : kind_ == Section::kRod       ? static_cast<int>(kRkCount)
                    : kind_ == Section::kSpecies   ? static_cast<int>(kSpCount)
                                                   : static_cast<int>(kSoCount);
  int id = -1;
  for (int i = 0; i < count && id < 0; ++i) {
    if (Eq(key, keys[i].name)) id = i;
  }
  if (id < 0) {
    const char* names[kMaxSectionKeys];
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
    case Section::kRod:
      return RodValue(id, key, value);
    case Section::kSpecies:
      return SpeciesValue(id, key, value);
    default:
      return SourceValue(id, key, value);
  }
}

bool Reader::Numbers(const KeyInfo& k, Str key, Str value, int64_t* v) {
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

bool Reader::OneWord(Str key, Str value, const char* const* words, int count, int* index) {
  for (int i = 0; i < count; ++i) {
    if (Eq(value, words[i])) {
      *index = i;
      return true;
    }
  }
  return BadWord(key, value, words, count);
}

bool Reader::BadWord(Str key, Str word, const char* const* words, int count) {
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

bool Reader::Missing(const char* key) {
  return FailKey(SceneError::kMissingKey, header_line_, Cstr(key));
}

bool Reader::EndSection() {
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
    case Section::kRod:
      return EndRod();
    case Section::kSpecies:
      return EndSpecies();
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

}  // namespace scene_detail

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
  scene_detail::Reader reader(text, length, file_name, out, status);
  return reader.Run();
}

}  // namespace shizuku
