// Store images and the image cache (image.hpp).
//
// An image is the knowledge base's state as a load leaves it: the terms, the flat tables as
// their bytes (slots, pooled lists, filters), provenance, the closed schema, the files read and
// the load's warnings, followed by the questions the load asked of the file system. Reading
// one back is a few memcpy calls and one pass that indexes the terms and checks every id, so
// the AIR-lab store is ready in a fraction of the time its parse and entailment take.
#include "image.hpp"

#include <dirent.h>
#include <elf.h>
#include <fcntl.h>
#include <link.h>
#include <sys/mman.h>
#include <sys/random.h>
#include <sys/stat.h>
#include <unistd.h>
#include <xxhash.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <new>
#include <type_traits>
#include <utility>

namespace airet::knowledge {

namespace fs = std::filesystem;

fs::path default_image_cache() {
  if (const char* dir = std::getenv("AIRET_CACHE_DIR")) {
    if (std::string_view(dir) == "off") return {};
    if (*dir) return dir;
  }
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg == '/')
    return fs::path(xdg) / "airet";
  if (const char* home = std::getenv("HOME"); home && *home == '/')
    return fs::path(home) / ".cache" / "airet";
  return {};
}

namespace detail {

namespace {

constexpr std::string_view kMagic = "AIRETKB\n";
constexpr std::uint32_t kFormat = 1;  // bump when what is written changes
constexpr std::size_t kHeaderBytes = 8 + 4 + 4 + 8 + 8 + 8 + 8;

// What the raw tables depend on besides the format: the sizes of what is written as bytes, the
// byte order, and the hash functions that place keys in their slots (a table read back is only
// right if every key hashes to the slot it was written in).
std::uint64_t layout_fingerprint() {
  std::uint64_t f = sizeof(FactTable::Slot);
  f = f * 131 + sizeof(SubjectIndex::Map::Slot);
  f = f * 131 + sizeof(IdIndex::Map::Slot);
  f = f * 131 + sizeof(CompactLocation);
  f = f * 131 + sizeof(WellKnown);
  const std::uint32_t order = 0x01020304;
  unsigned char first = 0;
  std::memcpy(&first, &order, 1);
  f = f * 131 + first;
  f ^= TripleHash{}(Triple{1, 2, 3});
  f ^= IdHash{}(0x0000000500000007ULL) * 3;
  f ^= SubjectHash{}(0x0000000B0000000DULL) * 5;
  return f;
}

// The build ids of the code that decides what a load produces: the object holding this file
// (the airet binary, the Python module, libairet_knowledge.so) and the libraries it parses and
// digests with. Any rebuild or library upgrade makes earlier images "made by another build".
const char kAnchor = 0;
std::uint64_t code_fingerprint() {
  static const std::uint64_t value = [] {
    struct Found {
      std::vector<std::string> ids;  // sorted before hashing: load order differs by program
      bool own = false;
    } found;
    dl_iterate_phdr(
        [](dl_phdr_info* info, std::size_t, void* data) {
          auto& out = *static_cast<Found*>(data);
          const auto anchor = reinterpret_cast<std::uintptr_t>(&kAnchor);
          bool own = false;
          for (int i = 0; i < info->dlpi_phnum; ++i) {
            const auto& ph = info->dlpi_phdr[i];
            const std::uintptr_t start = info->dlpi_addr + ph.p_vaddr;
            if (ph.p_type == PT_LOAD && anchor >= start && anchor < start + ph.p_memsz) own = true;
          }
          const std::string_view name = info->dlpi_name ? info->dlpi_name : "";
          const bool parser =
              name.find("libserd") != name.npos || name.find("libtinyxml2") != name.npos ||
              name.find("libxxhash") != name.npos || name.find("libstdc++") != name.npos;
          if (!own && !parser) return 0;
          for (int i = 0; i < info->dlpi_phnum; ++i) {
            const auto& ph = info->dlpi_phdr[i];
            if (ph.p_type != PT_NOTE) continue;
            // Note entries: a 12-byte header, the name and the descriptor, each padded to the
            // segment's alignment (4, or 8 for .note.gnu.property) from the entry's start.
            const std::size_t align = ph.p_align > 4 ? ph.p_align : 4;
            auto pad = [align](std::size_t n) { return (n + align - 1) / align * align; };
            const char* at = reinterpret_cast<const char*>(info->dlpi_addr + ph.p_vaddr);
            const char* const end = at + ph.p_memsz;
            while (end - at >= static_cast<std::ptrdiff_t>(sizeof(ElfW(Nhdr)))) {
              ElfW(Nhdr) note;
              std::memcpy(&note, at, sizeof note);
              const char* note_name = at + sizeof note;
              const std::size_t desc_at = pad(sizeof note + note.n_namesz);
              if (static_cast<std::size_t>(end - at) < desc_at + note.n_descsz) break;
              const char* desc = at + desc_at;
              if (note.n_type == NT_GNU_BUILD_ID && note.n_namesz == 4 &&
                  std::memcmp(note_name, "GNU", 4) == 0) {
                out.ids.emplace_back(desc, note.n_descsz);
                out.own = out.own || own;
              }
              at += pad(desc_at + note.n_descsz);
            }
          }
          return 0;
        },
        &found);
    std::sort(found.ids.begin(), found.ids.end());
    std::string all;
    for (const auto& id : found.ids) all.append(id).push_back('|');
    if (!found.own) {
      // no build id to tell this build by (linked with --build-id=none): images are for this
      // process only
      char random[16] = {};
      (void)::getrandom(random, sizeof random, 0);
      all.append(random, sizeof random);
    }
    return static_cast<std::uint64_t>(XXH3_64bits(all.data(), all.size()));
  }();
  return value;
}

std::uint64_t build_fingerprint() {
  return layout_fingerprint() * 31 + code_fingerprint();
}

class Writer {
 public:
  void u8(std::uint8_t v) { out_.push_back(static_cast<char>(v)); }
  void u32(std::uint32_t v) { raw(&v, sizeof v); }
  void u64(std::uint64_t v) { raw(&v, sizeof v); }
  void f64(double v) { raw(&v, sizeof v); }
  void str(std::string_view s) {
    u64(s.size());
    out_.append(s);
  }
  template <class T>
  void array(const std::vector<T>& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    u64(v.size());
    raw(v.data(), v.size() * sizeof(T));
  }
  void raw(const void* p, std::size_t n) {
    if (n > 0) out_.append(static_cast<const char*>(p), n);
  }
  std::string take() { return std::move(out_); }

