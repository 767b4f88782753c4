// libFuzzer target: a world stepping a fuzzed scene under fuzzed input. The ledger must
// balance after every step (error 0, nothing negative), and in float and double nothing
// may become NaN or infinite. With `waves` or `vortex`, every surface keeps its displacements
// summing to exactly zero over its wet cells and shows no liquid above its rim. Built with
// SHIZUKU_FIXED_TRAP, so any wrapping Q16.16 operation traps too.
//
// Input: byte 0 chooses the scalar type (bits 0-1: Fixed, Fixed, float, double), the pools
// (bit 2: tiny pools, see Run) and a second run through the whole corner rule that must end
// in the same state (bit 3: RunAndCompare); then the scene's text
// up to the first NUL byte; then commands, one byte each with its arguments:
//   op % 4 == 0  step 1 + op / 4 times (1..64)
//   op % 4 == 1  pose I: container I (a byte; with bit 7 set, rod I & 127) takes 3
//                positions and 3 angles (int32 each, little-endian, spread over an input
//                log's ranges: Spread)
//   op % 4 == 2  tap I open|closed (bit 0 of the next byte after I)
//   op % 4 == 3  nudge I: container I moves by 3 int8 mm and turns by 3 int8 degrees
// Commands go through Input_Apply, the path of the demo's input and of replayed logs. A run
// has at most kMaxSteps steps; scenes that need more than kMaxBufferBytes are skipped.
// (A capacity profile that is not the default keeps the conventional model's pool small.)
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <initializer_list>
#include <memory>

#include "fuzz_common.h"
#include "platform/input/input_control.h"
#include "platform/input/input_log.h"
#include "shizuku/real.h"
#include "shizuku/scene.h"
#include "shizuku/world.h"

using namespace shizuku;

