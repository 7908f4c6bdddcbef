#pragma once
// A hash map from 64-bit keys to 32-bit indices, open addressing with linear probing in one
// array. The importers key millions of cells, edges and ids this way; std::unordered_map
// allocates a node per entry, and at 10^6 entries every look-up is a cache miss through a
// bucket and a node (12 % of `import osm` at 1.1 million junctions, docs/performance.md).
// Here a look-up is one probe run in one array. Every key is valid (no reserved value).
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace routegraph::model {

class FlatIndexMap {
 public:
  /// Room for `expected` entries without growing.
  explicit FlatIndexMap(std::size_t expected = 0) { reserve(expected); }

  /// Makes room for `count` entries in all without growing (never shrinks).
  void reserve(std::size_t count) {
    std::size_t capacity = 16;
    while (capacity < 2 * count) capacity *= 2;  // load factor at most 1/2
    if (capacity > slots_.size()) rehash(capacity);
  }

  /// Inserts key -> value unless key is present. Returns the stored value (the new one, or the
  /// one already there) and whether it was inserted. The reference stays valid until the next
  /// insertion.
  std::pair<std::uint32_t&, bool> try_emplace(std::uint64_t key, std::uint32_t value) {
    if (2 * (size_ + 1) > slots_.size()) rehash(slots_.empty() ? 16 : 2 * slots_.size());
    Slot& slot = slots_[probe(key)];
    if (slot.used) return {slot.value, false};
    slot = Slot{key, value, true};
    ++size_;
    return {slot.value, true};
  }

  /// The value stored for key, or nullptr if key is absent.
  const std::uint32_t* find(std::uint64_t key) const {
    if (slots_.empty()) return nullptr;
    const Slot& slot = slots_[probe(key)];
    return slot.used ? &slot.value : nullptr;
  }

  std::size_t size() const noexcept { return size_; }
  bool empty() const noexcept { return size_ == 0; }

  /// Drops every entry and frees the array.
  void clear() {
    std::vector<Slot>().swap(slots_);
    size_ = 0;
  }

 private:
  struct Slot {
    std::uint64_t key = 0;
    std::uint32_t value = 0;
    bool used = false;
  };

  // splitmix64's finaliser: keys such as (a << 32 | b) or grid cells are far from uniform.
  static std::uint64_t mix(std::uint64_t x) {
    x ^= x >> 30;
    x *= 0xbf58476d1ce4e5b9ull;
    x ^= x >> 27;
    x *= 0x94d049bb133111ebull;
    return x ^ (x >> 31);
  }

  // The slot holding key, or the free slot where it would go (the table is never full).
  std::size_t probe(std::uint64_t key) const {
    const std::size_t mask = slots_.size() - 1;
    std::size_t i = mix(key) & mask;
    while (slots_[i].used && slots_[i].key != key) i = (i + 1) & mask;
    return i;
  }

  void rehash(std::size_t capacity) {
    std::vector<Slot> old;
    old.swap(slots_);
    slots_.assign(capacity, Slot{});
    for (const Slot& slot : old)
      if (slot.used) slots_[probe(slot.key)] = slot;
  }

  std::vector<Slot> slots_;
  std::size_t size_ = 0;
};

}  // namespace routegraph::model