 private:
  std::string out_;
};

class Reader {
 public:
  explicit Reader(std::string_view in) : in_(in) {}
  std::uint8_t u8(const char* what) {
    need(1, what);
    return static_cast<std::uint8_t>(in_[at_++]);
  }
  std::uint32_t u32(const char* what) { return pod<std::uint32_t>(what); }
  std::uint64_t u64(const char* what) { return pod<std::uint64_t>(what); }
  double f64(const char* what) { return pod<double>(what); }
  std::string str(const char* what) {
    const std::uint64_t n = count(1, what);
    std::string s(in_.substr(at_, static_cast<std::size_t>(n)));
    at_ += static_cast<std::size_t>(n);
    return s;
  }
  template <class T>
  std::vector<T> array(const char* what) {
    const std::uint64_t n = count(sizeof(T), what);
    std::vector<T> v(static_cast<std::size_t>(n));
    if (!v.empty()) std::memcpy(v.data(), in_.data() + at_, v.size() * sizeof(T));
    at_ += v.size() * sizeof(T);
    return v;
  }
  // A count of items of at least `bytes_each` bytes that the rest of the input can hold.
  std::uint64_t count(std::size_t bytes_each, const char* what) {
    const std::uint64_t n = u64(what);
    if (n > (in_.size() - at_) / std::max<std::size_t>(bytes_each, 1))
      fail(what, "count too large");
    return n;
  }
  [[nodiscard]] bool at_end() const { return at_ == in_.size(); }
  [[noreturn]] void fail(const char* what, const char* problem) const {
    throw KnowledgeError(std::string("store image: ") + what + ": " + problem + " (byte " +
                         std::to_string(at_) + ")");
  }

