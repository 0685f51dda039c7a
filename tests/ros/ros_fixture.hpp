#pragma once
// A private ROS graph for one test process: a rosmaster on a free loopback port (never the
// default 11311, never beyond the machine), this process as a ROS node, and airet_ros nodes
// started as child processes. Everything is stopped and its folder removed at the end.
#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <signal.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <ros/ros.h>

extern char** environ;

namespace airet::testing {

// A port nothing listens on now (the kernel's choice for an ephemeral bind).
inline int free_loopback_port() {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  addr.sin_port = 0;
  socklen_t len = sizeof addr;
  if (fd < 0 || ::bind(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0 ||
      ::getsockname(fd, reinterpret_cast<sockaddr*>(&addr), &len) != 0)
    throw std::runtime_error("no free loopback port");
  const int port = ntohs(addr.sin_port);
  ::close(fd);
  return port;
}

// A child process; stopped with SIGINT (ROS nodes shut down cleanly on it), then SIGKILL.
class ChildProcess {
 public:
  ChildProcess(const std::vector<std::string>& argv, const std::filesystem::path& log) {
    std::vector<char*> args;
    for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&actions, 1, 2);
    posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
    const int rc = posix_spawn(&pid_, args[0], &actions, nullptr, args.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    if (rc != 0) throw std::runtime_error("cannot start " + argv[0]);
  }
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;
  ~ChildProcess() { stop(); }

  // The exit status once it has ended by itself, else nullopt.
  std::optional<int> exited() {
    if (pid_ <= 0) return status_;
    int status = 0;
    if (::waitpid(pid_, &status, WNOHANG) == pid_) {
      pid_ = 0;
      status_ = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    }
    return pid_ <= 0 ? status_ : std::nullopt;
  }
  // Waits up to `timeout` for the process to end by itself.
  std::optional<int> wait_exit(std::chrono::milliseconds timeout) {
    const auto until = std::chrono::steady_clock::now() + timeout;
    while (!exited() && std::chrono::steady_clock::now() < until)
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    return exited();
  }
  void stop() {
    if (pid_ <= 0) return;
    ::kill(pid_, SIGINT);
    if (!wait_exit(std::chrono::seconds(5))) {
      ::kill(pid_, SIGKILL);
      ::waitpid(pid_, nullptr, 0);
      pid_ = 0;
    }
  }

 private:
  pid_t pid_ = 0;
  std::optional<int> status_;
};

// One per test process: the master, the ROS environment of this process and of its children.
class RosGraph {
 public:
  RosGraph() {
    dir_ = std::filesystem::temp_directory_path() / ("airet-ros-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
    port_ = free_loopback_port();
    master_uri_ = "http://127.0.0.1:" + std::to_string(port_);
    ::setenv("ROS_MASTER_URI", master_uri_.c_str(), 1);
    ::setenv("ROS_IP", "127.0.0.1", 1);
    ::unsetenv("ROS_HOSTNAME");
    ::setenv("ROS_HOME", dir_.c_str(), 1);
    ::setenv("ROS_LOG_DIR", dir_.c_str(), 1);
    master_ = std::make_unique<ChildProcess>(
        std::vector<std::string>{AIRET_ROSMASTER, "--core", "-p", std::to_string(port_)},
        dir_ / "rosmaster.log");
    int argc = 1;
    char name[] = "test_ros";
    char* argv[] = {name, nullptr};
    ::ros::init(argc, argv, "airet_test",
                ::ros::init_options::AnonymousName | ::ros::init_options::NoSigintHandler);
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(20);
    while (!::ros::master::check()) {
      if (std::chrono::steady_clock::now() > until || master_->exited())
        throw std::runtime_error("rosmaster did not start on " + master_uri_ + " (see " +
                                 (dir_ / "rosmaster.log").string() + ")");
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    spinner_ = std::make_unique<::ros::AsyncSpinner>(1);
    spinner_->start();
  }
  RosGraph(const RosGraph&) = delete;
  RosGraph& operator=(const RosGraph&) = delete;
  ~RosGraph() {
    nodes_.clear();
    spinner_.reset();
    ::ros::shutdown();
    master_.reset();
    std::error_code ec;
    std::filesystem::remove_all(dir_, ec);
  }

  const std::filesystem::path& dir() const { return dir_; }

  // Starts airet_ros with the airlab knowledge and a journal of its own; `extra` are more
  // arguments (ROS parameters as _name:=value). Returns the process; wait_ready() waits for it.
  ChildProcess& start_node(const std::string& name, std::vector<std::string> extra = {}) {
    std::vector<std::string> argv{AIRET_ROS_NODE,
                                  "--kb",
                                  std::string(AIRET_SOURCE_DIR) + "/ontology",
                                  "--kb",
                                  std::string(AIRET_SOURCE_DIR) + "/worlds/airlab",
                                  "__name:=" + name,
                                  "_journal:=" + (dir_ / "updates.journal").string()};
    argv.insert(argv.end(), extra.begin(), extra.end());
    return start_process(name, argv);
  }
  // Starts any program of the graph (its output in <dir>/<name>.log); stopped at the end.
  ChildProcess& start_process(const std::string& name, const std::vector<std::string>& argv) {
    nodes_.push_back(std::make_unique<ChildProcess>(argv, dir_ / (name + ".log")));
    return *nodes_.back();
  }
  bool wait_ready(const std::string& name, ChildProcess& node) {
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(20);
    while (std::chrono::steady_clock::now() < until && !node.exited()) {
      if (::ros::service::exists("/" + name + "/reason", false)) return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return false;
  }
  // What the node printed (for failure messages).
  std::string log_of(const std::string& name) const {
    std::ifstream in(dir_ / (name + ".log"));
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
  }

 private:
  std::filesystem::path dir_;
  int port_ = 0;
  std::string master_uri_;
  std::unique_ptr<ChildProcess> master_;
  std::unique_ptr<::ros::AsyncSpinner> spinner_;
  std::vector<std::unique_ptr<ChildProcess>> nodes_;
};

// The one graph of the test process (::ros::init may be called once per process): set up before
// the first test, torn down after the last.
inline RosGraph*& ros_graph() {
  static RosGraph* graph = nullptr;
  return graph;
}
class RosEnvironment : public ::testing::Environment {
 public:
  void SetUp() override { ros_graph() = new RosGraph(); }
  void TearDown() override {
    delete ros_graph();
    ros_graph() = nullptr;
  }
};

}  // namespace airet::testing
