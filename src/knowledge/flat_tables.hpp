#pragma once
// Flat storage for the knowledge base (internal): an open-addressing hash map and a pool of
// growable id lists. Both keep their data in a few large arrays instead of one heap node per
// entry, so that loading a million triples does not call malloc a million times, lookups touch
// one or two cache lines, copying is a handful of memcpy calls and tear-down frees a few blocks.
#include <algorithm>
#include <array>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <memory>
#include <utility>
#include <vector>

namespace airet::knowledge::detail {

// Open addressing, linear probing, backward-shift deletion (no tombstones). The key value K{}
// marks an empty slot and is never stored. Slots are {first, second} so that
// `for (auto& [key, value] : map)` reads like a std::unordered_map.
template <class K, class V, class Hash>
class FlatMap {
 public:
  struct Slot {
    K first{};
    V second{};
  };

  template <class S>
  class Iter {
   public:
    Iter(S* at, S* end) : at_(at), end_(end) { skip(); }
    S& operator*() const { return *at_; }
    S* operator->() const { return at_; }
    Iter& operator++() {
      ++at_;
      skip();
      return *this;
    }
    friend bool operator==(const Iter& a, const Iter& b) { return a.at_ == b.at_; }

   private:
    void skip() {
      while (at_ != end_ && at_->first == K{}) ++at_;
    }
    S* at_;
    S* end_;
  };
  using iterator = Iter<Slot>;
  using const_iterator = Iter<const Slot>;

  FlatMap() = default;
  FlatMap(const FlatMap&) = default;
  FlatMap& operator=(const FlatMap&) = default;
  FlatMap(FlatMap&& other) noexcept
      : slots_(std::move(other.slots_)), size_(other.size_), mask_(other.mask_) {
    other.clear();
  }
  FlatMap& operator=(FlatMap&& other) noexcept {
    if (this != &other) {
      slots_ = std::move(other.slots_);
      size_ = other.size_;
      mask_ = other.mask_;
      other.clear();
    }
    return *this;
  }

  [[nodiscard]] std::size_t size() const { return size_; }
  [[nodiscard]] bool empty() const { return size_ == 0; }
  iterator begin() { return {slots_.data(), slots_.data() + slots_.size()}; }
  iterator end() { return {slots_.data() + slots_.size(), slots_.data() + slots_.size()}; }
  const_iterator begin() const { return {slots_.data(), slots_.data() + slots_.size()}; }
  const_iterator end() const {
    return {slots_.data() + slots_.size(), slots_.data() + slots_.size()};
  }

  void clear() {
    slots_.clear();
    size_ = 0;
    mask_ = 0;
  }
  void reserve(std::size_t n) {
    if (n * 5 > slots_.size() * 4) rehash(std::bit_ceil(std::max<std::size_t>(16, n * 5 / 4 + 1)));
  }

  // Smallest power-of-two table that holds the entries within the load limit (after a bulk load
  // whose reservations overshot).
  void shrink_to_fit() {
    const std::size_t want = std::bit_ceil(std::max<std::size_t>(16, size_ * 5 / 4 + 1));
    if (want < slots_.size()) rehash(want);
  }

  // The hot path of every query: the mask is a member (no division by the slot size) and the
  // probe reads the slot array through one pointer.
  V* find_value(const K& key) {
    if (size_ == 0) [[unlikely]]
      return nullptr;
    Slot* const slots = slots_.data();
    for (std::size_t i = Hash{}(key)&mask_;; i = (i + 1) & mask_) {
      Slot& s = slots[i];
      if (s.first == key) [[likely]]
        return &s.second;
      if (s.first == K{}) return nullptr;
    }
  }
  const V* find_value(const K& key) const { return const_cast<FlatMap*>(this)->find_value(key); }
  iterator find(const K& key) {
    V* v = find_value(key);
    if (!v) return end();
    return {slot_of(v), slots_.data() + slots_.size()};
  }
  const_iterator find(const K& key) const {
    const V* v = find_value(key);
    if (!v) return end();
    return {const_cast<FlatMap*>(this)->slot_of(const_cast<V*>(v)), slots_.data() + slots_.size()};
  }
  [[nodiscard]] std::size_t count(const K& key) const { return find_value(key) ? 1 : 0; }