 private:
  template <class T>
  T pod(const char* what) {
    need(sizeof(T), what);
    T v;
    std::memcpy(&v, in_.data() + at_, sizeof(T));
    at_ += sizeof(T);
    return v;
  }
  void need(std::size_t n, const char* what) const {
    if (in_.size() - at_ < n) fail(what, "truncated");
  }
  std::string_view in_;
  std::size_t at_ = 0;
};

using IdMap = std::unordered_map<TermId, std::vector<TermId>>;

// Maps and sets in key order, so that an image decoded and written again is the same bytes.
void write_map(Writer& w, const IdMap& m) {
  std::vector<const IdMap::value_type*> entries;
  entries.reserve(m.size());
  for (const auto& entry : m) entries.push_back(&entry);
  std::sort(entries.begin(), entries.end(), [](auto* a, auto* b) { return a->first < b->first; });
  w.u64(entries.size());
  for (const auto* entry : entries) {
    w.u32(entry->first);
    w.array(entry->second);
  }
}

void write_set(Writer& w, const std::unordered_set<TermId>& s) {
  std::vector<TermId> ids(s.begin(), s.end());
  std::sort(ids.begin(), ids.end());
  w.array(ids);
}

template <class Map>
void write_id_lists(Writer& w, const IdListMap<Map>& m) {
  w.array(m.map().slots());
  w.array(m.pool_items());
  w.array(m.filter());
}

// ---- reading, every id checked against the number of terms

struct Checked {
  Reader& r;
  std::size_t terms;

