// Run-time updates (add / set / remove / clear), change notification and the journal.
//
// Persistence is an append-only journal: one text line per update,
//   "<crc32 as 8 hex digits> <op> <subject> <predicate> [<object>]\n"
// with terms in N-Triples syntax and op A (add), D (remove), S (set), C (clear). The line is
// written with one write() and fsync'd before the update is applied and acknowledged. On open, a
// last line without its newline or with a bad checksum is a torn write from a crash: it is
// ignored and cut off. A bad line before the last one is corruption and an error.
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>

#include "impl.hpp"

namespace airet::knowledge {

namespace fs = std::filesystem;
using detail::Impl;

namespace {

constexpr std::string_view kJournalHeader = "airet-journal 1\n";

std::string hex32(std::uint32_t v) {
  static const char* digits = "0123456789abcdef";
  std::string s(8, '0');
  for (int i = 7; i >= 0; --i) {
    s[static_cast<std::size_t>(i)] = digits[v & 0xF];
    v >>= 4;
  }
  return s;
}

void fsync_directory(const fs::path& file) {
  const fs::path dir = file.has_parent_path() ? file.parent_path() : fs::path(".");
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY);
  if (fd >= 0) {
    (void)::fsync(fd);
    ::close(fd);
  }
}

[[noreturn]] void io_error(const fs::path& path, const std::string& what) {
  throw KnowledgeError(path.string() + ": " + what + ": " + std::strerror(errno));
}

void write_all(int fd, std::string_view data, const fs::path& path) {
  while (!data.empty()) {
    const ssize_t n = ::write(fd, data.data(), data.size());
    if (n < 0) {
      if (errno == EINTR) continue;
      io_error(path, "cannot write");
    }
    data.remove_prefix(static_cast<std::size_t>(n));
  }
}

// Parses one N-Triples term at the front of `s`; kNoTerm when malformed.
TermId parse_term(Impl& impl, std::string_view& s) {
  while (!s.empty() && s.front() == ' ') s.remove_prefix(1);
  if (s.empty()) return kNoTerm;
  if (s.front() == '<') {
    const auto end = s.find('>');
    if (end == std::string_view::npos) return kNoTerm;
    std::string iri;
    const auto raw = s.substr(1, end - 1);
    for (std::size_t i = 0; i < raw.size(); ++i) {
      if (raw[i] == '\\' && i + 5 < raw.size() && raw[i + 1] == 'u') {
        iri +=
            static_cast<char>(std::strtol(std::string(raw.substr(i + 2, 4)).c_str(), nullptr, 16));
        i += 5;
      } else {
        iri += raw[i];
      }
    }
    const TermId id = impl.intern_iri(iri);
    s.remove_prefix(end + 1);
    return id;
  }
  if (s.rfind("_:", 0) == 0) {
    const auto end = s.find(' ');
    const auto label = s.substr(2, end == std::string_view::npos ? s.size() - 2 : end - 2);
    const TermId id = impl.intern_blank(label);
    s.remove_prefix(end == std::string_view::npos ? s.size() : end);
    return id;
  }
  if (s.front() != '"') return kNoTerm;
  std::string lexical;
  std::size_t i = 1;
  for (; i < s.size() && s[i] != '"'; ++i) {
    if (s[i] != '\\') {
      lexical += s[i];
      continue;
    }
    if (++i >= s.size()) return kNoTerm;
    switch (s[i]) {
      case 'n':
        lexical += '\n';
        break;
      case 'r':
        lexical += '\r';
        break;
      case 't':
        lexical += '\t';
        break;
      default:
        lexical += s[i];
    }
  }
  if (i >= s.size()) return kNoTerm;
  s.remove_prefix(i + 1);
  TermId datatype = kNoTerm;
  std::string language;
  if (s.rfind("^^<", 0) == 0) {
    s.remove_prefix(2);
    datatype = parse_term(impl, s);
    if (datatype == kNoTerm) return kNoTerm;
  } else if (!s.empty() && s.front() == '@') {
    const auto end = s.find(' ');
    language = std::string(s.substr(1, end == std::string_view::npos ? s.size() - 1 : end - 1));
    s.remove_prefix(end == std::string_view::npos ? s.size() : end);
  }
  return impl.intern_literal(lexical, datatype, language);
}

void remove_asserted(Impl& impl, const Triple& t) {
  impl.erase(t);  // its location entry goes with the fact
}

std::vector<Triple> asserted_values(const Impl& impl, TermId s, TermId p) {
  std::vector<Triple> out;
  if (const auto objs = impl.objects(s, p))
    for (TermId o : *objs)
      if (impl.flags({s, p, o}) & detail::kAsserted) out.push_back({s, p, o});
  return out;
}

// Applies one operation to the asserted graph; returns the asserted changes it made.
std::vector<std::pair<ChangeKind, Triple>> apply_asserted(Impl& impl, char op, const Triple& t) {
  std::vector<std::pair<ChangeKind, Triple>> done;
  auto add = [&](const Triple& x) {
    if (impl.assert_triple(x, {})) done.emplace_back(ChangeKind::Added, x);
  };
  auto drop = [&](const Triple& x) {
    if (impl.flags(x) & detail::kAsserted) {
      remove_asserted(impl, x);
      done.emplace_back(ChangeKind::Removed, x);
    }
  };
  switch (op) {
    case 'A':
      add(t);
      break;
    case 'D':
      drop(t);
      break;
    case 'S':
      for (const auto& x : asserted_values(impl, t.subject, t.predicate))
        if (x.object != t.object) drop(x);
      add(t);
      break;
    case 'C':
      for (const auto& x : asserted_values(impl, t.subject, t.predicate)) drop(x);
      break;
    default:
      break;
  }
  return done;
}

}  // namespace

