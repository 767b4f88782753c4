// Fixed-capacity pools with generation-counted handles, and the arena they are carved from.
//
// A pool never grows and never touches the heap: its storage is either inline
// (InlinePool<T, N>) or carved once from a caller-provided buffer (Pool<T>::Init). Handles
// are small values {slot, generation}; slot 0 is reserved so that the all-zero handle is
// null, and a handle whose generation no longer matches its slot is stale: Get() returns
// nullptr, it is never dereferenced. A full pool returns the null handle; the caller decides
// how to degrade (MODEL.md §6) and counts it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <type_traits>

namespace shizuku {

/// A value handle: low 16 bits the slot (1..capacity), high 16 bits the generation.
struct Handle {
  uint32_t bits;
  constexpr uint16_t slot() const { return static_cast<uint16_t>(bits & 0xffffu); }
  constexpr uint16_t generation() const { return static_cast<uint16_t>(bits >> 16); }
  constexpr bool IsNull() const { return bits == 0; }
  friend constexpr bool operator==(Handle a, Handle b) { return a.bits == b.bits; }
  friend constexpr bool operator!=(Handle a, Handle b) { return a.bits != b.bits; }
};
constexpr Handle kNullHandle{0};

/// Bump allocator over a caller-provided buffer; nothing is ever freed individually.
class Arena {
 public:
  void Init(void* buffer, size_t bytes) {
    base_ = static_cast<unsigned char*>(buffer);
    constexpr size_t kMost = 0xfffffffeu;  // room for the failure mark, capacity + 1
    capacity_ = buffer != nullptr ? static_cast<uint32_t>(bytes < kMost ? bytes : kMost) : 0;
    used_ = 0;
  }
  /// Aligned block of `bytes`, or nullptr when the buffer is exhausted.
  void* Take(size_t bytes, size_t align) {
    const size_t start = (used_ + align - 1) & ~(align - 1);
    if (start > capacity_ || bytes > capacity_ - start) {
      used_ = capacity_ + 1;  // remember the failure; Ok() turns false
      return nullptr;
    }
    used_ = static_cast<uint32_t>(start + bytes);
    return base_ + start;
  }
  template <class T>
  T* TakeArray(size_t count) {
    static_assert(std::is_trivially_destructible<T>::value, "arena objects are never destroyed");
    return static_cast<T*>(Take(sizeof(T) * count, alignof(T)));
  }
  bool Ok() const { return used_ <= capacity_; }
  size_t used() const { return used_ <= capacity_ ? used_ : capacity_; }
  size_t capacity() const { return capacity_; }

  /// Bytes an array of `count` T takes, with worst-case alignment padding.
  template <class T>
  static constexpr size_t BytesFor(size_t count) {
    return sizeof(T) * count + alignof(T) - 1;
  }

 private:
  unsigned char* base_ = nullptr;
  uint32_t capacity_ = 0;  ///< a world's buffer is far below 4 GiB (Init caps it there)
  uint32_t used_ = 0;
};

/// A pool of trivially copyable T over external storage. Capacity 0..65534 items.
template <class T>
class Pool {
  static_assert(std::is_trivially_copyable<T>::value, "pool items are plain data");

 public:
  static constexpr uint16_t kMaxCapacity = 65534;

  /// Bytes of storage needed for `capacity` items (slot 0 included), for Arena sizing.
  static constexpr size_t BytesFor(uint16_t capacity) {
    return Arena::BytesFor<T>(capacity + 1u) + Arena::BytesFor<Link>(capacity + 1u);
  }

  /// Carves the storage from `arena`; false when it does not fit.
  bool Init(Arena* arena, uint16_t capacity) {
    capacity_ = 0;
    items_ = arena->TakeArray<T>(capacity + 1u);
    links_ = arena->TakeArray<Link>(capacity + 1u);
    if (items_ == nullptr || links_ == nullptr) return false;
    Attach(items_, links_, capacity);
    return true;
  }
  /// A slot's free-list link and generation.
  struct Link {
    uint16_t next;  ///< the next free slot; kAlive for a live one
    uint16_t gen;   ///< its generation: a handle names it only while they agree
  };
  /// Uses caller storage: items and links each hold capacity + 1 entries (any contents).
  void Attach(T* items, Link* links, uint16_t capacity) {
    items_ = items;
    links_ = links;
    capacity_ = capacity;
    for (uint32_t i = 0; i <= capacity_; ++i) links_[i].gen = 1;
    Rebuild();
  }
  /// Frees every item; the generations of live items advance so that their handles go stale.
  void Clear() {
    for (uint32_t i = 1; i <= capacity_; ++i) {
      if (links_[i].next == kAlive) links_[i].gen = NextGeneration(links_[i].gen);
    }
    Rebuild();
  }

