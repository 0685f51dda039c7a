// airet_ros_bench: the Reason round trip over ROS and the node's start-up to ready, measured
// from a client (docs/ros.md, "Measurements"). Needs a running master (ROS_MASTER_URI).
//   airet_ros_bench --kb ontology --kb worlds/airlab [--calls 2000] [--starts 10]
//                   [--node EXE] [--node-param NAME=VALUE]... [--trace FILE]
// Prints one JSON document on stdout, with the 1-minute load average before and after. --node
// build/bin/airet_ros_echo times the control (a bare roscpp service of the same type,
// echo_main.cpp) with the same client. --trace writes the steady clock (ns) before each persistent
// call is sent and when the client has its answer, one call a line, to line up with the node's
// _trace:=FILE.
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <iostream>
#include <string>
#include <thread>
#include <vector>

#include <airet_msgs/Reason.h>
#include <ros/ros.h>
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

extern char** environ;

namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point t) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t).count();
}

nlohmann::json percentiles(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const auto at = [&](double q) { return v[static_cast<std::size_t>(q * (v.size() - 1))]; };
  return {{"samples", v.size()}, {"p50", at(0.5)}, {"p99", at(0.99)}, {"max", v.back()}};
}

// Starts airet_ros as `name` and returns its pid once /name/reason is advertised (-1: it died).
pid_t start_node(const std::string& exe, const std::vector<std::string>& kb,
                 const std::vector<std::string>& extra, const std::string& name, double& ready_ms) {
  std::vector<std::string> argv{exe};
  for (const auto& k : kb) {
    argv.push_back("--kb");
    argv.push_back(k);
  }
  argv.push_back("__name:=" + name);
  argv.push_back("_journal:=none");
  argv.insert(argv.end(), extra.begin(), extra.end());
  std::vector<char*> args;
  for (auto& a : argv) args.push_back(a.data());
  args.push_back(nullptr);
  const auto t0 = Clock::now();
  pid_t pid = 0;
  // The node logs to stdout: sent to stderr, so that stdout is the JSON document alone.
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, 2, 1);
  const int spawned = posix_spawn(&pid, exe.c_str(), &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0) return -1;
  while (!ros::service::exists("/" + name + "/reason", false)) {
    if (::waitpid(pid, nullptr, WNOHANG) == pid) return -1;
    std::this_thread::sleep_for(std::chrono::microseconds(500));
  }
  ready_ms = ms_since(t0);
  return pid;
}

// The 1-minute load average (/proc/loadavg), -1 when unknown: timings are read next to it.
double load_average() {
  std::ifstream in("/proc/loadavg");
  double one = -1;
  in >> one;
  return in ? one : -1.0;
}

void stop_node(pid_t pid) {
  ::kill(pid, SIGINT);
  ::waitpid(pid, nullptr, 0);
}

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "airet_ros_bench", ros::init_options::AnonymousName);
  CLI::App app("airet_ros_bench: Reason round trip and node start-up over ROS");
  std::vector<std::string> kb, node_args;
  std::string trace_file;
  std::size_t calls = 2000, starts = 10;
  std::string node_exe = "airet_ros";
  app.add_option("--kb", kb, "Knowledge for the node")->required();
  app.add_option("--calls", calls, "Reason calls to time")->check(CLI::PositiveNumber);
  app.add_option("--starts", starts, "Node starts to time")->check(CLI::PositiveNumber);
  app.add_option("--node", node_exe, "The airet_ros executable (default: beside this one)");
  // NAME=VALUE, given to the node as _NAME:=VALUE (ros::init would take a := argument itself).
  app.add_option("--node-param", node_args, "A private parameter NAME=VALUE for the timed node");
  app.add_option("--trace", trace_file, "Client timestamps of the persistent calls (ns)");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  if (node_exe == "airet_ros") {
    char self[4096] = {};
    const auto n = ::readlink("/proc/self/exe", self, sizeof self - 1);
    if (n > 0) node_exe = std::string(self, static_cast<std::size_t>(n));
    node_exe = node_exe.substr(0, node_exe.rfind('/') + 1) + "airet_ros";
  }
  for (auto& a : node_args) {
    const auto eq = a.find('=');
    if (eq == std::string::npos || eq == 0) {
      std::cerr << "airet_ros_bench: --node-param " << a << ": not NAME=VALUE\n";
      return 2;
    }
    a = '_' + a.substr(0, eq) + ":=" + a.substr(eq + 1);
  }
  if (!ros::master::check()) {
    std::cerr << "airet_ros_bench: no ROS master at " << ros::master::getURI() << '\n';
    return 1;
  }

  const double load_before = load_average();
  std::vector<double> startup;
  for (std::size_t i = 0; i < starts; ++i) {
    double ms = 0;
    const pid_t pid = start_node(node_exe, kb, {}, "airet_bench_start", ms);
    if (pid < 0) {
      std::cerr << "airet_ros_bench: " << node_exe << " did not start\n";
      return 1;
    }
    startup.push_back(ms);
    stop_node(pid);
    while (ros::service::exists("/airet_bench_start/reason", false))
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }

  double ms = 0;
  const pid_t pid = start_node(node_exe, kb, node_args, "airet_bench", ms);
  if (pid < 0) return 1;
  airet_msgs::Reason srv;
  srv.request.robot = "Tiago2";
  srv.request.task = "pick";
  srv.request.object = "CerealBox1";
  std::vector<double> persistent, fresh, inside;
  std::vector<std::pair<Clock::time_point, Clock::time_point>> stamps;
  stamps.reserve(calls);
  persistent.reserve(calls);
  inside.reserve(calls);
  ros::NodeHandle nh;  // kept: the last NodeHandle to go shuts the ROS node down
  auto client = nh.serviceClient<airet_msgs::Reason>("/airet_bench/reason", true);
  (void)client.waitForExistence(ros::Duration(10));
  for (std::size_t i = 0; i < calls; ++i) {
    const auto t0 = Clock::now();
    const bool called = client.call(srv);
    if (!called || !srv.response.ok) {
      std::cerr << "airet_ros_bench: Reason call " << i << (called ? " refused: " : " failed")
                << srv.response.error << '\n';
      stop_node(pid);
      return 1;
    }
    const auto t1 = Clock::now();
    stamps.emplace_back(t0, t1);
    persistent.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
    inside.push_back(srv.response.elapsed_us / 1000.0);
  }
  // A new connection per call, as `ros::service::call` and rosservice do.
  for (std::size_t i = 0; i < std::min<std::size_t>(calls, 200); ++i) {
    const auto t0 = Clock::now();
    (void)ros::service::call("/airet_bench/reason", srv);
    fresh.push_back(ms_since(t0));
  }
  stop_node(pid);
  if (!trace_file.empty()) {
    std::ofstream out(trace_file);
    const auto ns = [](Clock::time_point t) {
      return std::chrono::duration_cast<std::chrono::nanoseconds>(t.time_since_epoch()).count();
    };
    for (const auto& [sent, woke] : stamps) out << ns(sent) << ' ' << ns(woke) << '\n';
  }
  const nlohmann::json doc{{"reason_round_trip_ms_persistent", percentiles(persistent)},
                           {"reason_round_trip_ms_new_connection", percentiles(fresh)},
                           {"reason_in_node_ms", percentiles(inside)},
                           {"startup_to_ready_ms", percentiles(startup)},
                           {"query", "Tiago2 pick CerealBox1"},
                           {"node", node_exe},
                           {"load_average", {load_before, load_average()}}};
  std::cout << doc.dump(2) << '\n';
  return 0;
}