namespace {

constexpr int kMaxSteps = 300;
constexpr size_t kMaxBufferBytes = size_t{1} << 20;

struct Reader {
  const uint8_t* p;
  size_t n;
  bool Byte(uint8_t* out) {
    if (n == 0) return false;
    *out = *p++, --n;
    return true;
  }
  bool Int32(int32_t* out) {
    if (n < 4) return false;
    const uint32_t u =
        uint32_t{p[0]} | uint32_t{p[1]} << 8 | uint32_t{p[2]} << 16 | uint32_t{p[3]} << 24;
    memcpy(out, &u, sizeof u);
    p += 4, n -= 4;
    return true;
  }
};

// An int32 spread over an input log's whole range: +-kInputLogMaxCm cm, +-kInputLogMaxDegrees.
int64_t Spread(int32_t v, double limit) {
  const int64_t l = static_cast<int64_t>(limit * 1e6);
  return static_cast<int64_t>(v) * (l / 1000000) / 2148;  // |v| <= 2^31: within +-l
}

bool Finite(Fixed) {
  return true;
}
bool Finite(float v) {
  return std::isfinite(v);
}
bool Finite(double v) {
  return std::isfinite(v);
}
template <class R>
bool Finite(const Vec3<R>& v) {
  return Finite(v.x) && Finite(v.y) && Finite(v.z);
}

template <class R>
void CheckWorld(const World<R>& w) {
  const VolumeLedger l = w.Ledger();
  FUZZ_CHECK(l.error_ul == 0);
  FUZZ_CHECK(l.falling_ul >= 0);
  FUZZ_CHECK(l.containers_ul >= 0 && l.droplets_ul >= 0 && l.ground_ul >= 0 && l.flows_ul >= 0);
  // The dyes (with `color`): every ledger balances, no container's amount is negative or
  // more than its volume.
  if (const DyeState* y = w.dyes()) {
    for (int d = 0; d < y->count; ++d) FUZZ_CHECK(w.DyeLedgerOf(d).error == 0);
    for (int i = 0; i < w.container_count(); ++i) {
      int64_t sum = 0;
      for (int d = 0; d < y->count; ++d) {
        FUZZ_CHECK(y->container[i * y->count + d] >= 0);
        sum += y->container[i * y->count + d];
      }
      // (A concave container's mixture is its parts' and its flows' together: parts.h.)
      FUZZ_CHECK(sum <= w.container(i).volume_ul + w.container(i).flow_ul);
      // Its dye grid: every concentration in [0, 1].
      if (const DyeField<R>* f = w.dye_field(i)) {
        for (int q = 0; q < f->n * f->n * f->layers * f->count; ++q) {
          const double c = ToDouble(f->c[q]);
          FUZZ_CHECK(c >= 0 && c <= 1);
        }
      }
    }
  }
  // The solutes (with `chemistry`): every ledger balances, no amount is negative, every
  // container's pH is a number in the solve's bracket.
  if (const SoluteState<R>* s = w.solutes()) {
    for (int j = 0; j < s->count; ++j) FUZZ_CHECK(w.SoluteLedgerOf(j).error == 0);
    for (int i = 0; i < w.container_count(); ++i) {
      for (int j = 0; j < s->count; ++j) FUZZ_CHECK(s->container[i * s->count + j] >= 0);
      const double ph = ToDouble(w.ContainerPh(i));
      FUZZ_CHECK(Finite(w.ContainerPh(i)) && ph >= -2 && ph <= 16);
    }
  }
  for (int i = 0; i < w.container_count(); ++i) {
    const ContainerState<R>& c = w.container(i);
    FUZZ_CHECK(c.volume_ul >= 0);
    FUZZ_CHECK(c.flow_ul >= 0);
    // A concave container's parts (parts.h): none negative, together its volume.
    if (const ContainerParts<R>* ps = w.parts(i)) {
      int64_t held = 0;
      for (int k = 0; k < ps->count; ++k) {
        FUZZ_CHECK(ps->part[k].volume_ul >= 0);
        // (The last part may hold more while the pools are full: it pours when they have room.)
        FUZZ_CHECK(k + 1 == ps->count || ps->part[k].volume_ul <= ps->part[k].capacity_ul);
        FUZZ_CHECK(Finite(ps->part[k].level));
        held += ps->part[k].volume_ul;
      }
      FUZZ_CHECK(held == c.volume_ul);
    }
    FUZZ_CHECK(Finite(c.pose.position) && Finite(c.level) && Finite(c.outflow_world));
  }
  for (const auto* pool : {&w.particles(), &w.droplets()}) {
    for (uint16_t s = 1; s <= pool->capacity(); ++s) {
      if (!pool->AliveAt(s)) continue;
      FUZZ_CHECK(pool->At(s).volume_ul >= 0);
      FUZZ_CHECK(Finite(pool->At(s).position));
    }
  }
  for (uint16_t s = 1; s <= w.grains().capacity(); ++s) {
    if (w.grains().AliveAt(s)) FUZZ_CHECK(Finite(w.grains().At(s).position));
  }
  for (int i = 0; i < w.container_count(); ++i) {
    const WaveField<R>* f = w.surface(i);
    if (f == nullptr) continue;
    int64_t sum = 0;
    for (int k = 0; k < f->n * f->n; ++k) sum += f->wet[k] ? f->u[k] : 0;
    FUZZ_CHECK(sum == 0);
    const WaveFigures<R> fig = WaveField_Figures(*f);
    FUZZ_CHECK(Finite(fig.rms) && Finite(fig.omega) && Finite(fig.dip) && Finite(f->omega));
    // No wet cell above the rim's plane (when the rim faces up), to a tenth of a millimetre.
    const ContainerState<R>& c = w.container(i);
    const Vec3<R> axis = c.rotation.c1;
    if (!(ToDouble(axis.y) > 0.1)) continue;
    const Vec3<R> rim = c.pose.position + axis * c.half_height;
    for (int k = 0; k < f->n * f->n; ++k) {
      if (!f->wet[k]) continue;
      const double x = ToDouble(f->centre.x) + (k % f->n + 0.5 - f->n / 2.0) * ToDouble(f->cell);
      const double z = ToDouble(f->centre.z) + (k / f->n + 0.5 - f->n / 2.0) * ToDouble(f->cell);
      const double y = ToDouble(f->centre.y) + f->u[k] / static_cast<double>(1 << kWaveUnitShift);
      const double above = ToDouble(axis.x) * (x - ToDouble(rim.x)) +
                           ToDouble(axis.y) * (y - ToDouble(rim.y)) +
                           ToDouble(axis.z) * (z - ToDouble(rim.z));
      FUZZ_CHECK(above <= 0.01 + 1e-3 * (std::fabs(x) + std::fabs(z)));
    }
  }
}

uint16_t AtMost(uint16_t v, uint16_t cap) {
  return v < cap ? v : cap;
}

// Returns the world's state hash at the end. With `whole_rule`, every ring near a surface
// goes through the whole corner rule (ModelParams::corner_hints 0).
template <class R>
uint64_t Run(const SceneDesc& desc, bool small_pools, Reader commands, bool whole_rule = false) {
  // A capacity profile, as World::Init allows: the conventional model's grains (tens of
  // thousands by default) kept within kMaxBufferBytes, and with `small_pools` every pool
  // tiny, so that the degrade paths (a full pool keeps all liquid) run too.
  WorldCapacity cap = World_DefaultCapacity(desc);
  cap.grains = AtMost(cap.grains, 4096);
  if (small_pools) {
    cap.particles = AtMost(cap.particles, 8);
    cap.segments = AtMost(cap.segments, 8);
    cap.droplets = AtMost(cap.droplets, 8);
    cap.grains = AtMost(cap.grains, 16);
  }
  const size_t bytes = World<R>::BufferBytes(desc, &cap);
  if (bytes > kMaxBufferBytes) return 0;
  std::unique_ptr<unsigned char[]> buffer(new unsigned char[bytes]);
  static World<R> w;  // not on the stack: the object holds its pools' bookkeeping
  FUZZ_CHECK(w.Init(desc, buffer.get(), bytes, &cap) == WorldError::kOk);
  if (whole_rule) {
    ModelParams<R> p = w.params();
    p.corner_hints = 0;
    w.SetParams(p);
  }
  CheckWorld(w);
  int steps = 0;
  auto step = [&](int n) {
    for (int k = 0; k < n && steps < kMaxSteps; ++k, ++steps) {
      w.Step();
      CheckWorld(w);
    }
  };
  uint8_t op = 0;
  while (steps < kMaxSteps && commands.Byte(&op)) {
    InputRecord r{};
    uint8_t index = 0;
    switch (op & 3) {
      case 0:
        step(1 + (op >> 2));
        continue;
      case 1: {
        if (!commands.Byte(&index)) break;
        r.kind = (index & 128) != 0 ? InputKind::kRodPose : InputKind::kPose;
        index &= 127;
        int32_t v[6];
        bool all = true;
        for (int32_t& x : v) all = all && commands.Int32(&x);
        if (!all) break;
        for (int k = 0; k < 3; ++k) {
          r.pos_e6[k] = Spread(v[k], kInputLogMaxCm);
          r.deg_e6[k] = Spread(v[k + 3], kInputLogMaxDegrees);
        }
        break;
      }
      case 2: {
        uint8_t open = 0;
        if (!commands.Byte(&index) || !commands.Byte(&open)) break;
        r.kind = InputKind::kTap;
        r.on = (open & 1) != 0;
        break;
      }
      default: {
        if (!commands.Byte(&index)) break;
        uint8_t d[6];
        bool all = true;
        for (uint8_t& x : d) all = all && commands.Byte(&x);
        if (!all) break;
        r.kind = InputKind::kPose;
        const int i = index < w.container_count() ? index : 0;
        if (w.container_count() == 0) break;
        const Pose<R> now = w.container(i).pose;
        const double at[3] = {ToDouble(now.position.x), ToDouble(now.position.y),
                              ToDouble(now.position.z)};
        const Angle ang[3] = {now.theta, now.phi, now.psi};
        for (int k = 0; k < 3; ++k) {
          r.pos_e6[k] = std::llround(at[k] * 1e6) + int64_t{static_cast<int8_t>(d[k])} * 100000;
          double deg = Angle_ToDegrees(ang[k]);
          if (deg > 180) deg -= 360;
          r.deg_e6[k] = std::llround(deg * 1e6) + int64_t{static_cast<int8_t>(d[k + 3])} * 1000000;
        }
        break;
      }
    }
    r.index = index;
    r.step = steps;
    Input_Apply(&w, r);
  }
  step(60);  // let what was set in motion land
  return w.StateHash();
}

// Bit 3 of byte 0: the run again with the whole corner rule, and the same state at the end
// (the hints that spare corner tests must change no result).
template <class R>
void RunAndCompare(const SceneDesc& desc, bool small_pools, Reader commands, bool compare) {
  const uint64_t hinted = Run<R>(desc, small_pools, commands);
  if (compare) FUZZ_CHECK(Run<R>(desc, small_pools, commands, true) == hinted);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 2) return 0;
  const uint8_t type = data[0];
  const char* text = reinterpret_cast<const char*>(data + 1);
  const void* nul = memchr(text, 0, size - 1);
  const size_t text_size =
      nul != nullptr ? static_cast<size_t>(static_cast<const char*>(nul) - text) : size - 1;
  static SceneDesc desc;
  SceneStatus status{};
  if (!Scene_Parse(text, text_size, "fuzz.scene", &desc, &status)) return -1;  // not a world
  Reader commands{data + 1 + text_size, size - 1 - text_size};
  if (nul != nullptr) ++commands.p, --commands.n;  // the NUL itself
  const bool small_pools = (type & 4) != 0, compare = (type & 8) != 0;
  switch (type & 3) {
    case 2:
      RunAndCompare<float>(desc, small_pools, commands, compare);
      break;
    case 3:
      RunAndCompare<double>(desc, small_pools, commands, compare);
      break;
    default:
      RunAndCompare<Fixed>(desc, small_pools, commands, compare);
      break;
  }
  return 0;
}
