// The file-system questions of a load, answered and (for the image cache) recorded.
#include "load_inputs.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>
#include <xxhash.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <stdexcept>
#include <tuple>

namespace airet::knowledge::detail {

namespace fs = std::filesystem;

Digester::Digester(std::string secret) : secret_(std::move(secret)) {
  if (secret_.size() < XXH3_SECRET_SIZE_MIN) throw std::invalid_argument("digest secret too short");
}

Digest128 Digester::of(std::string_view bytes) const {
  const XXH128_hash_t h =
      XXH3_128bits_withSecret(bytes.data(), bytes.size(), secret_.data(), secret_.size());
  return {h.low64, h.high64};
}

namespace {
// Reads n bytes into `into`; false when the file ends (or fails) first.
bool read_fully(int fd, char* into, std::size_t n) {
  std::size_t got = 0;
  while (got < n) {
    const ssize_t r = ::read(fd, into + got, n - got);
    if (r < 0 && errno == EINTR) continue;
    if (r <= 0) return false;
    got += static_cast<std::size_t>(r);
  }
  return true;
}

std::string lower_extension(const fs::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}
}  // namespace

bool must_be_xml(const fs::path& path) {
  const std::string ext = lower_extension(path);
  return ext == ".rdf" || ext == ".xml";
}

bool is_owl(const fs::path& path) {
  return lower_extension(path) == ".owl";
}

bool is_loadable(const fs::path& path) {
  const std::string name = path.filename().string();
  if (name.empty() || name[0] == '.' || name == "catalog-v001.xml") return false;
  const std::string ext = lower_extension(path);
  return ext == ".ttl" || ext == ".nt" || ext == ".owl" || ext == ".rdf" || ext == ".xml" ||
         ext == ".turtle" || ext == ".n3";
}

PathKind LoadInputs::kind(const fs::path& path) {
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  const PathKind out = fs::is_directory(st)      ? PathKind::Directory
                       : fs::is_regular_file(st) ? PathKind::Regular
                       : fs::exists(st)          ? PathKind::Other
                                                 : PathKind::Missing;
  if (recorder_) {
    const char answer = static_cast<char>(out);
    record(Ask::Kind, path, 0, std::string_view(&answer, 1));
  }
  return out;
}

std::vector<fs::path> LoadInputs::loadable_files(const fs::path& folder) {
  struct Entry {
    int rank;
    std::string name;
    fs::path path;
  };
  std::vector<Entry> entries;
  std::error_code ec;  // (a folder that cannot be read, or not to the end, holds what was read)
  for (fs::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
    std::error_code entry_ec;
    if (!it->is_regular_file(entry_ec) || !is_loadable(it->path())) continue;
    const int rank = must_be_xml(it->path()) || is_owl(it->path()) ? 1 : 0;
    entries.push_back({rank, it->path().filename().string(), it->path()});
  }
  // (one folder: the order of the names is the order of the paths)
  std::sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b) {
    return std::tie(a.rank, a.name) < std::tie(b.rank, b.name);
  });
  std::vector<fs::path> inside;
  inside.reserve(entries.size());
  for (auto& e : entries) inside.push_back(std::move(e.path));
  if (recorder_) {
    std::string answer;
    for (const auto& f : inside) answer.append(f.filename().string()).push_back('\0');
    record(Ask::Folder, folder, 0, answer);
  }
  return inside;
}

std::string LoadInputs::canonical(const fs::path& path) {
  std::error_code ec;
  fs::path c = fs::weakly_canonical(path, ec);
  std::string out = ec ? path.string() : c.string();
  if (recorder_) record(Ask::Canonical, path, 0, out);
  return out;
}

FileText LoadInputs::read(const fs::path& path, std::size_t max_bytes) {
  FileText out;
  Digest128 digest;
  // Only regular files are opened (a device named by an import, /dev/watchdog say, must never
  // be), and with O_NONBLOCK: a FIFO swapped in after the check must not make the load wait.
  // A file too large is said so before it is opened.
  struct stat st {};
  const bool regular = ::stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode);
  const bool too_large = regular && static_cast<std::uint64_t>(st.st_size) > max_bytes;
  const int fd = regular && !too_large
                     ? ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK | O_NOCTTY)
                     : -1;
  if (too_large) {
    out.status = FileText::Status::TooLarge;
  } else if (fd >= 0 && ::fstat(fd, &st) == 0 && S_ISREG(st.st_mode)) {
    const auto size = static_cast<std::uint64_t>(st.st_size);
    if (size > max_bytes) {
      out.status = FileText::Status::TooLarge;
    } else if (digest_only_) {
      // Read, not mapped: a file cut short while it is digested (an editor saving in place)
      // must not kill a long-running node with SIGBUS. One buffer, not cleared first.
      const auto n = static_cast<std::size_t>(size);
      if (replay_buffer_size_ < n) {
        replay_buffer_ = std::make_unique_for_overwrite<char[]>(n);
        replay_buffer_size_ = n;
      }
      if (read_fully(fd, replay_buffer_.get(), n)) {
        out.status = FileText::Status::Ok;
        digest = recorder_->of(std::string_view(replay_buffer_.get(), n));
      }
    } else {
      out.text.resize(static_cast<std::size_t>(size));
      if (read_fully(fd, out.text.data(), out.text.size()))
        out.status = FileText::Status::Ok;
      else
        out.text.clear();
    }
  }
  if (fd >= 0) ::close(fd);
  if (recorder_) {
    // The status is in the digested answer: an empty file and an unreadable one differ.
    Question q{
        Ask::Read, path.string(), max_bytes,
        digest_only_ && out.status == FileText::Status::Ok ? digest : recorder_->of(out.text)};
    q.answer.low ^= static_cast<std::uint64_t>(out.status);
    questions_.push_back(std::move(q));
  }
  return out;
}

void LoadInputs::record(Ask ask, const fs::path& path, std::uint64_t limit,
                        std::string_view answer) {
  questions_.push_back({ask, path.string(), limit, recorder_->of(answer)});
}

bool LoadInputs::same_answers(const std::vector<Question>& questions, const Digester& digester) {
  LoadInputs again(&digester);
  again.digest_only_ = true;
  for (const Question& q : questions) {
    switch (q.ask) {
      case Ask::Kind:
        (void)again.kind(q.path);
        break;
      case Ask::Folder:
        (void)again.loadable_files(q.path);
        break;
      case Ask::Canonical:
        (void)again.canonical(q.path);
        break;
      case Ask::Read:
        (void)again.read(q.path, static_cast<std::size_t>(q.limit));
        break;
      default:
        return false;
    }
    if (!(again.questions_.back().answer == q.answer)) return false;
  }
  return true;
}

}  // namespace airet::knowledge::detail
