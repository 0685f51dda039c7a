#pragma once
// Helpers shared by the knowledge tests: fixture paths, temporary folders, IRIs.
#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <string>

#include "airet/knowledge/knowledge.hpp"

namespace airet::knowledge::testing {

inline std::filesystem::path data(const std::string& name) {
  return std::filesystem::path(AIRET_SOURCE_DIR) / "tests/knowledge/data" / name;
}

inline std::string airet_iri(const std::string& local) {
  return std::string(vocab::airet) + local;
}
inline std::string lab_iri(const std::string& local) {
  return std::string(vocab::lab) + local;
}

// A fresh folder removed at the end of the test.
class TempDir {
 public:
  TempDir() {
    static std::atomic<int> counter{0};
    path_ = std::filesystem::temp_directory_path() /
            ("airet-kb-test-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  [[nodiscard]] const std::filesystem::path& path() const { return path_; }
  std::filesystem::path write(const std::string& name, const std::string& text) const {
    const auto p = path_ / name;
    std::ofstream(p, std::ios::binary) << text;
    return p;
  }

 private:
  std::filesystem::path path_;
};

inline const char* kPrefixes =
    "@prefix rdf: <http://www.w3.org/1999/02/22-rdf-syntax-ns#> .\n"
    "@prefix rdfs: <http://www.w3.org/2000/01/rdf-schema#> .\n"
    "@prefix owl: <http://www.w3.org/2002/07/owl#> .\n"
    "@prefix xsd: <http://www.w3.org/2001/XMLSchema#> .\n"
    "@prefix airet: <http://purl.org/airet/ontology#> .\n"
    "@prefix lab: <http://purl.org/airet/airlab#> .\n";

// The two fixture files (TBox + ABox).
inline KnowledgeBase load_mini() {
  return KnowledgeBase::load({data("mini-tbox.ttl"), data("mini-abox.ttl")});
}

}  // namespace airet::knowledge::testing
