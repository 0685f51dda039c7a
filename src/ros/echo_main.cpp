// airet_ros_echo: the control for the Reason round trip (docs/ros.md, "Measurements"): a bare
// roscpp service of the same type (airet_msgs/Reason) whose callback copies one answer computed
// at start-up, so that airet_ros_bench can time roscpp alone with the same client and the same
// bytes on the wire:
//   airet_ros_bench --node build/bin/airet_ros_echo --kb ... [--calls N]
// It takes the node's arguments (--kb, ROS arguments such as __name:= and _journal:=) and serves
// ~reason. Its callback runs as a textbook roscpp service's does: on the global callback queue,
// spun by ros::spin() in the main thread; `_mode:=thread` runs it on a queue of its own served
// by a thread of its own, `_mode:=inline` on roscpp's poll thread (inline_queue.hpp), and
// `_time_slice_us:=100` asks for the node's short time slice (time_slice.hpp). With `_trace:=FILE`
// it writes, at exit, the steady clock (ns) at each callback's entry and exit, one call a line (the
// bench's --trace lines up with them).
#include <cstdio>
#include <fstream>
#include <iostream>
#include <string>
#include <thread>
#include <vector>

#include <airet_msgs/Reason.h>
#include <ros/callback_queue.h>
#include <ros/ros.h>
#include <CLI/CLI.hpp>

#include "airet/ros/core.hpp"
#include "conversions.hpp"
#include "inline_queue.hpp"
#include "time_slice.hpp"
#include "trace.hpp"

int main(int argc, char** argv) {
  ros::init(argc, argv, "airet_echo");
  CLI::App app("airet_ros_echo: a bare roscpp Reason service (the round trip's control)");
  std::vector<std::string> kb;
  app.add_option("--kb", kb, "Knowledge for the one answer it computes")->required();
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  try {
    airet::ros::CoreOptions options;
    options.kb = kb;
    options.journal = "none";
    airet_msgs::Reason::Response answer;
    {
      airet::ros::Core core(options);
      const auto doc = core.reason({"Tiago2", "pick", "CerealBox1", "", {}, {}});
      answer.ok = true;
      answer.actions = airet::ros::actions_from_json(doc);
      answer.idle_prior = doc.at("idle").at("prior").get<double>();
      answer.elapsed_us = 0;
    }
    ros::NodeHandle nh("~");
    std::string trace_file;
    nh.getParam("trace", trace_file);
    airet::ros::CallTrace trace(trace_file.empty() ? 0 : 1 << 20);
    std::string mode = "spin";
    nh.getParam("mode", mode);
    double slice_us = 0;  // as the node's ~time_slice_us; 0: the kernel's default
    nh.getParam("time_slice_us", slice_us);
    if (slice_us > 0)
      if (const auto failed = airet::ros::request_time_slice(slice_us); !failed.empty())
        std::cerr << "airet_ros_echo: " << failed << '\n';
    ros::AdvertiseServiceOptions o;
    o.init<airet_msgs::Reason::Request, airet_msgs::Reason::Response>(
        "reason", [&](airet_msgs::Reason::Request&, airet_msgs::Reason::Response& res) {
          const auto entered = airet::ros::CallTrace::now();
          res = answer;
          trace.record(entered, airet::ros::CallTrace::now());
          return true;
        });
    ros::CallbackQueue own;
    airet::ros::InlineQueue inline_queue(&own, [](const std::function<void()>& run) {
      run();
      return true;
    });
    if (mode == "thread") o.callback_queue = &own;
    if (mode == "inline") o.callback_queue = &inline_queue;
    auto server = nh.advertiseService(o);
    std::thread spinner;
    if (mode == "thread")
      spinner = std::thread([&] {
        while (nh.ok()) own.callAvailable(ros::WallDuration(0.1));
      });
    ros::spin();
    if (spinner.joinable()) spinner.join();
    if (!trace_file.empty()) trace.write(trace_file);
  } catch (const airet::Error& e) {
    std::cerr << "airet_ros_echo: " << e.what() << '\n';
    return 1;
  }
  return 0;
}