  // Inserts {key, value} if absent; returns the stored value and whether it was inserted.
  std::pair<V*, bool> try_emplace(const K& key, const V& value = V{}) {
    if ((size_ + 1) * 5 > slots_.size() * 4) rehash(std::max<std::size_t>(16, slots_.size() * 2));
    for (std::size_t i = home(key);; i = (i + 1) & mask()) {
      Slot& s = slots_[i];
      if (s.first == key) return {&s.second, false};
      if (s.first == K{}) {
        s.first = key;
        s.second = value;
        ++size_;
        return {&s.second, true};
      }
    }
  }
  V& operator[](const K& key) { return *try_emplace(key).first; }

  bool erase(const K& key) {
    V* v = find_value(key);
    if (!v) return false;
    erase_slot(static_cast<std::size_t>(slot_of(v) - slots_.data()));
    return true;
  }
  void erase(iterator it) { erase_slot(static_cast<std::size_t>(&*it - slots_.data())); }

 private:
  std::size_t mask() const { return mask_; }
  std::size_t home(const K& key) const { return Hash{}(key)&mask_; }
  Slot* slot_of(V* v) {
    return reinterpret_cast<Slot*>(reinterpret_cast<char*>(v) - offsetof(Slot, second));
  }
  void erase_slot(std::size_t i) {
    // Backward shift: move later members of the probe run into the hole when their home slot
    // allows it, so that lookups never need tombstones.
    for (std::size_t j = (i + 1) & mask();; j = (j + 1) & mask()) {
      if (slots_[j].first == K{}) break;
      const std::size_t k = home(slots_[j].first);
      const bool movable = (i <= j) ? (k <= i || k > j) : (k <= i && k > j);
      if (movable) {
        slots_[i] = slots_[j];
        i = j;
      }
    }
    slots_[i] = Slot{};
    --size_;
  }
  void rehash(std::size_t capacity) {
    std::vector<Slot> old(capacity);
    old.swap(slots_);
    mask_ = capacity - 1;
    for (const Slot& s : old) {
      if (s.first == K{}) continue;
      std::size_t i = home(s.first);
      while (!(slots_[i].first == K{})) i = (i + 1) & mask();
      slots_[i] = s;
    }
  }

  std::vector<Slot> slots_;
  std::size_t size_ = 0;
  std::size_t mask_ = 0;  // slots_.size() - 1 (0 when empty)
};

// A list of ids living in an IdPool: what objects(s, p) and subjects(p, o) return. It iterates
// like a std::vector<TermId> and converts to std::span.
struct IdList {
  std::uint32_t* items = nullptr;
  std::uint32_t count = 0;
  std::uint32_t capacity = 0;

  [[nodiscard]] const std::uint32_t* begin() const { return items; }
  [[nodiscard]] const std::uint32_t* end() const { return items + count; }
  [[nodiscard]] const std::uint32_t* data() const { return items; }
  [[nodiscard]] std::size_t size() const { return count; }
  [[nodiscard]] bool empty() const { return count == 0; }
  [[nodiscard]] std::uint32_t front() const { return items[0]; }
  std::uint32_t operator[](std::size_t i) const { return items[i]; }
};

// Memory for IdLists: bump allocation in large blocks that never move (so an IdList's pointer
// stays valid while other lists grow), power-of-two size classes with free lists for lists that
// outgrow their place.
class IdPool {
 public:
  IdPool() = default;
  IdPool(const IdPool&) = delete;
  IdPool& operator=(const IdPool&) = delete;
  IdPool(IdPool&&) noexcept = default;
  IdPool& operator=(IdPool&&) noexcept = default;