  TermId id(TermId v, const char* what, bool zero_ok = false) const {
    if (v >= terms || (v == kNoTerm && !zero_ok)) r.fail(what, "term id out of range");
    return v;
  }
  IdMap map(const char* what) const {
    IdMap m;
    const std::uint64_t n = r.count(12, what);
    m.reserve(static_cast<std::size_t>(n));
    for (std::uint64_t i = 0; i < n; ++i) {
      const TermId key = id(r.u32(what), what);
      auto ids = r.array<TermId>(what);
      for (TermId v : ids) id(v, what);
      if (!m.emplace(key, std::move(ids)).second) r.fail(what, "key twice");
    }
    return m;
  }
  std::unordered_set<TermId> set(const char* what) const {
    const auto ids = r.array<TermId>(what);
    for (TermId v : ids) id(v, what);
    return {ids.begin(), ids.end()};
  }
  template <class Hash>
  void id_lists(IdListMap<Hash>& out, const char* what) const {
    typename IdListMap<Hash>::Map map;
    if (!map.assign_slots(r.array<typename IdListMap<Hash>::Map::Slot>(what)))
      r.fail(what, "not a table this build writes");
    auto pool = r.array<std::uint32_t>(what);
    auto filter = r.array<std::uint64_t>(what);
    // Every id: the pooled ones in one pass over the pool, the rest with their keys.
    if (!pool.empty() && (*std::max_element(pool.begin(), pool.end()) >= terms ||
                          std::find(pool.begin(), pool.end(), kNoTerm) != pool.end()))
      r.fail(what, "term id out of range");
    for (const auto& [key, list] : map) {
      id(static_cast<TermId>(key >> 32), what, true);
      id(static_cast<TermId>(key & 0xFFFFFFFFU), what);
      if (list.count() == 1) id(list.at, what);
    }
    if (!out.assign(std::move(map), std::move(pool), std::move(filter)))
      r.fail(what, "a list outside its pool or a key outside its filter");
  }
};

}  // namespace

std::string image_key(const std::vector<fs::path>& paths, const LoadOptions& options) {
  Writer w;
  std::error_code ec;
  w.str(fs::current_path(ec).string());
  w.u64(paths.size());
  for (const auto& p : paths) w.str(p.string());
  w.u64(options.catalogs.size());
  for (const auto& c : options.catalogs) w.str(c.string());
  w.u8(options.follow_imports ? 1 : 0);
  w.u64(options.max_nesting_depth);
  w.u64(options.max_file_bytes);
  return w.take();
}

std::string encode_image(const Impl& impl, const std::vector<LoadInputs::Question>& questions,
                         std::string_view key) {
  if (!impl.sp_index.get().compacted() || !impl.po_index.get().compacted() ||
      !impl.subject_predicates.get().compacted())
    return {};
  Writer w;
  w.str(key);
  w.u64(questions.size());
  for (const auto& q : questions) {
    w.u8(static_cast<std::uint8_t>(q.ask));
    w.str(q.path);
    w.u64(q.limit);
    w.u64(q.answer.low);
    w.u64(q.answer.high);
  }
  // terms
  w.u64(impl.terms.size());
  for (std::size_t i = 0; i < impl.terms.size(); ++i) {
    const Term& t = impl.terms[i];
    w.u8(static_cast<std::uint8_t>(t.kind));
    w.u8(t.has_number ? 1 : 0);
    w.u32(t.datatype);
    w.f64(t.number);
    w.str(t.text);
    w.str(t.language);
  }
  static_assert(std::is_trivially_copyable_v<WellKnown> && sizeof(WellKnown) % sizeof(TermId) == 0);
  std::vector<TermId> wk_ids(sizeof(WellKnown) / sizeof(TermId));
  std::memcpy(wk_ids.data(), &impl.wk, sizeof impl.wk);
  w.array(wk_ids);
  w.u64(impl.prefixes.size());
  for (const auto& [prefix, iri] : impl.prefixes) {
    w.str(prefix);
    w.str(iri);
  }
  // triples
  w.array(impl.facts.get().slots());
  write_id_lists(w, impl.sp_index.get());
  write_id_lists(w, impl.po_index.get());
  write_id_lists(w, impl.subject_predicates.get());
  w.array(impl.locations.get());
  w.u64(impl.asserted_count);
  w.u64(impl.inferred_count);
  // schema
  const Schema& sc = *impl.schema;
  for (const IdMap* m :
       {&sc.class_supers, &sc.class_subs, &sc.property_supers, &sc.property_subs, &sc.inverses,
        &sc.domains, &sc.domain_of_class, &sc.range_of_class, &impl.ranges})
    write_map(w, *m);
  write_set(w, sc.transitive);
  write_set(w, sc.symmetric);  // (the rule bits are derived from the maps when read)
  // files, diagnostics, versions
  w.u64(impl.files.size());
  for (const auto& f : impl.files) w.str(f.string());
  w.u64(impl.diagnostics.size());
  for (const auto& d : impl.diagnostics) {
    w.u8(static_cast<std::uint8_t>(d.severity));
    w.str(d.file);
    w.u32(d.line);
    w.str(d.check);
    w.str(d.message);
  }
  w.u64(impl.version);
  std::vector<std::pair<TermId, std::uint64_t>> versions(impl.subject_versions.begin(),
                                                         impl.subject_versions.end());
  std::sort(versions.begin(), versions.end());
  w.u64(versions.size());
  for (const auto& [subject, version] : versions) {
    w.u32(subject);
    w.u64(version);
  }
  return w.take();
}

DecodedImage decode_image(std::string_view payload) {
  Reader r(payload);
  DecodedImage out;
  out.key = r.str("key");
  const std::uint64_t questions = r.count(8 + 1 + 8 + 16, "questions");
  out.questions.reserve(static_cast<std::size_t>(questions));
  for (std::uint64_t i = 0; i < questions; ++i) {
    LoadInputs::Question q;
    const std::uint8_t ask = r.u8("question");
    if (ask > static_cast<std::uint8_t>(LoadInputs::Ask::Read)) r.fail("question", "unknown kind");
    q.ask = static_cast<LoadInputs::Ask>(ask);
    q.path = r.str("question");
    q.limit = r.u64("question");
    q.answer.low = r.u64("question");
    q.answer.high = r.u64("question");
    out.questions.push_back(std::move(q));
  }

  out.impl = std::make_unique<Impl>(Unfilled{});
  Impl& impl = *out.impl;
  const std::uint64_t term_count = r.count(1 + 1 + 4 + 8 + 8 + 8, "terms");
  if (term_count == 0 || term_count >= (std::uint64_t{1} << 32)) r.fail("terms", "no term 0");
  const Checked check{r, static_cast<std::size_t>(term_count)};
  TermChunks terms;
  for (std::uint64_t i = 0; i < term_count; ++i) {
    Term t;
    const std::uint8_t kind = r.u8("term");
    if (kind > static_cast<std::uint8_t>(TermKind::Literal)) r.fail("term", "unknown kind");
    t.kind = static_cast<TermKind>(kind);
    t.has_number = r.u8("term") != 0;
    t.datatype = check.id(r.u32("term"), "term datatype", t.kind != TermKind::Literal);
    t.number = r.f64("term");
    t.text = r.str("term");
    t.language = r.str("term");
    terms.push_back(std::move(t));
  }
  impl.terms.reset_to(TermStore::indexed(std::move(terms)));
  WellKnown wk;
  const auto wk_ids = r.array<TermId>("well-known terms");
  if (wk_ids.size() * sizeof(TermId) != sizeof wk) r.fail("well-known terms", "wrong count");
  for (TermId v : wk_ids) check.id(v, "well-known terms");
  std::memcpy(&wk, wk_ids.data(), sizeof wk);
  impl.wk = wk;
  for (std::uint64_t i = 0, n = r.count(16, "prefixes"); i < n; ++i) {
    std::string prefix = r.str("prefix");
    impl.prefixes[std::move(prefix)] = r.str("prefix");
  }

  if (!impl.facts.write().assign_slots(r.array<FactTable::Slot>("facts")))
    r.fail("facts", "not a table this build writes");
  check.id_lists(impl.sp_index.write(), "(s,p) index");
  check.id_lists(impl.po_index.write(), "(p,o) index");
  check.id_lists(impl.subject_predicates.write(), "subject index");
  impl.locations.write() = r.array<CompactLocation>("locations");
  impl.asserted_count = static_cast<std::size_t>(r.u64("counts"));
  impl.inferred_count = static_cast<std::size_t>(r.u64("counts"));
  if (impl.asserted_count != impl.facts.size()) r.fail("counts", "asserted triples miscounted");
  for (const auto& [t, bits] : impl.facts.get()) {
    check.id(t.subject, "fact");
    check.id(t.predicate, "fact");
    check.id(t.object, "fact");
    if (bits.location() != 0 && bits.location() >= impl.locations.size())
      r.fail("fact", "location out of range");
  }

  auto schema = std::make_shared<Schema>();
  for (IdMap* m : {&schema->class_supers, &schema->class_subs, &schema->property_supers,
                   &schema->property_subs, &schema->inverses, &schema->domains,
                   &schema->domain_of_class, &schema->range_of_class, &impl.ranges})
    *m = check.map("schema");
  schema->transitive = check.set("schema");
  schema->symmetric = check.set("schema");
  // Derived, not read: entailment looks a rule's map up whenever its bit is set.
  schema->mark_rules(impl.ranges, static_cast<std::size_t>(term_count));
  impl.schema = std::move(schema);

  const std::uint64_t files = r.count(8, "files");
  for (std::uint64_t i = 0; i < files; ++i) impl.files.emplace_back(r.str("file"));
  for (const CompactLocation& l : impl.locations.get())
    if (l.file > impl.files.size()) r.fail("locations", "file out of range");
  for (std::uint64_t i = 0, n = r.count(1 + 8 + 4 + 8 + 8, "diagnostics"); i < n; ++i) {
    Diagnostic d;
    const std::uint8_t severity = r.u8("diagnostic");
    if (severity > static_cast<std::uint8_t>(Severity::Note)) r.fail("diagnostic", "severity");
    d.severity = static_cast<Severity>(severity);
    d.file = r.str("diagnostic");
    d.line = r.u32("diagnostic");
    d.check = r.str("diagnostic");
    d.message = r.str("diagnostic");
    impl.diagnostics.push_back(std::move(d));
  }
  impl.version = r.u64("version");
  for (std::uint64_t i = 0, n = r.count(12, "subject versions"); i < n; ++i) {
    const TermId subject = check.id(r.u32("subject versions"), "subject versions");
    impl.subject_versions[subject] = r.u64("subject versions");
  }
  if (!r.at_end()) r.fail("image", "bytes after the end");
  return out;
}

// ---- the cache folder

namespace {

std::string errno_text() {
  return std::strerror(errno);
}

// An image mapped read-only (decoded straight from the page cache: no buffer to clear and fill
// first). Images are replaced by rename, never cut in place, so the mapping stays whole.
class MappedFile {
 public:
  static std::optional<MappedFile> map(int fd, std::size_t size) {
    if (size == 0) return MappedFile(nullptr, 0);
    void* data = ::mmap(nullptr, size, PROT_READ, MAP_PRIVATE, fd, 0);
    if (data == MAP_FAILED) return std::nullopt;
    return MappedFile(data, size);
  }
  MappedFile(MappedFile&& other) noexcept
      : data_(std::exchange(other.data_, nullptr)), size_(std::exchange(other.size_, 0)) {}
  MappedFile& operator=(MappedFile&& other) noexcept {
    std::swap(data_, other.data_);
    std::swap(size_, other.size_);
    return *this;
  }
  MappedFile(const MappedFile&) = delete;
  MappedFile& operator=(const MappedFile&) = delete;
  ~MappedFile() {
    if (data_) ::munmap(data_, size_);
  }
  [[nodiscard]] std::string_view bytes() const { return {static_cast<const char*>(data_), size_}; }

