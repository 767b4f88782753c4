// The scene-file reader, part three: with `chemistry`, `solution =` on containers and
// sources, [species NAME] sections, and the binding of the species the solutions name to
// [species] sections or the built-ins (chemistry.h) once the whole file has been read.
#include "scene_reader.h"
#include "shizuku/chemistry.h"

namespace shizuku {
namespace scene_detail {

bool Reader::SpeciesValue(int id, Str key, Str value) {
  SpeciesDesc& sp = out_->species[index_];
  int64_t v[1] = {};
  const KeyInfo& k = kSpeciesKeys[id];
  if (k.count > 0 && !Numbers(k, key, value, v)) return false;
  switch (id) {
    case kSpKind: {
      int w = 0;
      if (!OneWord(key, value, kSpeciesKindWords, kSpeciesKindCount, &w)) return false;
      sp.kind = static_cast<SpeciesKind>(w);
      return true;
    }
    case kSpPka:
      sp.pka.e6 = v[0];
      return true;
    case kSpColorAcid:
      return Transmittance(&sp.color_acid, key, value);
    default:
      return Transmittance(&sp.color_base, key, value);
  }
}

bool Reader::Transmittance(Rgba* out, Str key, Str value) {
  constexpr KeyInfo kThree = {"color", 3, false, 0, kE6, "r g b"};
  constexpr KeyInfo kFour = {"color", 4, false, 0, kE6, "r g b a"};
  int64_t v[4] = {0, 0, 0, kE6};
  if (!Numbers(CountTokens(value) == 4 ? kFour : kThree, key, value, v)) return false;
  *out = Rgba{{v[0]}, {v[1]}, {v[2]}, {v[3]}};
  return true;
}

bool Reader::Solution(SolutionDesc& sol, Str key, Str value) {
  if (solution_line_ == 0) solution_line_ = line_;
  sol.count = 0;
  Str rest = value;
  for (;;) {
    const size_t comma = Find(rest, ',');
    const Str piece = Trim(Sub(rest, 0, comma));
    Str tokens = piece, name{nullptr, 0}, molar{nullptr, 0};
    NextToken(&tokens, &name);
    NextToken(&tokens, &molar);
    if (CountTokens(piece) != 2) {
      Detail()
          .Text("part ")
          .Int(sol.count + 1)
          .Text(" is ")
          .Quoted(piece.p, piece.n)
          .Text(
              "; a solution is \"SPECIES MOLAR\" parts separated by commas, e.g. HCl 0.1, "
              "BTB 0.00005");
      return FailKey(SceneError::kBadNumber, line_, key);
    }
    if (!IsValidName(name)) {
      Detail().Quoted(name.p, name.n).Text(" is not a species name");
      return FailKey(SceneError::kBadName, line_, key);
    }
    int64_t pmol = 0;
    const Num r = Decimal_ParseScaled(molar.p, molar.n, 12, &pmol);
    if (r == Num::kBad) {
      Detail().Quoted(molar.p, molar.n).Text(" is not a number (mol/L)");
      return FailKey(SceneError::kBadNumber, line_, key);
    }
    constexpr int64_t kMaxPmol = int64_t{kMaxMolar} * 1000000000000;
    if (r == Num::kTooBig || pmol < 0 || pmol > kMaxPmol) {
      Detail()
          .Quoted(molar.p, molar.n)
          .Text(": a concentration in 0..")
          .Int(kMaxMolar)
          .Text(" mol/L");
      return FailKey(SceneError::kOutOfRange, line_, key);
    }
    int ref = -1;
    for (int i = 0; i < species_ref_count_ && ref < 0; ++i) {
      if (Eq(name, species_ref_[i])) ref = i;
    }
    if (ref < 0) {
      if (species_ref_count_ == kMaxSpecies) {
        Detail().Text("this build holds at most ").Int(kMaxSpecies).Text(" species in one scene");
        return FailKey(SceneError::kTooMany, line_, key);
      }
      ref = species_ref_count_++;
      CopyTo(species_ref_[ref], kNameCapacity, name);
      species_ref_line_[ref] = line_;
    }
    for (int i = 0; i < sol.count; ++i) {
      if (sol.part[i].species == ref) {
        Detail().Text(name.p, name.n).Text(" is given twice in one solution");
        return FailKey(SceneError::kDuplicateKey, line_, key);
      }
    }
    if (sol.count == kMaxSolutionParts) {
      Detail()
          .Text("this build holds at most ")
          .Int(kMaxSolutionParts)
          .Text(" species in one solution");
      return FailKey(SceneError::kTooMany, line_, key);
    }
    sol.part[sol.count++] = SolutionPart{ref, pmol};
    if (comma == rest.n) break;
    rest = Sub(rest, comma + 1, rest.n);
  }
  return true;
}

bool Reader::EndSpecies() {
  const SpeciesDesc& sp = out_->species[index_];
  if (!Seen(kSpKind)) {
    Detail().Text("kind = strong_acid, strong_base, weak_acid, weak_base or indicator");
    return Missing("kind");
  }
  const bool weak = sp.kind == SpeciesKind::kWeakAcid || sp.kind == SpeciesKind::kWeakBase ||
                    sp.kind == SpeciesKind::kIndicator;
  if (weak && !Seen(kSpPka)) {
    Detail().Text(sp.kind == SpeciesKind::kWeakBase ? "pka = the pKa of the base's acid BH+"
                                                    : "pka = the acid's pKa");
    return Missing("pka");
  }
  if (!weak && Seen(kSpPka)) {
    Detail().Text("a strong acid or base dissociates fully: it has no pka");
    return FailKey(SceneError::kUnknownKey, key_line_[kSpPka], Cstr("pka"));
  }
  for (int id = kSpColorAcid; id <= kSpColorBase; ++id) {
    if (sp.kind != SpeciesKind::kIndicator && Seen(id)) {
      Detail().Text("only an indicator has the colours of its acid and base forms");
      return FailKey(SceneError::kUnknownKey, key_line_[id], Cstr(kSpeciesKeys[id].name));
    }
  }
  return true;
}

bool Reader::BindSpecies() {
  const int defined = out_->species_count;
  int map[kMaxSpecies] = {};
  for (int r = 0; r < species_ref_count_; ++r) {
    int found = -1;
    for (int j = 0; j < defined && found < 0; ++j) {
      if (Eq(Cstr(species_ref_[r]), out_->species[j].name)) found = j;
    }
    if (found < 0) {
      const SpeciesDesc* b = Species_FindBuiltin(species_ref_[r]);
      if (b == nullptr) {
        label_[0] = 0;
        TextBuilder d = Detail();
        d.Text("no species ").Text(species_ref_[r]).Text("; built in: ");
        for (int i = 0; i < Species_BuiltinCount(); ++i) {
          d.Text(i > 0 ? " " : "").Text(Species_Builtin(i).name);
        }
        d.Text("; or define it in a [species ").Text(species_ref_[r]).Text("]");
        return FailKey(SceneError::kBadWord, species_ref_line_[r], Cstr("solution"));
      }
      if (out_->species_count == kMaxSpecies) {
        label_[0] = 0;
        Detail()
            .Text("this build holds at most ")
            .Int(kMaxSpecies)
            .Text(" species in one scene, built in and [species] together");
        return FailKey(SceneError::kTooMany, species_ref_line_[r], Cstr("solution"));
      }
      found = out_->species_count++;
      out_->species[found] = *b;
    }
    map[r] = found;
  }
  auto bind = [&map](SolutionDesc& sol) {
    for (int p = 0; p < sol.count; ++p) sol.part[p].species = map[sol.part[p].species];
  };
  for (int i = 0; i < out_->container_count; ++i) bind(out_->containers[i].solution);
  for (int i = 0; i < out_->source_count; ++i) bind(out_->sources[i].solution);
  if (solution_line_ > 0 && (out_->features & kFeatureChemistry) == 0) {
    label_[0] = 0;
    Detail().Text("a solution needs features = chemistry in [scene]");
    return FailKey(SceneError::kUnknownKey, solution_line_, Cstr("solution"));
  }
  return true;
}

}  // namespace scene_detail
}  // namespace shizuku
