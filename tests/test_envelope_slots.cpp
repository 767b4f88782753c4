// Envelope_BuildMesh and Conventional_BuildQuads with MeshSources (envelope.h): every vertex
// names a live particle it was built about, the droplets' vertices come after the segments',
// and the mesh itself is the same with or without them.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <map>
#include <vector>

#include "real_names.h"
#include "shizuku/envelope.h"
#include "shizuku/scene.h"
#include "shizuku/world.h"

namespace shizuku {
namespace test_envelope_slots {
namespace {

alignas(16) unsigned char g_buffer[8 << 20];

template <class R>
class EnvelopeSlots : public ::testing::Test {};
using Reals = ::testing::Types<Fixed, float, double>;
TYPED_TEST_SUITE(EnvelopeSlots, Reals, RealNames);

const SceneDesc& Parse(const char* text) {
  static SceneDesc desc;
  SceneStatus status{};
  EXPECT_TRUE(Scene_Parse(text, strlen(text), "slots.scene", &desc, &status)) << status.message;
  return desc;
}

template <class R>
double Distance(const float* v, const Vec3<R>& p) {
  const double dx = v[0] - ToDouble(p.x), dy = v[1] - ToDouble(p.y), dz = v[2] - ToDouble(p.z);
  return std::sqrt(dx * dx + dy * dy + dz * dz);
}

struct Mesh {
  std::vector<MeshVertex> vertices = std::vector<MeshVertex>(16384);
  std::vector<uint16_t> indices = std::vector<uint16_t>(6 * 16384);
  std::vector<uint16_t> slots = std::vector<uint16_t>(16384, 0xffff);
  MeshBuffer mesh{vertices.data(), indices.data(), 16384, 6 * 16384, 0, 0, 0, 0, 0};
  MeshSources sources{slots.data(), 0};
};

// A tap over the table with splashes: streams in the air and droplets off the table.
constexpr const char* kTapWithSplashes =
    "[scene]\nfeatures = splash\n[source tap]\nposition = 0 20 0\nrate = 60\nopen = 0-2\n"
    "velocity = 0 0 0\n";

TYPED_TEST(EnvelopeSlots, EveryVertexIsNearTheLiveParticleItNames) {
  using R = TypeParam;
  static World<R> w;
  const SceneDesc& desc = Parse(kTapWithSplashes);
  ASSERT_LE(World<R>::BufferBytes(desc), sizeof g_buffer);
  ASSERT_EQ(w.Init(desc, g_buffer, sizeof g_buffer), WorldError::kOk);
  const uint32_t a = static_cast<uint32_t>(w.params().corners);
  Mesh plain, tagged;
  int with_droplets = 0;
  for (int step = 0; step < 90; ++step) {
    w.Step();
    Envelope_BuildMesh(w, &plain.mesh, false);
    Envelope_BuildMesh(w, &tagged.mesh, false, &tagged.sources);
    const MeshBuffer& m = tagged.mesh;
    // The same mesh with or without the sources.
    ASSERT_EQ(m.vertex_count, plain.mesh.vertex_count);
    ASSERT_EQ(m.index_count, plain.mesh.index_count);
    ASSERT_EQ(
        memcmp(tagged.vertices.data(), plain.vertices.data(), m.vertex_count * sizeof(MeshVertex)),
        0);
    ASSERT_EQ(memcmp(tagged.indices.data(), plain.indices.data(), m.index_count * 2), 0);
    ASSERT_EQ(m.segments_dropped, 0u);
    // The droplets' vertices are the last ones: a + 2 each.
    ASSERT_EQ(tagged.sources.droplet_first + m.droplets_drawn * (a + 2), m.vertex_count);
    ASSERT_EQ(m.droplets_drawn, w.droplets().count());
    with_droplets += m.droplets_drawn > 0 && m.segments_drawn > 0;
    std::map<uint32_t, uint32_t> on_ring;  // per particle: vertices on its ring
    uint32_t tips = 0;
    for (uint32_t k = 0; k < m.vertex_count; ++k) {
      const uint16_t s = tagged.slots[k];
      const float* v = tagged.vertices[k].position;
      if (k < tagged.sources.droplet_first) {
        ASSERT_TRUE(w.particles().AliveAt(s)) << "vertex " << k << " slot " << s;
        const double d = Distance(v, w.particles().At(s).position);
        const double ring = ToDouble(w.RingRadius(s));
        if (std::fabs(d - ring) <= 2e-3 + 1e-3 * ring) {
          ++on_ring[s];
        } else {
          ++tips;  // m_f (the front's radius ahead of it) or m_r (the spout, or behind it)
          EXPECT_LT(d, 3.0) << "vertex " << k << " of particle " << s << " at step " << step;
        }
      } else {
        ASSERT_TRUE(w.droplets().AliveAt(s)) << "vertex " << k << " droplet " << s;
        const double d = Distance(v, w.droplets().At(s).position);
        const double tip = ToDouble(w.DropletRadius(s));
        const double r = std::fmax(tip, tip * ToDouble(w.ring_scale()));
        EXPECT_LE(d, r * 1.001 + 2e-3) << "vertex " << k << " of droplet " << s;
        ++on_ring[0x10000u | s];
      }
    }
    // Every particle drawn has its own ring of a corners (a droplet's: and its two tips).
    for (const auto& [key, n] : on_ring) {
      EXPECT_EQ(n, (key & 0x10000u) != 0 ? a + 2 : a) << "particle " << key << " step " << step;
    }
    uint32_t in_segments = 0;
    for (uint16_t ss = 1; ss <= w.segments().capacity(); ++ss) {
      if (w.segments().AliveAt(ss)) in_segments += w.segments().At(ss).count;
    }
    EXPECT_EQ(on_ring.size(), in_segments + m.droplets_drawn);
    EXPECT_EQ(tips, 2 * m.segments_drawn);
  }
  EXPECT_GT(with_droplets, 5);
}

// Each droplet is drawn as a closed spindle about its place: a ring of A corners across its
// motion, holding pi r^2, and two tips r along and against it; so it encloses 2/3 pi r^3, faces
// out, and whatever frame the ring takes about the motion, each corner lies across it.
TYPED_TEST(EnvelopeSlots, EachDropletIsAClosedSpindleAcrossItsMotion) {
  using R = TypeParam;
  static World<R> w;
  const SceneDesc& desc = Parse(kTapWithSplashes);
  ASSERT_EQ(w.Init(desc, g_buffer, sizeof g_buffer), WorldError::kOk);
  const uint32_t a = static_cast<uint32_t>(w.params().corners);
  Mesh tagged;
  int checked = 0;
  for (int step = 0; step < 90; ++step) {
    w.Step();
    Envelope_BuildMesh(w, &tagged.mesh, false, &tagged.sources);
    const MeshBuffer& m = tagged.mesh;
    for (uint32_t d = 0; d < m.droplets_drawn; ++d) {
      const uint32_t first = tagged.sources.droplet_first + d * (a + 2);
      const uint16_t s = tagged.slots[first];
      const KeyParticle<R>& p = w.droplets().At(s);
      const double c[3] = {ToDouble(p.position.x), ToDouble(p.position.y), ToDouble(p.position.z)};
      double n[3] = {ToDouble(p.previous.x) - c[0], ToDouble(p.previous.y) - c[1],
                     ToDouble(p.previous.z) - c[2]};
      const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
      if (len < 1e-3) continue;  // hardly moving: its axis is a guess either way
      for (double& x : n) x /= len;
      const double tip = ToDouble(w.DropletRadius(s));
      const double r = tip * ToDouble(w.ring_scale());
      for (uint32_t k = 0; k < a; ++k) {
        const float* v = tagged.vertices[first + k].position;
        const double q[3] = {v[0] - c[0], v[1] - c[1], v[2] - c[2]};
        EXPECT_NEAR(std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2]), r, 1e-4 + 1e-4 * r);
        EXPECT_NEAR(q[0] * n[0] + q[1] * n[1] + q[2] * n[2], 0.0, 1e-4 + 1e-3 * r);
      }
      double six_v = 0;  // its own triangles: the enclosed volume
      // The droplets' triangles are the mesh's last, 2 A each, in the droplets' order.
      const uint16_t* tri = tagged.indices.data() + m.index_count - 6 * a * (m.droplets_drawn - d);
      for (uint32_t i = 0; i < 6 * a; i += 3) {
        const float* p0 = tagged.vertices[tri[i]].position;
        const float* p1 = tagged.vertices[tri[i + 1]].position;
        const float* p2 = tagged.vertices[tri[i + 2]].position;
        double e1[3], e2[3], e0[3];
        for (int j = 0; j < 3; ++j) {
          e0[j] = p0[j] - c[j];
          e1[j] = p1[j] - c[j];
          e2[j] = p2[j] - c[j];
        }
        six_v += e0[0] * (e1[1] * e2[2] - e1[2] * e2[1]) + e0[1] * (e1[2] * e2[0] - e1[0] * e2[2]) +
                 e0[2] * (e1[0] * e2[1] - e1[1] * e2[0]);
      }
      const double want = 2.0 / 3.0 * 3.14159265358979 * tip * tip * tip;
      EXPECT_NEAR(six_v / 6.0, want, 1e-3 * want + 1e-9) << "droplet " << s << " step " << step;
      ++checked;
    }
  }
  EXPECT_GT(checked, 20);
}

TYPED_TEST(EnvelopeSlots, EveryQuadNamesItsGrain) {
  using R = TypeParam;
  static World<R> w;
  ASSERT_EQ(w.Init(Parse("[scene]\nmodel = conventional\n[source tap]\nposition = 0 50 0\n"
                         "rate = 60\nopen = 0-1\n"),
                   g_buffer, sizeof g_buffer),
            WorldError::kOk);
  for (int i = 0; i < 10; ++i) w.Step();
  Mesh tagged;
  const float right[3] = {1, 0, 0}, up[3] = {0, 1, 0};
  Conventional_BuildQuads(w, right, up, 0.1f, &tagged.mesh, &tagged.sources);
  ASSERT_GT(tagged.mesh.vertex_count, 0u);
  EXPECT_EQ(tagged.mesh.vertex_count, 4u * w.grains().count());
  EXPECT_EQ(tagged.sources.droplet_first, tagged.mesh.vertex_count);
  for (uint32_t k = 0; k < tagged.mesh.vertex_count; ++k) {
    const uint16_t s = tagged.slots[k];
    ASSERT_TRUE(w.grains().AliveAt(s));
    EXPECT_EQ(s, tagged.slots[k / 4 * 4]);  // a quad's four corners: one grain
    EXPECT_NEAR(Distance(tagged.vertices[k].position, w.grains().At(s).position),
                0.1 * std::sqrt(2.0), 1e-4);
  }
}

}  // namespace
}  // namespace test_envelope_slots
}  // namespace shizuku
