#pragma once
// Store images: a loaded knowledge base written as its tables are in memory, with the questions
// its load asked of the file system (load_inputs.hpp), so that the next load of the same store
// reads the tables back instead of parsing and entailing again (docs/knowledge.md, "Image
// cache"). Internal.
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "airet/knowledge/knowledge_base.hpp"
#include "impl.hpp"
#include "load_inputs.hpp"

namespace airet::knowledge::detail {

// What names a load: the paths as given, the options that change what it reads, and the
// working folder (relative paths and the base IRI of every file depend on it).
std::string image_key(const std::vector<std::filesystem::path>& paths, const LoadOptions& options);

// The payload of an image (pure functions; tests and the fuzz target call them directly).
// encode_image() needs a knowledge base as a load leaves it (indexes laid out afresh); it
// returns an empty string otherwise.
std::string encode_image(const Impl& impl, const std::vector<LoadInputs::Question>& questions,
                         std::string_view key);
struct DecodedImage {
  std::unique_ptr<Impl> impl;
  std::vector<LoadInputs::Question> questions;
  std::string key;
};
// Throws KnowledgeError naming the first inconsistency it finds: every count, offset and term id
// is checked against the bytes and tables at hand, so no byte string makes it read out of bounds
// or leaves a table a probe cannot end in (the digest, checked before, tells an image this cache
// wrote from any other).
DecodedImage decode_image(std::string_view payload);

// The image files of one cache folder (<folder>/kb, private to the user, held open): named by the
// digest of their build and key, a header with the payload's digest, written to a temporary file
// and renamed.
class ImageCache {
 public:
  // nullopt (and *status says why) when the folder cannot be made or is not private.
  static std::optional<ImageCache> open(const std::filesystem::path& folder, std::string* status);
  [[nodiscard]] const Digester& digester() const { return digester_; }
  // The state of the image for `key` when every question it records gets the same answer now;
  // else null, and *status says why (empty when there is none yet; else stale, damaged, ...).
  std::unique_ptr<Impl> load(const std::string& key, std::string* status) const;
  // Writes the image of a load without errors and appends to *status what became of it.
  void store(const std::string& key, const Impl& impl,
             const std::vector<LoadInputs::Question>& questions, std::string* status) const;

  static constexpr std::size_t kMaxImages = 64;                            // oldest removed first
  static constexpr std::uint64_t kMaxTotalBytes = std::uint64_t{1} << 30;  // 1 GiB in all
  static constexpr std::uint64_t kMaxImageBytes = std::uint64_t{512} << 20;

  ImageCache(ImageCache&& other) noexcept;
  ImageCache& operator=(ImageCache&& other) noexcept;
  ImageCache(const ImageCache&) = delete;
  ImageCache& operator=(const ImageCache&) = delete;
  ~ImageCache();

 private:
  ImageCache(std::filesystem::path folder, int dir, Digester digester)
      : folder_(std::move(folder)), dir_(dir), digester_(std::move(digester)) {}
  [[nodiscard]] std::string file_for(const std::string& key) const;
  void write_image(const std::string& key, const Impl& impl,
                   const std::vector<LoadInputs::Question>& questions, std::string* status) const;
  void trim(const std::string& keep) const;
  std::filesystem::path folder_;  // <cache>/kb, for messages
  int dir_;                       // its descriptor: every operation is relative to it
  Digester digester_;
};

}  // namespace airet::knowledge::detail