  void push_back(IdList& list, std::uint32_t id) {
    if (list.count == list.capacity) grow(list);
    list.items[list.count++] = id;
  }
  // Removes the first occurrence of id, keeping the order of the rest.
  static void erase_value(IdList& list, std::uint32_t id) {
    std::uint32_t* at = std::find(list.items, list.items + list.count, id);
    if (at == list.items + list.count) return;
    std::memmove(at, at + 1, static_cast<std::size_t>(list.items + list.count - at - 1) * 4);
    --list.count;
  }
  // One exact-size block for `total` ids; used when every list is laid out afresh.
  std::uint32_t* allocate_exact(std::size_t total) {
    if (total == 0) return nullptr;
    blocks_.push_back(std::make_unique_for_overwrite<std::uint32_t[]>(total));
    return blocks_.back().get();
  }
  std::uint32_t* allocate(std::size_t n) {
    if (n > kBlock / 4) {
      blocks_.push_back(std::make_unique_for_overwrite<std::uint32_t[]>(n));
      return blocks_.back().get();
    }
    if (left_ < n) {
      blocks_.push_back(std::make_unique_for_overwrite<std::uint32_t[]>(kBlock));
      bump_ = blocks_.back().get();
      left_ = kBlock;
    }
    std::uint32_t* out = bump_;
    bump_ += n;
    left_ -= n;
    return out;
  }
  void clear() {
    blocks_.clear();
    bump_ = nullptr;
    left_ = 0;
    free_.fill(nullptr);
  }

 private:
  static constexpr std::size_t kBlock = std::size_t{1} << 16;  // ids per block (256 KiB)

  void grow(IdList& list) {
    const std::uint32_t capacity = std::bit_ceil(std::max<std::uint32_t>(2, list.count + 1));
    const unsigned cls = static_cast<unsigned>(std::countr_zero(capacity));
    std::uint32_t* fresh = nullptr;
    if (cls < free_.size() && free_[cls]) {
      fresh = free_[cls];
      std::memcpy(&free_[cls], fresh, sizeof(std::uint32_t*));
    } else {
      fresh = allocate(capacity);
    }
    if (list.count) std::memcpy(fresh, list.items, list.count * 4);
    release(list.items, list.capacity);
    list.items = fresh;
    list.capacity = capacity;
  }
  void release(std::uint32_t* items, std::uint32_t capacity) {
    if (capacity < 2) return;  // too small to hold a free-list link: left unused
    const unsigned cls = static_cast<unsigned>(std::bit_width(capacity) - 1);
    if (cls >= free_.size()) return;
    std::memcpy(items, &free_[cls], sizeof(std::uint32_t*));
    free_[cls] = items;
  }

  std::vector<std::unique_ptr<std::uint32_t[]>> blocks_;
  std::uint32_t* bump_ = nullptr;
  std::size_t left_ = 0;
  std::array<std::uint32_t*, 40> free_{};
};

// key -> IdList, the lists in one IdPool. An empty list counts as absent.
// Keys are two 32-bit ids (high: subject or predicate, low: predicate or object). A 64-bit filter
// per high id records which low ids (mod 64) it has ever had a list for, so that a lookup of an
// absent key (most of the reasoner's: "has this part a health?") usually ends after one load
// instead of a probe run of the table.
template <class Hash>
class IdListMap {
 public:
  using Map = FlatMap<std::uint64_t, IdList, Hash>;

  IdListMap() = default;
  IdListMap(IdListMap&&) noexcept = default;
  IdListMap& operator=(IdListMap&&) noexcept = default;
  // Copies lay every list out contiguously (capacity = size) in one block.
  IdListMap(const IdListMap& other) { assign_compact(other); }
  IdListMap& operator=(const IdListMap& other) {
    if (this != &other) assign_compact(other);
    return *this;
  }

  // nullptr when the key has no (or an empty) list.
  [[nodiscard]] const IdList* find_list(std::uint64_t key) const {
    const std::uint64_t high = key >> 32;
    if (high >= filter_.size() || !(filter_[high] & filter_bit(key))) return nullptr;
    const IdList* l = map_.find_value(key);
    return l && l->count ? l : nullptr;
  }
  // Map-like lookup for callers that iterate it->second.
  [[nodiscard]] typename Map::const_iterator find(std::uint64_t key) const {
    auto it = map_.find(key);
    return it != map_.end() && it->second.count ? it : map_.end();
  }
  [[nodiscard]] typename Map::const_iterator end() const { return map_.end(); }
  [[nodiscard]] typename Map::const_iterator begin() const { return map_.begin(); }

