// Pools: handles, generations, stale-handle detection, capacity, byte counts.
#include <gtest/gtest.h>

#include "shizuku/pool.h"

namespace shizuku {
namespace test_pool {
namespace {

struct Item {
  int32_t value;
  uint8_t tag;
};

TEST(Pool, NullHandleIsZeroAndNeverValid) {
  InlinePool<Item, 4> pool;
  EXPECT_TRUE(kNullHandle.IsNull());
  EXPECT_EQ(pool.Get(kNullHandle), nullptr);
  EXPECT_FALSE(pool.Destroy(kNullHandle));
  EXPECT_FALSE(pool.AliveAt(0));
}

TEST(Pool, CreatesInSlotOrderUpToCapacityThenReturnsNull) {
  InlinePool<Item, 3> pool;
  Handle h[3];
  for (int i = 0; i < 3; ++i) {
    h[i] = pool.Create();
    ASSERT_FALSE(h[i].IsNull());
    EXPECT_EQ(h[i].slot(), i + 1);
    pool.Get(h[i])->value = 10 * i;
  }
  EXPECT_TRUE(pool.Full());
  EXPECT_TRUE(pool.Create().IsNull());
  EXPECT_EQ(pool.count(), 3);
  EXPECT_EQ(pool.peak(), 3);
  EXPECT_EQ(pool.Get(h[2])->value, 20);
}

TEST(Pool, StaleHandleIsDetectedAfterDestroyAndReuse) {
  InlinePool<Item, 2> pool;
  const Handle a = pool.Create();
  pool.Get(a)->value = 7;
  ASSERT_TRUE(pool.Destroy(a));
  EXPECT_EQ(pool.Get(a), nullptr);
  EXPECT_FALSE(pool.Destroy(a));   // twice: refused
  const Handle b = pool.Create();  // reuses the slot with a new generation
  EXPECT_EQ(b.slot(), a.slot());
  EXPECT_NE(b.generation(), a.generation());
  EXPECT_EQ(pool.Get(a), nullptr);
  ASSERT_NE(pool.Get(b), nullptr);
  EXPECT_EQ(pool.Get(b)->value, 0);  // new items start zeroed
  EXPECT_EQ(pool.count(), 1);
  EXPECT_EQ(pool.peak(), 1);
}

TEST(Pool, ForgedHandlesAreRejected) {
  InlinePool<Item, 2> pool;
  const Handle a = pool.Create();
  EXPECT_EQ(pool.Get(Handle{a.bits + (1u << 16)}), nullptr);            // wrong generation
  EXPECT_EQ(pool.Get(Handle{(a.bits & 0xffff0000u) | 2u}), nullptr);    // free slot
  EXPECT_EQ(pool.Get(Handle{(a.bits & 0xffff0000u) | 999u}), nullptr);  // beyond capacity
}

TEST(Pool, GenerationWrapsWithoutEverBeingZero) {
  InlinePool<Item, 1> pool;
  Handle first = pool.Create();
  Handle h = first;
  for (int i = 0; i < 70000; ++i) {
    ASSERT_TRUE(pool.Destroy(h));
    h = pool.Create();
    ASSERT_NE(h.generation(), 0);
    ASSERT_FALSE(h.IsNull());
  }
  EXPECT_NE(pool.Get(h), nullptr);
}

TEST(Pool, ClearMakesEveryOldHandleStale) {
  InlinePool<Item, 3> pool;
  const Handle a = pool.Create(), b = pool.Create();
  pool.Clear();
  EXPECT_EQ(pool.count(), 0);
  EXPECT_EQ(pool.Get(a), nullptr);
  EXPECT_EQ(pool.Get(b), nullptr);
  EXPECT_EQ(pool.Create().slot(), 1);
}

TEST(Pool, ArenaStorageAndByteCounts) {
  alignas(16) unsigned char buffer[512];
  Arena arena;
  arena.Init(buffer, sizeof buffer);
  Pool<Item> pool;
  ASSERT_TRUE(pool.Init(&arena, 10));
  EXPECT_EQ(pool.capacity(), 10);
  EXPECT_EQ(pool.bytes(), (sizeof(Item) + 4) * 11);
  EXPECT_LE(arena.used(), Pool<Item>::BytesFor(10));
  for (int i = 0; i < 10; ++i) EXPECT_FALSE(pool.Create().IsNull());
  EXPECT_TRUE(pool.Create().IsNull());
  // A pool that does not fit fails cleanly and the arena reports it.
  Pool<Item> big;
  EXPECT_FALSE(big.Init(&arena, 1000));
  EXPECT_FALSE(arena.Ok());
}

TEST(Pool, SlotIterationVisitsLiveItemsOnly) {
  InlinePool<Item, 5> pool;
  Handle h[5];
  for (auto& x : h) x = pool.Create();
  pool.Destroy(h[1]);
  pool.Destroy(h[3]);
  int live = 0;
  for (uint16_t s = 1; s <= pool.capacity(); ++s) {
    if (!pool.AliveAt(s)) continue;
    ++live;
    EXPECT_EQ(pool.HandleAt(s), h[s - 1]);
  }
  EXPECT_EQ(live, 3);
}

TEST(Pool, LastIsAlwaysTheHighestLiveSlot) {
  // Random creations and destructions (and a Clear): last() is the highest live slot, or 0,
  // after every one, so loops ending there visit every live item.
  InlinePool<Item, 64> pool;
  Handle live[64];
  int n = 0;
  uint32_t rng = 12345;
  for (int i = 0; i < 20000; ++i) {
    rng = rng * 1664525u + 1013904223u;
    const bool create = n == 0 || (n < 64 && (rng >> 28) < (i % 3000 < 1500 ? 10u : 6u));
    if (create) {
      const Handle h = pool.Create();
      ASSERT_FALSE(h.IsNull());
      live[n++] = h;
    } else {
      const int k = static_cast<int>((rng >> 8) % static_cast<uint32_t>(n));
      ASSERT_TRUE(pool.Destroy(live[k]));
      live[k] = live[--n];
    }
    if (i == 10000) {
      pool.Clear();
      n = 0;
    }
    uint16_t highest = 0;
    for (uint16_t s = 1; s <= pool.capacity(); ++s) {
      if (pool.AliveAt(s)) highest = s;
    }
    ASSERT_EQ(pool.last(), highest) << "after operation " << i;
  }
}

}  // namespace
}  // namespace test_pool
}  // namespace shizuku