 private:
  MappedFile(void* data, std::size_t size) : data_(data), size_(size) {}
  void* data_;
  std::size_t size_;
};

bool write_all(int fd, std::string_view bytes) {
  while (!bytes.empty()) {
    const ssize_t n = ::write(fd, bytes.data(), bytes.size());
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    bytes.remove_prefix(static_cast<std::size_t>(n));
  }
  return true;
}

// Every file operation below is relative to the descriptor of kb/, opened once and checked once
// (this user's, mode 0700, not a link): whoever renames folders above it afterwards cannot send
// a read, a write or a removal anywhere else.

// A regular file of this user in the folder, not a link, mapped whole if its size is in
// [min, max].
std::optional<MappedFile> map_private_file(int dir, const std::string& name, std::uint64_t min,
                                           std::uint64_t max, std::string* why) {
  const int fd = ::openat(dir, name.c_str(), O_RDONLY | O_CLOEXEC | O_NOFOLLOW | O_NONBLOCK);
  if (fd < 0) {
    *why = errno == ENOENT ? "none" : errno_text();
    return std::nullopt;
  }
  struct stat st {};
  std::optional<MappedFile> out;
  if (::fstat(fd, &st) != 0) {
    *why = errno_text();
  } else if (!S_ISREG(st.st_mode) || st.st_uid != ::geteuid()) {
    *why = "not a regular file of this user";
  } else if (static_cast<std::uint64_t>(st.st_size) < min ||
             static_cast<std::uint64_t>(st.st_size) > max) {
    *why = "unexpected size";
  } else if (!(out = MappedFile::map(fd, static_cast<std::size_t>(st.st_size)))) {
    *why = errno_text();
  }
  ::close(fd);
  return out;
}

std::string to_hex(const unsigned char* bytes, std::size_t n) {
  static constexpr char kDigits[] = "0123456789abcdef";
  std::string out;
  for (std::size_t i = 0; i < n; ++i) {
    out.push_back(kDigits[bytes[i] >> 4]);
    out.push_back(kDigits[bytes[i] & 15]);
  }
  return out;
}

// Hex of `bytes` random bytes; empty when the kernel gives none.
std::string random_hex(std::size_t bytes) {
  std::string raw(bytes, '\0');
  if (::getrandom(raw.data(), raw.size(), 0) != static_cast<ssize_t>(raw.size())) return {};
  return to_hex(reinterpret_cast<const unsigned char*>(raw.data()), raw.size());
}

// Writes `bytes` to a new temporary file in the folder; its name, or empty (and *why).
std::string write_temporary(int dir, std::string_view bytes, std::string* why,
                            bool durable = false) {
  const std::string suffix = random_hex(8);
  if (suffix.empty()) {
    *why = "no random bytes: " + errno_text();
    return {};
  }
  const std::string name = "tmp." + suffix;
  const int fd =
      ::openat(dir, name.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC | O_NOFOLLOW, 0600);
  if (fd < 0) {
    *why = errno_text();
    return {};
  }
  const bool ok = write_all(fd, bytes) && (!durable || ::fsync(fd) == 0);
  if (!ok) *why = errno_text();
  if (::close(fd) != 0 && ok) *why = errno_text();
  if (!ok) {
    ::unlinkat(dir, name.c_str(), 0);
    return {};
  }
  return name;
}

// The cache's secret: read, or made once (linkat() publishes it only if no other process did).
std::optional<std::string> cache_secret(int dir, std::string* why) {
  const std::string name = "secret";
  std::string problem;
  if (auto s =
          map_private_file(dir, name, Digester::kSecretBytes, Digester::kSecretBytes, &problem))
    return std::string(s->bytes());
  // A secret of the wrong size (cut short by a crash) is replaced: the images digested with it
  // then fail their digest and are made again.
  const bool replace = problem == "unexpected size";
  if (problem != "none" && !replace) {
    *why = "secret: " + problem;
    return std::nullopt;
  }
  std::string secret(Digester::kSecretBytes, '\0');
  if (::getrandom(secret.data(), secret.size(), 0) != static_cast<ssize_t>(secret.size())) {
    *why = "no random bytes: " + errno_text();
    return std::nullopt;
  }
  const std::string tmp = write_temporary(dir, secret, why, /*durable=*/true);
  if (tmp.empty()) return std::nullopt;
  if (replace) {
    if (::renameat(dir, tmp.c_str(), dir, name.c_str()) == 0) return secret;
    *why = "secret: " + errno_text();
    ::unlinkat(dir, tmp.c_str(), 0);
    return std::nullopt;
  }
  const bool linked = ::linkat(dir, tmp.c_str(), dir, name.c_str(), 0) == 0;
  const int link_errno = errno;
  ::unlinkat(dir, tmp.c_str(), 0);
  if (linked) return secret;
  if (link_errno != EEXIST) {
    *why = "secret: " + std::string(std::strerror(link_errno));
    return std::nullopt;
  }
  if (auto s =
          map_private_file(dir, name, Digester::kSecretBytes, Digester::kSecretBytes, &problem))
    return std::string(s->bytes());
  *why = "secret: " + problem;
  return std::nullopt;
}

// High half first, each big-endian: the digest as one 128-bit number.
std::string hex(const Digest128& d) {
  unsigned char bytes[16];
  for (int i = 0; i < 8; ++i) {
    bytes[i] = static_cast<unsigned char>(d.high >> (56 - 8 * i));
    bytes[8 + i] = static_cast<unsigned char>(d.low >> (56 - 8 * i));
  }
  return to_hex(bytes, sizeof bytes);
}

}  // namespace

ImageCache::ImageCache(ImageCache&& other) noexcept
    : folder_(std::move(other.folder_)),
      dir_(std::exchange(other.dir_, -1)),
      digester_(std::move(other.digester_)) {}

ImageCache& ImageCache::operator=(ImageCache&& other) noexcept {
  std::swap(folder_, other.folder_);
  std::swap(dir_, other.dir_);
  std::swap(digester_, other.digester_);
  return *this;
}

ImageCache::~ImageCache() {
  if (dir_ >= 0) ::close(dir_);
}

std::optional<ImageCache> ImageCache::open(const fs::path& folder, std::string* status) {
  const fs::path kb = folder / "kb";
  std::error_code ec;
  fs::create_directories(folder, ec);
  if (::mkdir(kb.c_str(), 0700) != 0 && errno != EEXIST) {
    *status = "not used: cannot make " + kb.string() + ": " + errno_text();
    return std::nullopt;
  }
  const int dir = ::open(kb.c_str(), O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
  if (dir < 0) {
    *status = "not used: " + kb.string() + ": " + errno_text();
    return std::nullopt;
  }
  // Images are trusted as far as the folder is: it must be this user's alone.
  struct stat st {};
  if (::fstat(dir, &st) != 0 || st.st_uid != ::geteuid() || (st.st_mode & 077) != 0) {
    ::close(dir);
    *status = "not used: " + kb.string() + " is not a folder of this user's alone (mode 0700)";
    return std::nullopt;
  }
  std::string why;
  auto secret = cache_secret(dir, &why);
  if (!secret) {
    ::close(dir);
    *status = "not used: " + kb.string() + ": " + why;
    return std::nullopt;
  }
  return ImageCache(kb, dir, Digester(std::move(*secret)));
}

std::string ImageCache::file_for(const std::string& key) const {
  // Named by the build too: builds that share a cache (the CLI, the Python module) keep one
  // image each instead of replacing each other's.
  Writer w;
  w.u64(build_fingerprint());
  w.str(key);
  return hex(digester_.of(w.take())) + ".kbi";
}

std::unique_ptr<Impl> ImageCache::load(const std::string& key, std::string* status) const {
  const std::string file = file_for(key);
  std::string why;
  const auto mapped = map_private_file(dir_, file, kHeaderBytes, kMaxImageBytes, &why);
  if (!mapped) {
    *status = why == "none" ? "" : "unreadable (" + why + ")";
    return nullptr;
  }
  const std::string_view bytes = mapped->bytes();
  Reader header(bytes.substr(0, kHeaderBytes));
  const std::string_view payload = bytes.substr(kHeaderBytes);
  const bool magic = bytes.substr(0, kMagic.size()) == kMagic;
  for (std::size_t i = 0; i < kMagic.size(); ++i) (void)header.u8("magic");
  const std::uint32_t format = header.u32("format");
  (void)header.u32("reserved");
  const std::uint64_t layout = header.u64("layout");
  const std::uint64_t size = header.u64("size");
  Digest128 digest;
  digest.low = header.u64("digest");
  digest.high = header.u64("digest");
  if (!magic || format != kFormat || layout != build_fingerprint()) {
    *status = "made by another build";
    return nullptr;
  }
  if (size != payload.size() || !(digester_.of(payload) == digest)) {
    *status = "damaged (its digest differs)";
    return nullptr;
  }
  try {
    DecodedImage image = decode_image(payload);
    if (image.key != key) {
      *status = "made for another load";
      return nullptr;
    }
    if (!LoadInputs::same_answers(image.questions, digester_)) {
      *status = "stale: what it was made from changed";
      return nullptr;
    }
    *status = "loaded from " + (folder_ / file).string();
    return std::move(image.impl);
  } catch (const KnowledgeError& e) {
    *status = std::string("damaged (") + e.what() + ")";
    return nullptr;
  } catch (const std::bad_alloc&) {
    *status = "not used: out of memory while reading it";
    return nullptr;
  }
}

void ImageCache::store(const std::string& key, const Impl& impl,
                       const std::vector<LoadInputs::Question>& questions,
                       std::string* status) const {
  // After why the image was not taken (if there was one): what became of the new one.
  if (!status->empty()) *status += "; ";
  try {
    write_image(key, impl, questions, status);
  } catch (const std::exception& e) {
    *status += std::string("not written: ") + e.what();
  }
}

void ImageCache::write_image(const std::string& key, const Impl& impl,
                             const std::vector<LoadInputs::Question>& questions,
                             std::string* status) const {
  if (has_errors(impl.diagnostics)) {
    *status += "not written: the load had errors";
    return;
  }
  const std::string payload = encode_image(impl, questions, key);
  if (payload.empty() || payload.size() + kHeaderBytes > kMaxImageBytes) {
    *status += payload.empty() ? "not written: the indexes are not laid out afresh"
                               : "not written: larger than an image may be";
    return;
  }
  Writer w;
  w.raw(kMagic.data(), kMagic.size());
  w.u32(kFormat);
  w.u32(0);
  w.u64(build_fingerprint());
  w.u64(payload.size());
  const Digest128 digest = digester_.of(payload);
  w.u64(digest.low);
  w.u64(digest.high);
  w.raw(payload.data(), payload.size());
  std::string why;
  const std::string tmp = write_temporary(dir_, w.take(), &why);
  if (tmp.empty()) {
    *status += "not written: " + why;
    return;
  }
  const std::string file = file_for(key);
  // No fsync: an image cut short by a crash fails its digest and is made again.
  if (::renameat(dir_, tmp.c_str(), dir_, file.c_str()) != 0) {
    *status += "not written: " + errno_text();
    ::unlinkat(dir_, tmp.c_str(), 0);
    return;
  }
  *status += "written to " + (folder_ / file).string();
  trim(file);
}

// Keeps the newest images (file times are coarse: `keep`, the one just written, always stays).
void ImageCache::trim(const std::string& keep) const {
  struct Entry {
    std::int64_t time_ns;
    std::uint64_t bytes;
    std::string name;
  };
  const int listing = ::dup(dir_);
  DIR* d = listing >= 0 ? ::fdopendir(listing) : nullptr;
  if (!d) {
    if (listing >= 0) ::close(listing);
    return;
  }
  ::rewinddir(d);
  std::vector<Entry> images;
  std::uint64_t total = 0;
  struct timespec now {};
  ::clock_gettime(CLOCK_REALTIME, &now);
  const std::int64_t now_ns = std::int64_t{now.tv_sec} * 1000000000 + now.tv_nsec;
  while (const dirent* e = ::readdir(d)) {
    const std::string name = e->d_name;
    struct stat st {};
    if (::fstatat(dir_, name.c_str(), &st, AT_SYMLINK_NOFOLLOW) != 0 || !S_ISREG(st.st_mode))
      continue;
    const std::int64_t time_ns = std::int64_t{st.st_mtim.tv_sec} * 1000000000 + st.st_mtim.tv_nsec;
    if (name.rfind("tmp.", 0) == 0) {
      // a temporary file left by a process that died while writing
      if (now_ns - time_ns > std::int64_t{600} * 1000000000) ::unlinkat(dir_, name.c_str(), 0);
    } else if (name == keep) {
      total += static_cast<std::uint64_t>(st.st_size);
    } else if (name.size() > 4 && name.compare(name.size() - 4, 4, ".kbi") == 0) {
      images.push_back({time_ns, static_cast<std::uint64_t>(st.st_size), name});
    }
  }
  ::closedir(d);
  std::sort(images.begin(), images.end(),
            [](const Entry& a, const Entry& b) { return a.time_ns > b.time_ns; });  // newest first
  for (std::size_t i = 0; i < images.size(); ++i) {
    total += images[i].bytes;
    if (i + 1 >= kMaxImages || total > kMaxTotalBytes) ::unlinkat(dir_, images[i].name.c_str(), 0);
  }
}

}  // namespace detail
}  // namespace airet::knowledge
