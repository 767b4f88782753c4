// Dyes (`features = color`, MODEL.md §colour, thesis 2.4.2): each distinct colour of a scene's
// sources and filled containers is a dye, carried as an exact integer amount by every place
// that holds liquid, and moved only by the one volume-transfer primitive (core/src/
// transfer.cpp), in proportion to the volume it moves. A dye's amount is µL of its own
// liquid, the colour as the scene gives it (CONTRACT.md: RGB is the 1-cm transmittance), so a
// place's concentration of it is amount / volume, in 0..1; what is not dye is clear water.
// The colour of a mixture follows from the amounts by Beer–Lambert (absorbances add):
// Dyes_Transmittance in render_gles/render_dyes.h (the core has no libm).
#pragma once

#include <cstdint>

#include "shizuku/scene.h"

namespace shizuku {

/// Dyes one scene may hold: distinct colours of its sources and of its containers that hold
/// liquid at the start (clear water, colour 1 1 1, is none). A scene with more is refused
/// when it is read (`color: more than this build's capacity`).
constexpr int kMaxDyes = 4;

/// The dyes of a `color` scene: their colours, and each place's amounts (World::dyes; read
/// only outside the core). Carved from the world buffer only when the scene lists `color`
/// and has at least one dye.
struct DyeState {
  int count;                  ///< dyes in the scene, 1..kMaxDyes
  Rgba color[kMaxDyes];       ///< each dye's liquid colour (RGB: 1-cm transmittance)
  int8_t* source_dye;         ///< per source: the dye its liquid is, or -1 (clear water)
  int64_t* container;         ///< container i's amounts: [i * count + d], µL of dye d's liquid
  int32_t* particle;          ///< per key-particle slot s (1..capacity): [s * count + d]
  int32_t* droplet;           ///< per droplet slot (with `splash`), the same layout
  int32_t* grain;             ///< per conventional particle slot, the same layout
  int64_t ground[kMaxDyes];   ///< what was spilled on the ground
  int64_t emitted[kMaxDyes];  ///< what the sources emitted so far
  int64_t initial[kMaxDyes];  ///< what the containers held at the start
};

/// One dye's ledger: where its amount is, and the error (initial + emitted less what the
/// places hold), which must be 0 at every step.
struct DyeLedger {
  int64_t initial;
  int64_t emitted;
  int64_t containers;
  int64_t falling;  ///< key particles and conventional particles
  int64_t droplets;
  int64_t ground;
  int64_t error;
};

/// Dye index of a colour in `colors[0..count)` (RGB compared exactly), or -1.
int Dyes_Find(const Rgba* colors, int count, const Rgba& c);
/// Whether a colour is clear water (RGB 1 1 1): no dye.
bool Dyes_IsClear(const Rgba& c);
/// The scene's dyes, in order of first appearance (sources first, then filled containers);
/// returns how many there are (which may exceed kMaxDyes: only the first kMaxDyes are
/// written to `colors`, which may be null).
int Dyes_Collect(const SceneDesc& desc, Rgba* colors);

}  // namespace shizuku
