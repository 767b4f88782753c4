// Falling liquid: key particles and the segments that chain them (MODEL.md §6).
#pragma once

#include <cstdint>

#include "shizuku/pool.h"
#include "shizuku/vec.h"

namespace shizuku {

/// Most polygon corners per envelope ring (the absorbed-corner mask has one bit a corner).
constexpr int kMaxRingCorners = 16;

/// Corners set in an absorbed-corner mask (a bit count without a library call: x86-64's
/// baseline has no popcnt instruction).
constexpr int Corners_Absorbed(uint16_t mask) {
  uint32_t v = mask;
  v = v - ((v >> 1) & 0x5555u);
  v = (v & 0x3333u) + ((v >> 2) & 0x3333u);
  v = (v + (v >> 4)) & 0x0f0fu;
  return static_cast<int>((v + (v >> 8)) & 0x1fu);
}

/// Slot 0 of every pool is null: a particle's `older` / `newer` and a segment's `front` /
/// `rear` hold it for "none".
constexpr uint16_t kNoSlot = 0;

/// A particle's or grain's `origin`: liquid from a tap ...
constexpr uint8_t kOriginTap = 0;
/// ... or from container i (stored as 1 + i).
constexpr uint8_t Origin_OfContainer(int i) {
  return static_cast<uint8_t>(i + 1);
}
/// The container an origin names (origin != kOriginTap).
constexpr int Origin_Container(uint8_t origin) {
  return origin - 1;
}

/// A segment's `emitter` once it no longer leaves any emitter ...
constexpr uint8_t kSegmentDetached = 0;
/// ... or while it still leaves emitter e (stored as 1 + e; taps first, then containers).
constexpr uint8_t Segment_EmitterCode(int e) {
  return static_cast<uint8_t>(e + 1);
}
/// The emitter a segment still leaves (emitter != kSegmentDetached).
constexpr int Segment_Emitter(uint8_t code) {
  return code - 1;
}

enum KeyParticleFlags : uint8_t {
  kParticleLeftOrigin = 1u << 0,  ///< its whole ring has been outside the container it left
  kParticleDroplet = 1u << 1,     ///< a splash droplet: never splashes again
  kParticleGroup = 1u << 2,       ///< a splash group's control particle (splash_groups.h)
  kParticleShed = 1u << 3,        ///< a key particle that has shed droplets (stream_shed)
  kParticleFromStream = 1u << 4,  ///< a droplet shed from the stream, not from a landing
};

/// One key particle: a point that moves ballistically and stands for a volume of liquid.
template <class R>
struct KeyParticle {
  Vec3<R> position;         ///< cm, P(t)
  Vec3<R> previous;         ///< cm, P(t - dt) (Verlet)
  int32_t volume_ul;        ///< µL it manages now
  int32_t entry_volume_ul;  ///< µL when its first corner was absorbed (exact a/A rule)
  uint16_t older;     ///< slot of the neighbour towards the front (created earlier) or kNoSlot
  uint16_t newer;     ///< slot of the neighbour towards the rear (created later) or kNoSlot
  uint16_t absorbed;  ///< bit k: corner k has entered a liquid or the ground
  uint16_t segment;   ///< slot of its segment
  uint8_t origin;     ///< kOriginTap, or Origin_OfContainer(the container it poured from)
  uint8_t flags;      ///< KeyParticleFlags
  uint16_t age;       ///< steps since it left its emitter (saturates at 65535)
};

/// A splash group's record (splash_groups.h): what it was launched with. Indexed by the slot
/// of its control particle in the droplet pool (kParticleGroup).
template <class R>
struct SplashGroup {
  Vec3<R> launch;     ///< cm, the impact point the splash stands on
  R long_radius;      ///< cm, the elliptic cylinder's long radius at launch (along `axis`)
  R short_radius;     ///< cm, its short radius
  R height;           ///< cm, its height
  R rate;             ///< 1/s: a droplet placed at offset o from `launch` moves at o * rate
  R axis_x, axis_z;   ///< unit, horizontal: the long axis (the landing particle's heading)
  int32_t launch_ul;  ///< µL the group held at launch (the splash's whole volume)
  uint32_t seed;      ///< the droplets' seed (one draw of the world's generator)
  uint16_t count;     ///< n, droplets the group stands for (eq. 3.5)
  uint16_t pad;
};

/// A particle of the conventional model (MODEL.md §9): one of N equal parts of a mL.
template <class R>
struct Grain {
  Vec3<R> position;   ///< cm, P(t)
  Vec3<R> previous;   ///< cm, P(t - dt)
  int32_t volume_ul;  ///< µL (1000 / N, shared out exactly)
  uint8_t origin;     ///< kOriginTap, or Origin_OfContainer(the container it poured from)
  uint8_t flags;      ///< KeyParticleFlags (kParticleLeftOrigin)
  uint16_t pad;
};

enum SegmentFlags : uint8_t {
  kSegmentFrontLanded = 1u << 0,  ///< its front has entered a liquid or the ground
  kSegmentFirstSplashDone = 1u << 1,
};

/// One connected piece of falling liquid, enveloped as one surface.
template <class R>
struct Segment {
  uint16_t front;   ///< slot of p(i,0), the oldest particle
  uint16_t rear;    ///< slot of p(i,k), the newest particle
  uint16_t count;   ///< particles in it
  uint8_t emitter;  ///< Segment_EmitterCode(the emitter it still leaves), or kSegmentDetached
  uint8_t flags;    ///< SegmentFlags
  R land_y;         ///< cm, height where the front entered (m_f is held there while landing)
};

}  // namespace shizuku
