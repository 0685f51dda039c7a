#pragma once
// Flat storage for the knowledge base (internal): an open-addressing hash map and a pool of
// growable id lists. Both keep their data in a few large arrays instead of one heap node per
// entry, so that loading a million triples does not call malloc a million times, lookups touch
// one or two cache lines, copying is a handful of memcpy calls and tear-down frees a few blocks.
#include <algorithm>
#include <array>
#include <atomic>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <utility>
#include <vector>

namespace airet::knowledge::detail {

// Open addressing, linear probing, backward-shift deletion (no tombstones). The key value K{}
// marks an empty slot and is never stored. The table has any size (not only powers of two): a
// hash is mapped to a slot by a multiply-shift of its 64 bits, so a table fitted after a bulk
// load is about 80 % full whatever the number of entries, instead of 40-80 %. Slots are {first,
// second} so that `for (auto& [key, value] : map)` reads like a std::unordered_map.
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
      : slots_(std::move(other.slots_)), size_(other.size_), capacity_(other.capacity_) {
    other.clear();
  }
  FlatMap& operator=(FlatMap&& other) noexcept {
    if (this != &other) {
      slots_ = std::move(other.slots_);
      size_ = other.size_;
      capacity_ = other.capacity_;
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
    capacity_ = 0;
  }
  // Room for n entries; a table that must grow at least doubles (loading a folder reserves
  // once per file: no rehash per file).
  void reserve(std::size_t n) {
    if (n * 5 > slots_.size() * 4)
      rehash(std::max<std::size_t>({16, n * 5 / 4 + 1, slots_.size() * 2}));
  }

  // The smallest table that holds the entries within the load limit (after a bulk load whose
  // reservations overshot).
  void shrink_to_fit() {
    const std::size_t want = std::max<std::size_t>(16, size_ * 5 / 4 + 1);
    if (want < slots_.size()) rehash(want);
  }

  // The hot path of every query: the capacity is a member (no division by the slot size) and
  // the probe reads the slot array through one pointer.
  V* find_value(const K& key) {
    if (size_ == 0) [[unlikely]]
      return nullptr;
    Slot* const slots = slots_.data();
    for (std::size_t i = home(key);; i = next(i)) {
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
    for (std::size_t i = home(key);; i = next(i)) {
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

  // ---- store images (image.cpp): the slot array as it is
  [[nodiscard]] const std::vector<Slot>& slots() const { return slots_; }
  // Takes a slot array written by slots(); false (and the map unchanged) when it cannot be one
  // this map made: an empty array or one within the load limit, so that every probe meets an
  // empty slot.
  bool assign_slots(std::vector<Slot> slots) {
    std::size_t used = 0;
    for (const Slot& s : slots) used += s.first == K{} ? 0 : 1;
    if (!slots.empty() && (slots.size() < 16 || used * 5 > slots.size() * 4 ||
                           slots.size() >= (std::size_t{1} << 32)))
      return false;
    slots_ = std::move(slots);
    size_ = used;
    capacity_ = slots_.size();
    return true;
  }

  bool erase(const K& key) {
    V* v = find_value(key);
    if (!v) return false;
    erase_slot(static_cast<std::size_t>(slot_of(v) - slots_.data()));
    return true;
  }
  void erase(iterator it) { erase_slot(static_cast<std::size_t>(&*it - slots_.data())); }

 private:
  // The top 32 bits of the hash scaled to the capacity (below 2^32 slots).
  std::size_t home(const K& key) const {
    const auto h = static_cast<std::uint64_t>(Hash{}(key));
    return static_cast<std::size_t>(((h >> 32) * capacity_) >> 32);
  }
  std::size_t next(std::size_t i) const { return i + 1 == capacity_ ? 0 : i + 1; }
  Slot* slot_of(V* v) {
    return reinterpret_cast<Slot*>(reinterpret_cast<char*>(v) - offsetof(Slot, second));
  }
  void erase_slot(std::size_t i) {
    // Backward shift: move later members of the probe run into the hole when their home slot
    // allows it, so that lookups never need tombstones.
    for (std::size_t j = next(i);; j = next(j)) {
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
    capacity_ = capacity;
    for (const Slot& s : old) {
      if (s.first == K{}) continue;
      std::size_t i = home(s.first);
      while (!(slots_[i].first == K{})) i = next(i);
      slots_[i] = s;
    }
  }

  std::vector<Slot> slots_;
  std::size_t size_ = 0;
  std::size_t capacity_ = 0;  // slots_.size()
};

// A read-only view of the ids of one key: what objects(s, p) and subjects(p, o) return. It
// iterates like a std::vector<TermId>, tests false when empty, and stays valid until the map it
// came from changes.
struct IdView {
  const std::uint32_t* items = nullptr;
  std::uint32_t count = 0;

  [[nodiscard]] const std::uint32_t* begin() const { return items; }
  [[nodiscard]] const std::uint32_t* end() const { return items + count; }
  [[nodiscard]] const std::uint32_t* data() const { return items; }
  [[nodiscard]] std::size_t size() const { return count; }
  [[nodiscard]] bool empty() const { return count == 0; }
  [[nodiscard]] std::uint32_t front() const { return items[0]; }
  std::uint32_t operator[](std::size_t i) const { return items[i]; }
  explicit operator bool() const { return count != 0; }
  // Pointer-like use (`if (const auto v = objects(s, p)) for (TermId o : *v)`).
  const IdView* operator->() const { return this; }
  const IdView& operator*() const { return *this; }
};

// The list of one key as the map slot holds it, 8 bytes: one id is kept in the slot itself (most
// (p, o) keys have a single subject, and most (s, p) keys a single object), longer lists live in
// the pool at an offset. While loading, a pooled list has a power-of-two capacity; once laid out
// afresh (compact(), copies) its capacity is its size, which the top bit of `bits` records.
struct IdList {
  std::uint32_t at = 0;    // count == 1: the id; count >= 2: offset of the items in the pool
  std::uint32_t bits = 0;  // count (low 31 bits), exact-capacity flag (bit 31)

  static constexpr std::uint32_t kExact = std::uint32_t{1} << 31;
  [[nodiscard]] std::uint32_t count() const { return bits & ~kExact; }
  [[nodiscard]] bool exact() const { return (bits & kExact) != 0; }
  [[nodiscard]] std::uint32_t capacity() const {
    const std::uint32_t n = count();
    return n < 2 ? n : exact() ? n : std::bit_ceil(n);
  }
};

// Memory for pooled IdLists: one growable array addressed by offsets (so it may move while it
// grows), power-of-two size classes with free lists for lists that outgrow their place (the
// free-list link is written into the freed items).
class IdPool {
 public:
  [[nodiscard]] std::uint32_t* at(std::uint32_t offset) { return items_.data() + offset; }
  [[nodiscard]] const std::uint32_t* at(std::uint32_t offset) const {
    return items_.data() + offset;
  }
  // Offset of room for `n` ids (n a power of two >= 2, or any n when `exact`).
  std::uint32_t allocate(std::uint32_t n, bool exact = false) {
    if (!exact) {
      const auto cls = static_cast<unsigned>(std::countr_zero(n));
      if (cls < free_.size() && free_[cls] != kNone) {
        const std::uint32_t out = free_[cls];
        free_[cls] = items_[out];
        return out;
      }
    }
    const auto out = static_cast<std::uint32_t>(items_.size());
    if (items_.size() + n > kMaxItems) throw std::length_error("knowledge index pool full");
    items_.resize(items_.size() + n);
    return out;
  }
  // Gives back room of a power-of-two capacity >= 2 (exact-size room is left unused).
  void release(std::uint32_t offset, std::uint32_t capacity) {
    if (capacity < 2 || !std::has_single_bit(capacity)) return;
    const auto cls = static_cast<unsigned>(std::countr_zero(capacity));
    if (cls >= free_.size()) return;
    items_[offset] = free_[cls];
    free_[cls] = offset;
  }
  void reserve(std::size_t n) { items_.reserve(n); }
  void clear() {
    items_ = {};
    free_.fill(kNone);
  }
  [[nodiscard]] std::size_t size() const { return items_.size(); }
  // ---- store images: a pool laid out afresh (no free room) as its items
  [[nodiscard]] bool has_free_room() const {
    return std::any_of(free_.begin(), free_.end(), [](std::uint32_t f) { return f != kNone; });
  }
  [[nodiscard]] const std::vector<std::uint32_t>& items() const { return items_; }
  void assign_items(std::vector<std::uint32_t> items) {
    items_ = std::move(items);
    free_.fill(kNone);
  }

 private:
  static constexpr std::uint32_t kNone = ~std::uint32_t{0};
  static constexpr std::size_t kMaxItems = std::size_t{1} << 32;
  std::vector<std::uint32_t> items_;
  std::array<std::uint32_t, 32> free_ = make_free();
  static std::array<std::uint32_t, 32> make_free() {
    std::array<std::uint32_t, 32> a{};
    a.fill(kNone);
    return a;
  }
};

// key -> list of ids, the longer lists in one IdPool. An empty list counts as absent.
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
  // Copies lay every list out contiguously (capacity = size).
  IdListMap(const IdListMap& other) { assign_compact(other); }
  IdListMap& operator=(const IdListMap& other) {
    if (this != &other) assign_compact(other);
    return *this;
  }

  // Empty when the key has no (or an empty) list.
  [[nodiscard]] IdView find_list(std::uint64_t key) const {
    const std::uint64_t high = key >> 32;
    if (high >= filter_.size() || !(filter_[high] & filter_bit(key))) return {};
    const IdList* l = map_.find_value(key);
    return l ? view(*l) : IdView{};
  }
  // The ids of a list held by this map (a slot of begin()..end()).
  [[nodiscard]] IdView view(const IdList& l) const {
    const std::uint32_t n = l.count();
    if (n == 0) return {};
    return {n == 1 ? &l.at : pool_.at(l.at), n};
  }
  [[nodiscard]] typename Map::const_iterator end() const { return map_.end(); }
  [[nodiscard]] typename Map::const_iterator begin() const { return map_.begin(); }

  // Appends id to the list of key; returns true if the list was empty before.
  bool append(std::uint64_t key, std::uint32_t id) {
    const std::uint64_t high = key >> 32;
    if (high >= filter_.size()) filter_.resize(std::max<std::size_t>(high + 1, filter_.size() * 2));
    filter_[high] |= filter_bit(key);
    IdList& l = map_[key];
    const std::uint32_t n = l.count();
    if (n == 0) {
      l.at = id;
      l.bits = 1;
      return true;
    }
    if (n == 1) {
      const std::uint32_t room = pool_.allocate(2);
      std::uint32_t* items = pool_.at(room);
      items[0] = l.at;
      items[1] = id;
      l.at = room;
      l.bits = 2;
      return false;
    }
    const std::uint32_t capacity = l.capacity();
    if (n == capacity) {
      const std::uint32_t room = pool_.allocate(std::bit_ceil(n + 1));
      std::memcpy(pool_.at(room), pool_.at(l.at), std::size_t{n} * 4);
      pool_.release(l.at, l.exact() ? 0 : capacity);
      l.at = room;
    }
    pool_.at(l.at)[n] = id;
    l.bits = n + 1;  // a relocated or power-of-two list: not exact
    return false;
  }
  // Removes the first occurrence of id from the list of key (keeping the order of the rest);
  // returns true if the list became empty.
  bool remove(std::uint64_t key, std::uint32_t id) {
    IdList* l = map_.find_value(key);
    if (!l) return false;
    const std::uint32_t n = l->count();
    if (n == 0) return false;
    if (n == 1) {
      if (l->at != id) return false;
      l->bits = 0;
      return true;
    }
    std::uint32_t* items = pool_.at(l->at);
    std::uint32_t* hit = std::find(items, items + n, id);
    if (hit == items + n) return false;
    std::memmove(hit, hit + 1, static_cast<std::size_t>(items + n - hit - 1) * 4);
    if (n == 2) {  // one left: back into the slot
      const std::uint32_t last = items[0];
      pool_.release(l->at, l->exact() ? 0 : l->capacity());
      l->at = last;
      l->bits = 1;
    } else {
      // capacity() may now read less than the room holds (bit_ceil(n - 1), or n - 1 when
      // exact): never more, so the room is at worst relocated early or recycled as smaller.
      l->bits = (l->bits & IdList::kExact) | (n - 1);
    }
    return false;
  }
  void reserve(std::size_t keys) { map_.reserve(keys); }
  void clear() {
    map_.clear();
    pool_.clear();
    filter_.clear();
  }
  [[nodiscard]] std::size_t size() const { return map_.size(); }
  // ---- store images (image.cpp)
  [[nodiscard]] const Map& map() const { return map_; }
  [[nodiscard]] const std::vector<std::uint32_t>& pool_items() const { return pool_.items(); }
  [[nodiscard]] const std::vector<std::uint64_t>& filter() const { return filter_; }
  // Laid out afresh (every list exact, no free room in the pool): what an image holds.
  [[nodiscard]] bool compacted() const {
    if (pool_.has_free_room()) return false;
    for (const auto& [key, list] : map_)
      if (list.count() >= 2 && !list.exact()) return false;
    return true;
  }
  // Takes the parts written by map(), pool_items() and filter() of a compacted map; false (and
  // this map unchanged) unless every list lies inside the pool and every key is in the filter.
  bool assign(Map map, std::vector<std::uint32_t> pool, std::vector<std::uint64_t> filter) {
    for (const auto& [key, list] : map) {
      const std::uint64_t high = key >> 32;
      if (high >= filter.size() || !(filter[high] & filter_bit(key))) return false;
      const std::uint32_t n = list.count();
      if (n >= 2 && (!list.exact() || std::uint64_t{list.at} + n > pool.size())) return false;
    }
    map_ = std::move(map);
    pool_.assign_items(std::move(pool));
    filter_ = std::move(filter);
    return true;
  }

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
    for (const auto& [key, list] : map_)
      if (list.count() >= 2) total += list.count();
    pool_.reserve(total);
    for (auto& [key, list] : map_) {
      const std::uint32_t n = list.count();
      if (n < 2) continue;
      const std::uint32_t room = pool_.allocate(n, true);
      std::memcpy(pool_.at(room), other.pool_.at(list.at), std::size_t{n} * 4);
      list.at = room;
      list.bits = n | IdList::kExact;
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
    if (table_.use_count() > 1) {
      table_ = std::make_shared<T>(*table_);
    } else {
      // use_count() is a relaxed read: order this write after the reads of an owner that has just
      // let go of the table on another thread (a snapshot dropped while a live base writes).
      std::atomic_thread_fence(std::memory_order_acquire);
    }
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
