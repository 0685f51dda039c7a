#include "airet/bt/loggers.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cstdio>

#include <nlohmann/json.hpp>

namespace airet::bt {
namespace {
int64_t toMicros(std::chrono::system_clock::time_point t) {
  return std::chrono::duration_cast<std::chrono::microseconds>(t.time_since_epoch()).count();
}
void putLE(std::vector<uint8_t>& out, uint64_t v, int bytes) {
  for (int i = 0; i < bytes; ++i) out.push_back(static_cast<uint8_t>((v >> (8 * i)) & 0xFF));
}
}  // namespace

JsonLinesLogger::JsonLinesLogger(Tree& tree, std::ostream& out) : tree_(tree) {
  observer_id_ = tree.addObserver([&out](std::chrono::system_clock::time_point t, const TreeNode& n,
                                         NodeStatus from, NodeStatus to) {
    nlohmann::json j{{"ts_us", toMicros(t)}, {"uid", n.UID()},      {"path", n.fullPath()},
                     {"name", n.name()},     {"from", toStr(from)}, {"to", toStr(to)}};
    out << j.dump() << '\n';
  });
}

JsonLinesLogger::~JsonLinesLogger() {
  tree_.removeObserver(observer_id_);
}

FileLogger2::FileLogger2(Tree& tree, std::filesystem::path path)
    : tree_(tree), path_(std::move(path)) {
  if (path_.extension() != ".btlog")
    throw RuntimeError(path_.string() + ":0: a FileLogger2 file must have the extension .btlog");
  const std::string magic = "BTCPP4-FileLogger2";
  header_.assign(magic.begin(), magic.end());
  header_.push_back(1);
  const std::string xml = writeTreeToXML(tree, true, true);
  putLE(header_, static_cast<uint32_t>(xml.size()), 4);
  header_.insert(header_.end(), xml.begin(), xml.end());
  first_us_ = toMicros(std::chrono::system_clock::now());
  putLE(header_, static_cast<uint64_t>(first_us_), 8);
  observer_id_ = tree.addObserver([this](std::chrono::system_clock::time_point t, const TreeNode& n,
                                         NodeStatus, NodeStatus to) {
    const int64_t dt = std::max<int64_t>(0, toMicros(t) - first_us_);
    putLE(transitions_, static_cast<uint64_t>(dt), 6);
    putLE(transitions_, n.UID(), 2);
    transitions_.push_back(static_cast<uint8_t>(to));
  });
}

void FileLogger2::flush() {
  // Write a complete file under a temporary name, then rename it into place.
  const std::string tmp = path_.string() + ".tmp";
  FILE* f = std::fopen(tmp.c_str(), "wb");
  if (!f) throw RuntimeError(path_.string() + ":0: cannot write the log file");
  bool ok = std::fwrite(header_.data(), 1, header_.size(), f) == header_.size();
  ok = ok && std::fwrite(transitions_.data(), 1, transitions_.size(), f) == transitions_.size();
  ok = ok && std::fflush(f) == 0 && ::fsync(fileno(f)) == 0;
  ok = (std::fclose(f) == 0) && ok;
  if (!ok || std::rename(tmp.c_str(), path_.c_str()) != 0)
    throw RuntimeError(path_.string() + ":0: cannot write the log file");
}

FileLogger2::~FileLogger2() {
  tree_.removeObserver(observer_id_);
  try {
    flush();
  } catch (...) {
  }
}

}  // namespace airet::bt