// One update through the public API: journal, apply, entail, notify.
static std::size_t update(Impl& impl, char op, const Triple& t) {
  if (impl.term(t.subject).kind == TermKind::Literal)
    throw KnowledgeError("cannot update: the subject " + impl.display(t.subject) + " is a literal");
  if (impl.term(t.predicate).kind != TermKind::Iri)
    throw KnowledgeError("cannot update: the property " + impl.display(t.predicate) +
                         " is not an IRI");
  // Nothing to do: nothing journalled, version unchanged.
  const bool asserted = impl.flags(t) & detail::kAsserted;
  const auto existing = asserted_values(impl, t.subject, t.predicate);
  if ((op == 'A' && asserted) || (op == 'D' && !asserted) || (op == 'C' && existing.empty()) ||
      (op == 'S' && asserted && existing.size() == 1))
    return 0;
  if (impl.journal_fd >= 0) {
    std::string payload(1, op);
    payload += " " + detail::ntriples_term(impl, t.subject) + " " +
               detail::ntriples_term(impl, t.predicate);
    if (op != 'C') payload += " " + detail::ntriples_term(impl, t.object);
    const std::string line = hex32(detail::crc32(payload)) + " " + payload + "\n";
    write_all(impl.journal_fd, line, *impl.journal);
    if (::fsync(impl.journal_fd) != 0) io_error(*impl.journal, "cannot fsync");
  }
  const bool was_in_graph = impl.flags(t) != 0;
  auto done = apply_asserted(impl, op, t);
  if (done.empty()) return 0;
  std::unordered_set<TermId> changed;
  const bool schema = std::any_of(done.begin(), done.end(),
                                  [&](const auto& c) { return impl.affects_schema(c.second); });
  if (schema) {
    changed = impl.materialise_all();
  } else {
    // Removals: delete and re-derive locally; additions: only the new triple's consequences.
    std::vector<Triple> removed;
    for (const auto& c : done)
      if (c.first == ChangeKind::Removed) removed.push_back(c.second);
    if (!removed.empty()) impl.retract(removed, &changed);
    if (!was_in_graph && (op == 'A' || op == 'S')) impl.materialise_from({t}, &changed);
  }
  for (const auto& c : done) changed.insert(c.second.subject);
  ++impl.version;
  for (TermId s : changed) {
    impl.subject_versions[s] = impl.version;
    impl.touch(s);
  }
  // Notify: subscribers may read the knowledge base, so iterate over a copy.
  const auto subscribers = impl.subscribers;
  for (TermId s : changed) {
    Change change{s, impl.version, {}};
    for (const auto& c : done)
      if (c.second.subject == s) change.asserted.push_back(c);
    for (const auto& sub : subscribers)
      if (sub.subject == kNoTerm || sub.subject == s) sub.callback(change);
  }
  return done.size();
}

