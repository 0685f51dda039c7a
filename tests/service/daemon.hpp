#pragma once
// Starts airetd for a test on a free loopback port (--listen 127.0.0.1:0, the port read back
// from --port-file), waits until /v1/health answers, and stops it (SIGTERM, or SIGKILL).
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "airet/service/client.hpp"

extern char** environ;

namespace airet::testing {

namespace fs = std::filesystem;

inline const std::string kToken = "test-token-0123456789abcdef";

// A scratch folder with an owner-only token file and a journal path, removed at the end.
struct Scratch {
  fs::path dir;
  Scratch() {
    std::random_device rd;
    dir = fs::temp_directory_path() /
          ("airetd-test-" + std::to_string(::getpid()) + "-" + std::to_string(rd()));
    fs::create_directories(dir);
    std::ofstream(dir / "tokens") << "# test token\n" << kToken << "\n";
    fs::permissions(dir / "tokens", fs::perms::owner_read | fs::perms::owner_write,
                    fs::perm_options::replace);
  }
  ~Scratch() {
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
  fs::path tokens() const { return dir / "tokens"; }
  fs::path journal() const { return dir / "updates.journal"; }
};

inline std::vector<std::string> airlab_kb() {
  return {"--kb", std::string(AIRET_SOURCE_DIR) + "/ontology", "--kb",
          std::string(AIRET_SOURCE_DIR) + "/worlds/airlab"};
}

inline std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

class Daemon {
 public:
  // Runs airetd with `args` (plus --listen 127.0.0.1:0 --port-file); `wait` until healthy.
  // `ca`: the daemon serves HTTPS with a certificate this CA file (PEM) vouches for.
  Daemon(const Scratch& scratch, std::vector<std::string> args, bool wait = true,
         std::string ca = {})
      : port_file_(scratch.dir / ("port-" + std::to_string(++runs()))),
        log_(scratch.dir / ("log-" + std::to_string(runs()))),
        ca_(std::move(ca)) {
    args.insert(args.begin(), AIRETD);
    for (const char* a : {"--listen", "127.0.0.1:0", "--port-file"}) args.emplace_back(a);
    args.push_back(port_file_.string());
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 1, log_.c_str(), O_WRONLY | O_CREAT | O_APPEND,
                                     0600);
    posix_spawn_file_actions_addopen(&actions, 2, log_.c_str(), O_WRONLY | O_CREAT | O_APPEND,
                                     0600);
    if (posix_spawn(&pid_, AIRETD, &actions, nullptr, argv.data(), environ) != 0) pid_ = -1;
    posix_spawn_file_actions_destroy(&actions);
    if (wait) wait_ready();
  }
  ~Daemon() {
    if (pid_ > 0) stop(SIGKILL);
  }

  void wait_ready() {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
    while (std::chrono::steady_clock::now() < deadline) {
      if (exited()) FAIL() << "airetd exited early: " << read_text(log_);
      std::ifstream in(port_file_);
      if (in >> port_ && port_ > 0) {
        service::Client c(url(), {}, ca_);
        try {
          if (c.get("/v1/health").status == 200) return;
        } catch (const std::exception&) {
        }
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    FAIL() << "airetd did not become ready: " << read_text(log_);
  }

  std::string url() const {
    return (ca_.empty() ? "http://127.0.0.1:" : "https://127.0.0.1:") + std::to_string(port_);
  }
  std::unique_ptr<service::Client> client(bool with_token = true) const {
    return std::make_unique<service::Client>(url(), with_token ? kToken : std::string(), ca_);
  }
  // Sends `signal` and waits; returns the exit status (-signal when killed by one).
  int stop(int signal = SIGTERM) {
    if (pid_ <= 0) return status_;
    ::kill(pid_, signal);
    return wait_exit();
  }
  int wait_exit() {
    int status = 0;
    if (::waitpid(pid_, &status, 0) == pid_)
      status_ = WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
    pid_ = -1;
    return status_;
  }
  bool exited() {
    int status = 0;
    if (pid_ > 0 && ::waitpid(pid_, &status, WNOHANG) == pid_) {
      status_ = WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
      pid_ = -1;
    }
    return pid_ <= 0;
  }
  std::string log() const { return read_text(log_); }
  int port() const { return port_; }

 private:
  static int& runs() {
    static int n = 0;
    return n;
  }
  fs::path port_file_, log_;
  std::string ca_;
  pid_t pid_ = -1;
  int port_ = 0;
  int status_ = -1;
};

}  // namespace airet::testing
