// The dynamic half of the no-heap proof (tests/core_symbols.cmake is the static half):
// every global allocation function is counted — operator new/new[] in all their forms are
// replaced, and malloc, calloc, realloc, aligned_alloc and posix_memalign are wrapped at
// link time (-Wl,--wrap) for every object linked into this program, the core included —
// while worlds are created from every built-in scene and stepped, for each scalar type.
#include <gtest/gtest.h>

#include <cstdlib>
#include <new>

#include "shizuku/metaballs.h"
#include "shizuku/scene.h"
#include "shizuku/world.h"

namespace {
long g_allocations = 0;  // plain counter: the tests are single-threaded
}

extern "C" {
void* __real_malloc(size_t n);
void* __real_calloc(size_t n, size_t s);
void* __real_realloc(void* p, size_t n);
void* __real_aligned_alloc(size_t a, size_t n);
int __real_posix_memalign(void** p, size_t a, size_t n);
void* __wrap_malloc(size_t n) {
  ++g_allocations;
  return __real_malloc(n);
}
void* __wrap_calloc(size_t n, size_t s) {
  ++g_allocations;
  return __real_calloc(n, s);
}
void* __wrap_realloc(void* p, size_t n) {
  ++g_allocations;
  return __real_realloc(p, n);
}
void* __wrap_aligned_alloc(size_t a, size_t n) {
  ++g_allocations;
  return __real_aligned_alloc(a, n);
}
int __wrap_posix_memalign(void** p, size_t a, size_t n) {
  ++g_allocations;
  return __real_posix_memalign(p, a, n);
}
}

namespace {
void* Allocate(size_t n) {
  ++g_allocations;
  void* p = __real_malloc(n == 0 ? 1 : n);
  if (p == nullptr) std::abort();
  return p;
}
void* AllocateAligned(size_t n, std::align_val_t a) {
  ++g_allocations;
  void* p = nullptr;
  if (__real_posix_memalign(&p, static_cast<size_t>(a), n == 0 ? 1 : n) != 0) std::abort();
  return p;
}
}  // namespace

void* operator new(size_t n) {
  return Allocate(n);
}
void* operator new[](size_t n) {
  return Allocate(n);
}
void* operator new(size_t n, const std::nothrow_t&) noexcept {
  return Allocate(n);
}
void* operator new[](size_t n, const std::nothrow_t&) noexcept {
  return Allocate(n);
}
void* operator new(size_t n, std::align_val_t a) {
  return AllocateAligned(n, a);
}
void* operator new[](size_t n, std::align_val_t a) {
  return AllocateAligned(n, a);
}
void operator delete(void* p) noexcept {
  free(p);
}
void operator delete[](void* p) noexcept {
  free(p);
}
void operator delete(void* p, size_t) noexcept {
  free(p);
}
void operator delete[](void* p, size_t) noexcept {
  free(p);
}
void operator delete(void* p, std::align_val_t) noexcept {
  free(p);
}
void operator delete[](void* p, std::align_val_t) noexcept {
  free(p);
}
void operator delete(void* p, size_t, std::align_val_t) noexcept {
  free(p);
}
void operator delete[](void* p, size_t, std::align_val_t) noexcept {
  free(p);
}

namespace shizuku {
namespace {

alignas(16) unsigned char g_buffer[1 << 20];
SceneDesc g_desc;

template <class R>
long AllocationsWhileRunningEveryBuiltinScene(int steps, uint32_t extra_features = 0) {
  static World<R> world;
  const long before = g_allocations;
  for (int i = 0; i < Scene_BuiltinCount(); ++i) {
    SceneStatus status;
    if (!Scene_LoadBuiltin(Scene_BuiltinName(i), &g_desc, &status)) return -1;
    if ((g_desc.features & kFeatureSplash) != 0) g_desc.features |= extra_features;
    if (world.Init(g_desc, g_buffer, sizeof g_buffer) != WorldError::kOk) return -1;
    for (int s = 0; s < steps; ++s) world.Step();
    (void)world.StateHash();
    (void)world.Ledger();
  }
  return g_allocations - before;
}

// Called through volatile pointers, so that the compiler cannot elide the allocations
// (C++14 allows it to drop a new/delete pair it can see).
void* (*volatile g_malloc)(size_t) = malloc;
void* (*volatile g_calloc)(size_t, size_t) = calloc;
void* (*volatile g_new)(size_t) = static_cast<void* (*)(size_t)>(&::operator new);

TEST(NoAllocation, CounterSeesAllocations) {
  // The instrument works: a deliberate allocation of each kind is counted.
  const long before = g_allocations;
  void* p = g_new(sizeof(int));
  ::operator delete(p);
  void* m = g_malloc(16);
  free(m);
  void* c = g_calloc(2, 8);
  free(c);
  EXPECT_EQ(g_allocations - before, 3);
}

TEST(NoAllocation, EveryBuiltinSceneFixed) {
  EXPECT_EQ(AllocationsWhileRunningEveryBuiltinScene<Fixed>(1000), 0);
}
TEST(NoAllocation, EveryBuiltinSceneFloat) {
  EXPECT_EQ(AllocationsWhileRunningEveryBuiltinScene<float>(1000), 0);
}
TEST(NoAllocation, EveryBuiltinSceneDouble) {
  EXPECT_EQ(AllocationsWhileRunningEveryBuiltinScene<double>(1000), 0);
}
// Every scene with splashes, its splashes as groups (splash_groups.h).
TEST(NoAllocation, EveryBuiltinSceneWithSplashGroupsFixed) {
  EXPECT_EQ(AllocationsWhileRunningEveryBuiltinScene<Fixed>(1000, kFeatureSplashGroups), 0);
}

// The marching-cubes mesh (metaballs.h) of lab's falling liquid, conventional and key: its
// scratch and mesh are the caller's, nothing else is taken.
alignas(16) unsigned char g_scratch[26 << 20];  // the default desc in double: 24.1 MiB
MeshVertex g_vertices[65536];
uint16_t g_indices[6 * 65536];

template <class R>
long AllocationsWhileBuildingMetaballs() {
  static World<R> world;
  const long before = g_allocations;
  uint32_t triangles = 0;
  for (ModelKind model : {ModelKind::kConventional, ModelKind::kKey}) {
    if (!Scene_LoadBuiltin("lab", &g_desc, nullptr)) return -1;
    g_desc.model = model;
    if (world.Init(g_desc, g_buffer, sizeof g_buffer) != WorldError::kOk) return -1;
    MeshBuffer mesh{g_vertices, g_indices, 65536, 6 * 65536, 0, 0, 0, 0, 0};
    const MetaballDesc d = Metaballs_DefaultDesc();
    if (Metaballs_ScratchBytes<R>(d) > sizeof g_scratch) return -1;
    for (int s = 0; s < 300; ++s) {
      world.Step();
      if (s % 30 == 0)
        triangles += Metaballs_BuildMesh(world, d, g_scratch, sizeof g_scratch, &mesh).triangles;
    }
  }
  return triangles > 0 ? g_allocations - before : -1;
}

TEST(NoAllocation, MetaballsFixed) {
  EXPECT_EQ(AllocationsWhileBuildingMetaballs<Fixed>(), 0);
}
TEST(NoAllocation, MetaballsFloat) {
  EXPECT_EQ(AllocationsWhileBuildingMetaballs<float>(), 0);
}
TEST(NoAllocation, MetaballsDouble) {
  EXPECT_EQ(AllocationsWhileBuildingMetaballs<double>(), 0);
}

}  // namespace
}  // namespace shizuku