  // Appends id to the list of key; returns true if the list was empty before.
  bool append(std::uint64_t key, std::uint32_t id) {
    const std::uint64_t high = key >> 32;
    if (high >= filter_.size()) filter_.resize(std::max<std::size_t>(high + 1, filter_.size() * 2));
    filter_[high] |= filter_bit(key);
    IdList& l = map_[key];
    const bool first = l.count == 0;
    pool_.push_back(l, id);
    return first;
  }
  // Removes id from the list of key; returns true if the list became empty.
  bool remove(std::uint64_t key, std::uint32_t id) {
    IdList* l = map_.find_value(key);
    if (!l) return false;
    IdPool::erase_value(*l, id);
    return l->count == 0;
  }
  void reserve(std::size_t keys) { map_.reserve(keys); }
  void clear() {
    map_.clear();
    pool_.clear();
    filter_.clear();
  }
  [[nodiscard]] std::size_t size() const { return map_.size(); }
  // Lays every list out contiguously again (after a bulk load, whose growth left holes).
  void compact() {
    map_.shrink_to_fit();
    IdListMap copy(*this);
    *this = std::move(copy);
  }

 private:
  static std::uint64_t filter_bit(std::uint64_t key) { return std::uint64_t{1} << (key & 63); }

  void assign_compact(const IdListMap& other) {
    map_ = other.map_;
    filter_ = other.filter_;
    pool_.clear();
    std::size_t total = 0;
    for (const auto& [key, list] : map_) total += list.count;
    std::uint32_t* at = pool_.allocate_exact(total);
    for (auto& [key, list] : map_) {
      if (list.count) std::memcpy(at, list.items, list.count * 4);
      list.items = at;
      list.capacity = list.count;
      at += list.count;
    }
  }

  Map map_;
  IdPool pool_;
  std::vector<std::uint64_t> filter_;  // by high id: bits of the low ids (mod 64) it had lists for
};

// Copy-on-write holder of a table: copies of a knowledge base (snapshots, trials) share the
// tables until one of them changes one; that one then clones it. Reads forward to the table.
template <class T>
class Cow {
 public:
  Cow() : table_(std::make_shared<T>()) {}

  [[nodiscard]] const T& get() const { return *table_; }
  T& write() {
    if (table_.use_count() > 1) table_ = std::make_shared<T>(*table_);
    return *table_;
  }

  // ---- reads
  auto begin() const { return get().begin(); }
  auto end() const { return get().end(); }
  template <class K>
  auto find(const K& key) const {
    return get().find(key);
  }
  template <class K>
  auto find_value(const K& key) const {
    return get().find_value(key);
  }
  template <class K>
  auto find_list(const K& key) const {
    return get().find_list(key);
  }
  template <class K>
  [[nodiscard]] std::size_t count(const K& key) const {
    return get().count(key);
  }
  [[nodiscard]] std::size_t size() const { return get().size(); }
  [[nodiscard]] bool empty() const { return get().size() == 0; }

  // ---- writes
  template <class... A>
  auto try_emplace(A&&... args) {
    return write().try_emplace(std::forward<A>(args)...);
  }
  template <class K>
  auto erase(const K& key) {
    return write().erase(key);
  }
  template <class... A>
  auto append(A&&... args) {
    return write().append(std::forward<A>(args)...);
  }
  template <class... A>
  auto remove(A&&... args) {
    return write().remove(std::forward<A>(args)...);
  }
  void reserve(std::size_t n) { write().reserve(n); }
  void clear() { table_ = std::make_shared<T>(); }

 private:
  std::shared_ptr<T> table_;
};

}  // namespace airet::knowledge::detail
