// airet_ros: the Airet knowledge base and reasoner as a ROS 1 node (docs/ros.md).
//   airet_ros --kb ontology --kb worlds/airlab [_journal:=FILE] [__name:=airet]
// ROS arguments (remappings, _param:=value, __name) are taken by ros::init; the rest are ours.
#include <chrono>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include <ros/ros.h>
#include <CLI/CLI.hpp>

#include "airet/ros/node.hpp"
#include "time_slice.hpp"

int main(int argc, char** argv) {
  const auto started = std::chrono::steady_clock::now();
  std::setvbuf(stdout, nullptr, _IOLBF, 0);  // a log file sees each line as it is written
  // A journal given as a ROS argument, seen before ros::init takes it (for the preload below).
  std::string journal_argument;
  for (int i = 1; i < argc; ++i)
    if (std::string a = argv[i]; a.rfind("_journal:=", 0) == 0) journal_argument = a.substr(10);
  ros::init(argc, argv, "airet");  // removes the ROS arguments from argv

  CLI::App app("airet_ros: Airet's reasoner, fault reports and knowledge over ROS 1");
  std::vector<std::string> kb;
  std::string journal;
  app.add_option("--kb", kb, "Knowledge: files or folders, several times (else param ~kb)");
  app.add_option("--journal", journal,
                 "Update journal (default: beside the last --kb path; 'none': no journal)");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }

  // Where start-up goes (docs/ros.md, "Measurements"): logged with the ready line.
  const auto ms_since = [](std::chrono::steady_clock::time_point t) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t).count();
  };
  const double init_ms = ms_since(started);
  try {
    // The knowledge loads on its own thread while the node registers with the master; it is
    // used when the parameters name the same paths and journal (else loaded again).
    airet::ros::CoreOptions guess;
    guess.kb = kb;
    guess.journal = journal_argument.empty() ? journal : journal_argument;
    auto preloaded = airet::ros::preload(guess);
    auto t = std::chrono::steady_clock::now();
    ros::NodeHandle private_nh("~");  // ros::start: registers with the master
    const double start_ms = ms_since(t);
    t = std::chrono::steady_clock::now();
    airet::ros::NodeOptions defaults;
    defaults.core.kb = kb;
    defaults.core.journal = journal;
    const auto options = airet::ros::read_parameters(private_nh, defaults);
    const double parameters_ms = ms_since(t);
    // Before the node's own threads start: they inherit it from this one.
    if (options.time_slice_us > 0)
      if (const auto failed = airet::ros::request_time_slice(options.time_slice_us);
          !failed.empty())
        ROS_WARN_STREAM("airet: the time slice of " << options.time_slice_us
                                                    << " us was not set: " << failed);
    airet::ros::AiretNode node(private_nh, options, std::move(preloaded));
    ROS_INFO_STREAM("airet: ready in "
                    << ms_since(started) << " ms (ros::init " << init_ms << ", ros::start "
                    << start_ms << ", parameters " << parameters_ms
                    << ", knowledge (waited for) and reasoner " << node.load_ms() << ", advertise "
                    << node.advertise_ms() << "): " << private_nh.resolveName("reason")
                    << ", faults on " << private_nh.resolveName(options.fault_topic));
    ros::spin();
  } catch (const airet::Error& e) {
    std::cerr << "airet_ros: " << e.what() << '\n';
    return 1;
  }
  return 0;
}