  /// A new zero-initialised item, or the null handle when the pool is full.
  Handle Create() {
    if (free_head_ == 0) return kNullHandle;
    const uint16_t slot = free_head_;
    free_head_ = links_[slot].next;
    links_[slot].next = kAlive;
    items_[slot] = T{};
    ++count_;
    if (slot > last_) last_ = slot;
    if (count_ > peak_) peak_ = count_;
    return Handle{static_cast<uint32_t>(links_[slot].gen) << 16 | slot};
  }
  /// The item, or nullptr for a null or stale handle.
  T* Get(Handle h) { return Valid(h) ? &items_[h.slot()] : nullptr; }
  const T* Get(Handle h) const { return Valid(h) ? &items_[h.slot()] : nullptr; }
  bool Valid(Handle h) const {
    const uint16_t s = h.slot();
    return s != 0 && s <= capacity_ && links_[s].next == kAlive && links_[s].gen == h.generation();
  }
  /// Frees the item; false (and nothing happens) for a null or stale handle.
  bool Destroy(Handle h) {
    if (!Valid(h)) return false;
    const uint16_t s = h.slot();
    links_[s].gen = NextGeneration(links_[s].gen);
    links_[s].next = free_head_;
    free_head_ = s;
    --count_;
    while (last_ > 0 && links_[last_].next != kAlive) --last_;
    return true;
  }

  /// Slot-order iteration: for (uint16_t s = 1; s <= last(); ++s) if (AliveAt(s)) ...
  bool AliveAt(uint16_t slot) const {
    return slot != 0 && slot <= capacity_ && links_[slot].next == kAlive;
  }
  T& At(uint16_t slot) { return items_[slot]; }
  const T& At(uint16_t slot) const { return items_[slot]; }
  Handle HandleAt(uint16_t slot) const {
    return Handle{static_cast<uint32_t>(links_[slot].gen) << 16 | slot};
  }

  uint16_t capacity() const { return capacity_; }
  /// The highest live slot, 0 when none is: slot-order loops end there, not at capacity()
  /// (a pool sized for the worst splash is mostly empty).
  uint16_t last() const { return last_; }
  uint16_t count() const { return count_; }
  uint16_t peak() const { return peak_; }
  bool Full() const { return free_head_ == 0; }
  /// Bytes this pool's storage occupies.
  size_t bytes() const {
    return items_ == nullptr ? 0 : (sizeof(T) + sizeof(Link)) * (capacity_ + 1u);
  }

 private:
  static constexpr uint16_t kAlive = 0xffff;  // links_[slot].next of a live slot
  static constexpr uint16_t NextGeneration(uint16_t g) {
    return static_cast<uint16_t>(g == 0xffff ? 1 : g + 1);  // never 0: 0 means null
  }
  // Empties the pool: free list 1 -> 2 -> ... -> capacity, so creation order is slot order.
  void Rebuild() {
    count_ = 0;
    last_ = 0;
    peak_ = 0;
    free_head_ = capacity_ > 0 ? 1 : 0;
    for (uint32_t i = 0; i <= capacity_; ++i) {
      links_[i].next = static_cast<uint16_t>(i + 1 <= capacity_ ? i + 1 : 0);
      items_[i] = T{};
    }
  }
  T* items_ = nullptr;
  Link* links_ = nullptr;
  uint16_t capacity_ = 0;
  uint16_t count_ = 0;
  uint16_t peak_ = 0;
  uint16_t last_ = 0;
  uint16_t free_head_ = 0;
};

/// A pool with inline storage of compile-time capacity N.
template <class T, uint16_t N>
class InlinePool : public Pool<T> {
 public:
  InlinePool() : items_(), links_() { this->Attach(items_, links_, N); }
  InlinePool(const InlinePool&) = delete;
  InlinePool& operator=(const InlinePool&) = delete;

 private:
  T items_[N + 1];
  typename Pool<T>::Link links_[N + 1];
};

}  // namespace shizuku
