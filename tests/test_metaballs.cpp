// The marching-cubes metaballs (metaballs.h): the table, a lone ball's closed surface and its
// volume, components, degrading when a buffer is full, a coarsened grid, and the falling
// liquid of real worlds, in every scalar type.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <map>
#include <utility>
#include <vector>

#include "real_names.h"
#include "shizuku/metaballs.h"
#include "shizuku/scene.h"
#include "shizuku/world.h"

namespace shizuku {
namespace test_metaballs {
namespace {

constexpr double kPi = 3.14159265358979323846;

template <class R>
class Metaballs : public ::testing::Test {};
using Reals = ::testing::Types<Fixed, float, double>;
TYPED_TEST_SUITE(Metaballs, Reals, RealNames);

struct Mesh {
  explicit Mesh(uint32_t vertices = 65536, uint32_t indices = 6 * 65536)
      : v(vertices), i(indices), mesh{v.data(), i.data(), vertices, indices, 0, 0, 0, 0, 0} {}
  std::vector<MeshVertex> v;
  std::vector<uint16_t> i;
  MeshBuffer mesh;
};

template <class R>
struct Scratch {
  explicit Scratch(const MetaballDesc& d) : bytes(Metaballs_ScratchBytes<R>(d)), data(bytes) {}
  size_t bytes;
  std::vector<unsigned char> data;
};

template <class R>
MetaballStats Build(const std::vector<MetaballBall<R>>& balls, const MetaballDesc& d,
                    MeshBuffer* mesh) {
  Scratch<R> s(d);
  return Metaballs_BuildMeshOf(balls.data(), static_cast<uint32_t>(balls.size()), d, s.data.data(),
                               s.bytes, mesh);
}

template <class R>
MetaballBall<R> Ball(double x, double y, double z, int32_t ul) {
  return MetaballBall<R>{Vec3<R>{Lit<R>(x), Lit<R>(y), Lit<R>(z)}, ul};
}

double SphereRadius(int32_t ul) {
  return std::cbrt(3.0 * (ul / 1000.0) / (4.0 * kPi));
}

// Every directed edge once, its reverse once: the surface is closed and consistently wound.
// Returns the number of edges that break it.
int OpenEdges(const MeshBuffer& m) {
  std::map<std::pair<uint16_t, uint16_t>, int> directed;
  for (uint32_t t = 0; t < m.index_count; t += 3) {
    for (int k = 0; k < 3; ++k) ++directed[{m.indices[t + k], m.indices[t + (k + 1) % 3]}];
  }
  int open = 0;
  for (const auto& [edge, count] : directed) {
    const auto back = directed.find({edge.second, edge.first});
    if (count != 1 || back == directed.end() || back->second != 1) ++open;
  }
  return open;
}

// Connected pieces of the mesh (vertices joined by triangles).
int Components(const MeshBuffer& m) {
  std::vector<uint32_t> parent(m.vertex_count);
  for (uint32_t k = 0; k < m.vertex_count; ++k) parent[k] = k;
  auto find = [&](uint32_t a) {
    while (parent[a] != a) a = parent[a] = parent[parent[a]];
    return a;
  };
  std::vector<bool> used(m.vertex_count, false);
  for (uint32_t t = 0; t < m.index_count; t += 3) {
    for (int k = 0; k < 3; ++k) {
      used[m.indices[t + k]] = true;
      parent[find(m.indices[t + k])] = find(m.indices[t + (k + 1) % 3]);
    }
  }
  int n = 0;
  for (uint32_t k = 0; k < m.vertex_count; ++k) n += used[k] && find(k) == k ? 1 : 0;
  return n;
}

MetaballDesc Desc(int32_t cell_um) {
  MetaballDesc d = Metaballs_DefaultDesc();
  d.cell_um = cell_um;
  return d;
}

TEST(MetaballTable, EveryCaseIsWholeTrianglesOfItsCrossedEdges) {
  for (uint32_t cfg = 0; cfg < 256; ++cfg) {
    const int8_t* row = Metaballs_TableRow(cfg);
    int n = 0;
    while (row[n] >= 0) {
      ASSERT_LT(row[n], 12);
      // The edge joins an inside corner to an outside one.
      const int axis = row[n] / 4, bits = row[n] % 4;
      int c0 = 0;
      if (axis == 0) c0 = (bits & 1) << 1 | (bits >> 1) << 2;
      if (axis == 1) c0 = (bits & 1) | (bits >> 1) << 2;
      if (axis == 2) c0 = (bits & 1) | (bits >> 1) << 1;
      const int c1 = c0 | 1 << axis;
      EXPECT_NE((cfg >> c0) & 1, (cfg >> c1) & 1) << "case " << cfg << " edge " << int(row[n]);
      ++n;
      ASSERT_LT(n, kMetaballTableRow);
    }
    EXPECT_EQ(n % 3, 0) << "case " << cfg;
    EXPECT_EQ(n == 0, cfg == 0 || cfg == 255) << "case " << cfg;
  }
}

// A lone ball's surface is its own sphere (iso-level K(r)): closed, wound outwards, its
// normals outwards, its volume that of the sphere within 3 % at 12 cells a diameter.
TYPED_TEST(Metaballs, OneBallIsAClosedSphereOfItsVolume) {
  using R = TypeParam;
  const int32_t ul = 200;  // r = 3.63 mm
  const double r = SphereRadius(ul);
  Mesh m;
  const MetaballStats st = Build<R>({Ball<R>(0.03, 10.02, -0.01, ul)}, Desc(600), &m.mesh);
  EXPECT_EQ(st.balls, 1u);
  EXPECT_EQ(st.triangles_dropped, 0u);
  EXPECT_EQ(st.coarsen, 1u);
  ASSERT_GT(m.mesh.index_count, 100u);
  EXPECT_EQ(OpenEdges(m.mesh), 0);
  EXPECT_EQ(Components(m.mesh), 1);
  const double v = Mesh_EnclosedVolume(m.mesh), sphere = 4.0 / 3.0 * kPi * r * r * r;
  EXPECT_NEAR(v / sphere, 1.0, 0.03) << v << " cm3 against " << sphere;
  for (uint32_t k = 0; k < m.mesh.vertex_count; ++k) {
    const MeshVertex& p = m.mesh.vertices[k];
    const double d[3] = {p.position[0] - 0.03, p.position[1] - 10.02, p.position[2] + 0.01};
    const double len = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    EXPECT_NEAR(len, r, 0.1 * r);
    const double dot = (d[0] * p.normal[0] + d[1] * p.normal[1] + d[2] * p.normal[2]) / len;
    EXPECT_GT(dot, 0.95) << "vertex " << k;
  }
}

// Two balls far apart are two surfaces; near, they blend into one.
TYPED_TEST(Metaballs, FarBallsAreTwoComponentsNearOnesOne) {
  using R = TypeParam;
  Mesh far, near;
  Build<R>({Ball<R>(0, 5, 0, 50), Ball<R>(3, 5, 1, 50)}, Desc(500), &far.mesh);
  EXPECT_EQ(Components(far.mesh), 2);
  EXPECT_EQ(OpenEdges(far.mesh), 0);
  const double r = SphereRadius(50);
  Build<R>({Ball<R>(0, 5, 0, 50), Ball<R>(2.2 * r, 5, 0, 50)}, Desc(500), &near.mesh);
  EXPECT_EQ(Components(near.mesh), 1);
  EXPECT_EQ(OpenEdges(near.mesh), 0);
}

// A mesh too small, or too few bricks: whole triangles left out and counted, nothing written
// past the buffer, every index a vertex made.
TYPED_TEST(Metaballs, AFullBufferDegradesAndCounts) {
  using R = TypeParam;
  const std::vector<MetaballBall<R>> balls = {Ball<R>(0, 5, 0, 100), Ball<R>(0, 4, 0, 100)};
  Mesh whole;
  const MetaballStats all = Build<R>(balls, Desc(500), &whole.mesh);
  ASSERT_EQ(all.triangles_dropped, 0u);
  Mesh small(100, 150);
  const MetaballStats st = Build<R>(balls, Desc(500), &small.mesh);
  EXPECT_GT(st.triangles_dropped, 0u);
  EXPECT_GT(small.mesh.segments_dropped, 0u);
  EXPECT_LE(small.mesh.vertex_count, 100u);
  EXPECT_LE(small.mesh.index_count, 150u);
  EXPECT_EQ(small.mesh.index_count % 3, 0u);
  EXPECT_EQ(st.triangles + st.triangles_dropped, all.triangles);
  for (uint32_t k = 0; k < small.mesh.index_count; ++k) {
    EXPECT_LT(small.mesh.indices[k], small.mesh.vertex_count);
  }
  MetaballDesc few = Desc(500);
  few.max_bricks = 2;
  Mesh part;
  const MetaballStats fb = Build<R>(balls, few, &part.mesh);
  EXPECT_EQ(fb.bricks, 2u);
  EXPECT_GT(fb.balls_dropped, 0u);
  EXPECT_GT(part.mesh.segments_dropped, 0u);
  EXPECT_LT(fb.triangles, all.triangles);
  // Scratch smaller than it says: nothing built, nothing written.
  const MetaballDesc d = Desc(500);
  std::vector<unsigned char> tiny(Metaballs_ScratchBytes<R>(d) - 1);
  Mesh none;
  const MetaballStats ns =
      Metaballs_BuildMeshOf(balls.data(), 2, d, tiny.data(), tiny.size(), &none.mesh);
  EXPECT_EQ(ns.triangles, 0u);
  EXPECT_EQ(none.mesh.index_count, 0u);
}

// Balls farther apart than the grid's cells span: the cell is coarsened by a whole factor
// (counted) and both are still drawn.
TYPED_TEST(Metaballs, AWideSpreadCoarsensTheCell) {
  using R = TypeParam;
  MetaballDesc d = Desc(500);
  d.max_cells = 64;  // 3.2 cm at 0.5 mm
  Mesh m;
  const MetaballStats st = Build<R>({Ball<R>(0, 5, 0, 400), Ball<R>(10, 5, 0, 400)}, d, &m.mesh);
  EXPECT_GT(st.coarsen, 1u);
  EXPECT_EQ(st.cell_um, 500 * static_cast<int32_t>(st.coarsen));
  for (int a = 0; a < 3; ++a) EXPECT_LE(st.grid[a], 64u);
  EXPECT_EQ(Components(m.mesh), 2);
  EXPECT_EQ(OpenEdges(m.mesh), 0);
}

alignas(16) unsigned char g_world[8 << 20];

const SceneDesc& TapScene(const char* model) {
  static SceneDesc desc;
  char text[256];
  snprintf(text, sizeof text,
           "[scene]\nmodel = %s\nparticles_per_ml = 40\n[source tap]\nposition = 0 20 0\n"
           "rate = 30\nopen = 0-2\nvelocity = 0 0 0\n",
           model);
  SceneStatus status{};
  EXPECT_TRUE(Scene_Parse(text, strlen(text), "tap.scene", &desc, &status)) << status.message;
  return desc;
}

// A tap's stream, of conventional grains and of key particles: closed surfaces whose volume is
// of the order of the liquid in the air. Not equal to it: balls that blend a little hold more
// than their own spheres, and balls crowded together (the grains by the tap) much less, as
// their kernels add up to a field only somewhat wider than one ball's (docs/performance.md
// "Marching cubes" measures it).
TYPED_TEST(Metaballs, AWorldsFallingLiquidIsClosed) {
  using R = TypeParam;
  for (const char* model : {"conventional", "key"}) {
    static World<R> w;
    const SceneDesc& desc = TapScene(model);
    ASSERT_LE(World<R>::BufferBytes(desc), sizeof g_world);
    ASSERT_EQ(w.Init(desc, g_world, sizeof g_world), WorldError::kOk);
    for (int s = 0; s < 30; ++s) w.Step();
    const MetaballDesc d = Desc(1000);
    Scratch<R> scratch(d);
    Mesh m;
    const MetaballStats st = Metaballs_BuildMesh(w, d, scratch.data.data(), scratch.bytes, &m.mesh);
    const int64_t ul = Metaballs_LiquidUl(w, d.sources);
    ASSERT_GT(ul, 0) << model;
    EXPECT_GT(st.balls, 1u) << model;
    EXPECT_EQ(st.balls_dropped + st.triangles_dropped, 0u) << model;
    EXPECT_EQ(OpenEdges(m.mesh), 0) << model;
    const double v = Mesh_EnclosedVolume(m.mesh);
    EXPECT_GT(v, 0.25 * static_cast<double>(ul) / 1000.0) << model;
    EXPECT_LT(v, 4.0 * static_cast<double>(ul) / 1000.0) << model;
  }
}

}  // namespace
}  // namespace test_metaballs
}  // namespace shizuku
