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

int main(int argc, char** argv) {
  const auto started = std::chrono::steady_clock::now();
  std::setvbuf(stdout, nullptr, _IOLBF, 0);  // a log file sees each line as it is written
  ros::init(argc, argv, "airet");            // removes the ROS arguments from argv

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

  try {
    ros::NodeHandle private_nh("~");
    airet::ros::NodeOptions defaults;
    defaults.core.kb = kb;
    defaults.core.journal = journal;
    const auto options = airet::ros::read_parameters(private_nh, defaults);
    airet::ros::AiretNode node(private_nh, options);
    const auto ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started);
    ROS_INFO_STREAM("airet: ready in " << ms.count() << " ms: " << private_nh.resolveName("reason")
                                       << ", faults on "
                                       << private_nh.resolveName(options.fault_topic));
    ros::spin();
  } catch (const airet::Error& e) {
    std::cerr << "airet_ros: " << e.what() << '\n';
    return 1;
  }
  return 0;
}