static TermId value_term(Impl& impl, TermId property, const Value& value) {
  if (value.kind() == Value::Kind::Resource) {
    if (value.term() == kNoTerm || value.term() >= impl.terms.size())
      throw KnowledgeError("cannot update " + impl.display(property) + ": no such term");
    return value.term();
  }
  double number = 0;
  bool has_number = false;
  const std::string bad =
      detail::check_lexical(value.lexical(), value.datatype_iri(), &number, &has_number);
  if (!bad.empty())
    throw KnowledgeError("invalid value for " + impl.display(property) + ": " + bad);
  return impl.intern_literal(value.lexical(), impl.intern_iri(value.datatype_iri()), "");
}

void KnowledgeBase::add(TermId subject, TermId property, const Value& value) {
  update(*impl_, 'A', {subject, property, value_term(*impl_, property, value)});
}
void KnowledgeBase::set(TermId subject, TermId property, const Value& value) {
  update(*impl_, 'S', {subject, property, value_term(*impl_, property, value)});
}
bool KnowledgeBase::remove(TermId subject, TermId property, const Value& value) {
  return update(*impl_, 'D', {subject, property, value_term(*impl_, property, value)}) > 0;
}
std::size_t KnowledgeBase::clear(TermId subject, TermId property) {
  return update(*impl_, 'C', {subject, property, kNoTerm});
}

std::uint64_t KnowledgeBase::version() const {
  return impl_->version;
}
std::uint64_t KnowledgeBase::version_of(TermId subject) const {
  auto it = impl_->subject_versions.find(subject);
  return it == impl_->subject_versions.end() ? 0 : it->second;
}

Subscription KnowledgeBase::subscribe(TermId subject, ChangeCallback callback) {
  const std::uint64_t id = impl_->next_subscriber++;
  impl_->subscribers.push_back({id, subject, std::move(callback)});
  Subscription sub;
  std::weak_ptr<int> alive = impl_->alive;
  Impl* impl = impl_.get();
  sub.cancel_ = [alive, impl, id] {
    if (alive.expired()) return;
    auto& subs = impl->subscribers;
    subs.erase(std::remove_if(subs.begin(), subs.end(),
                              [id](const detail::Subscriber& s) { return s.id == id; }),
               subs.end());
  };
  return sub;
}
Subscription KnowledgeBase::subscribe_all(ChangeCallback callback) {
  return subscribe(kNoTerm, std::move(callback));
}

// ---- journal ----------------------------------------------------------------------------------

