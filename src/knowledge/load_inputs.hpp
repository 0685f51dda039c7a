#pragma once
// Every question a load asks of the file system (what a path is, what a folder holds, what a
// file says), asked through one object so that it can be recorded. A store's image (image.hpp)
// is valid exactly when every recorded question gets the same answer again: the loader is
// deterministic in those answers, so equal answers mean an equal store.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace airet::knowledge::detail {

// 128-bit digest of bytes; what the image cache keys and checks with.
struct Digest128 {
  std::uint64_t low = 0, high = 0;
  friend bool operator==(const Digest128&, const Digest128&) = default;
};

// XXH3-128 keyed with a secret (the image cache's own, random: nobody who lacks it can make two
// files collide on purpose).
class Digester {
 public:
  explicit Digester(std::string secret);
  [[nodiscard]] Digest128 of(std::string_view bytes) const;
  static constexpr std::size_t kSecretBytes = 192;  // XXH3 needs >= 136

 private:
  std::string secret_;
};

// Which files a folder contributes to a load, and in which order (docs/knowledge.md, "Folders").
bool is_loadable(const std::filesystem::path& path);
bool must_be_xml(const std::filesystem::path& path);  // .rdf, .xml
bool is_owl(const std::filesystem::path& path);

enum class PathKind : std::uint8_t { Missing, Directory, Regular, Other };

struct FileText {
  enum class Status : std::uint8_t { Ok, TooLarge, Unreadable };
  Status status = Status::Unreadable;
  std::string text;
};

class LoadInputs {
 public:
  // Records every answer (digested) when `recorder` is not null; it must outlive this object.
  explicit LoadInputs(const Digester* recorder = nullptr) : recorder_(recorder) {}

  PathKind kind(const std::filesystem::path& path);
  // The loadable regular files of a folder, Turtle and N-Triples first (the canonical saves),
  // then RDF/XML, each in name order: when a folder holds one ontology in both (x.ttl and its
  // Protégé x.rdf), the Turtle is the one kept.
  std::vector<std::filesystem::path> loadable_files(const std::filesystem::path& folder);
  // fs::weakly_canonical, or the path unchanged when that fails.
  std::string canonical(const std::filesystem::path& path);
  FileText read(const std::filesystem::path& path, std::size_t max_bytes);

  enum class Ask : std::uint8_t { Kind, Folder, Canonical, Read };
  struct Question {
    Ask ask = Ask::Kind;
    std::string path;
    std::uint64_t limit = 0;  // Read: max_bytes
    Digest128 answer;
  };
  [[nodiscard]] const std::vector<Question>& questions() const { return questions_; }
  // True when every question gets the answer it got when it was recorded.
  static bool same_answers(const std::vector<Question>& questions, const Digester& digester);

 private:
  void record(Ask ask, const std::filesystem::path& path, std::uint64_t limit,
              std::string_view answer);
  const Digester* recorder_;
  bool digest_only_ = false;  // read(): digest what a file holds, keep no text (replays)
  std::unique_ptr<char[]> replay_buffer_;
  std::size_t replay_buffer_size_ = 0;
  std::vector<Question> questions_;
};

}  // namespace airet::knowledge::detail