namespace {

struct JournalRead {
  bool exists = false;       // the file held at least the header
  std::size_t records = 0;   // records applied
  std::size_t good_end = 0;  // bytes up to the end of the last good record
  bool torn = false;         // a torn last record follows good_end
};

// Reads the journal at `path` and applies its records; never writes to the file (readers only
// read: a torn tail is reported by the caller, and cut only by a writer).
JournalRead read_journal(Impl& impl, const fs::path& path) {
  JournalRead out;
  std::string text;
  {
    std::ifstream in(path, std::ios::binary);
    if (in) text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  if (text.empty()) return out;
  out.exists = true;
  if (text.rfind(kJournalHeader, 0) != 0)
    throw KnowledgeError(path.string() + ":1: not an airet journal (expected \"" +
                         std::string(kJournalHeader.substr(0, kJournalHeader.size() - 1)) + "\")");
  out.good_end = kJournalHeader.size();
  unsigned line_no = 1;
  std::vector<std::pair<char, Triple>> ops;
  while (out.good_end < text.size()) {
    ++line_no;
    const auto nl = text.find('\n', out.good_end);
    const bool last = nl == std::string::npos || nl + 1 >= text.size();
    if (nl == std::string::npos) {
      out.torn = true;  // the crash came before the newline: never acknowledged
      break;
    }
    std::string_view line(text.data() + out.good_end, nl - out.good_end);
    bool ok = line.size() > 11 && line[8] == ' ';
    char op = 0;
    Triple t;
    if (ok) {
      const std::string_view payload = line.substr(9);
      ok = hex32(detail::crc32(payload)) == line.substr(0, 8);
      if (ok) {
        op = payload[0];
        std::string_view rest = payload.substr(1);
        t.subject = parse_term(impl, rest);
        t.predicate = parse_term(impl, rest);
        if (op != 'C') t.object = parse_term(impl, rest);
        ok = (op == 'A' || op == 'D' || op == 'S' || op == 'C') && t.subject != kNoTerm &&
             t.predicate != kNoTerm && (op == 'C' || t.object != kNoTerm);
      }
    }
    if (!ok) {
      if (last) {
        out.torn = true;
        break;
      }
      throw KnowledgeError(path.string() + ":" + std::to_string(line_no) +
                           ": corrupt journal record (bad checksum or syntax) before the last "
                           "record; the journal cannot be trusted");
    }
    ops.emplace_back(op, t);
    out.good_end = nl + 1;
  }
  for (const auto& [op, t] : ops) {
    for (const auto& c : apply_asserted(impl, op, t))
      impl.subject_versions[c.second.subject] = impl.version + 1;
    ++impl.version;
    ++out.records;
  }
  if (!ops.empty()) {
    (void)impl.materialise_all();
    impl.forget_origin();
  }
  return out;
}

}  // namespace

void KnowledgeBase::open_journal(const fs::path& path) {
  Impl& impl = *impl_;
  if (impl.journal_fd >= 0) {
    ::close(impl.journal_fd);
    impl.journal_fd = -1;
  }
  const JournalRead read = read_journal(impl, path);
  if (!read.exists) {
    // New journal: write the header durably.
    const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd < 0) io_error(path, "cannot create journal");
    write_all(fd, kJournalHeader, path);
    if (::fsync(fd) != 0) io_error(path, "cannot fsync");
    ::close(fd);
    fsync_directory(path);
  }
  const int fd = ::open(path.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC);
  if (fd < 0) io_error(path, "cannot open journal");
  if (read.torn) {
    // The writer cuts the torn record so that the next append starts on a clean line.
    if (::ftruncate(fd, static_cast<off_t>(read.good_end)) != 0 || ::fsync(fd) != 0)
      io_error(path, "cannot truncate the torn last record");
    impl.diagnostics.push_back({Severity::Warning, path.string(), 0, "journal",
                                "ignored a torn last record (an update interrupted by a crash, "
                                "never acknowledged)"});
  }
  impl.journal_fd = fd;
  impl.journal = path;
}

std::size_t KnowledgeBase::replay_journal(const fs::path& path) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec) || fs::file_size(path, ec) == 0) return 0;
  Impl& impl = *impl_;
  const JournalRead read = read_journal(impl, path);
  if (read.torn)
    impl.diagnostics.push_back(
        {Severity::Warning, path.string(), 0, "journal",
         "ignored a torn last record (an update interrupted by a crash, never acknowledged); "
         "the file is left as it is (the next update through it cuts the record)"});
  return read.records;
}

std::optional<fs::path> KnowledgeBase::journal_path() const {
  return impl_->journal;
}

void KnowledgeBase::save_turtle(const fs::path& path) const {
  std::string out;
  for (const auto& [t, f] : impl_->facts) {
    if (!(f.flags() & detail::kAsserted)) continue;
    out += detail::ntriples_term(*impl_, t.subject) + " " +
           detail::ntriples_term(*impl_, t.predicate) + " " +
           detail::ntriples_term(*impl_, t.object) + " .\n";
  }
  const fs::path tmp = path.string() + ".tmp";
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) io_error(tmp, "cannot create");
  write_all(fd, out, tmp);
  if (::fsync(fd) != 0) io_error(tmp, "cannot fsync");
  ::close(fd);
  if (::rename(tmp.c_str(), path.c_str()) != 0) io_error(path, "cannot rename");
  fsync_directory(path);
}

}  // namespace airet::knowledge
