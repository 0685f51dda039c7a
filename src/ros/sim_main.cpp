// airet_ros_sim: the retail simulator as a ROS robot (docs/ros.md, "The simulated ROS robot").
//   airet_ros_sim --world worlds/airlab/world-left-servomotor-fault.yaml [--robot Tiago1]
//                 [--seed N] [_rate:=R] [_step_s:=S] [_start_paused:=false] [__name:=sim]
#include <chrono>
#include <cstdio>
#include <iostream>
#include <string>

#include <ros/ros.h>
#include <CLI/CLI.hpp>

#include "airet/error.hpp"
#include "airet/ros/sim_robot.hpp"

int main(int argc, char** argv) {
  const auto started = std::chrono::steady_clock::now();
  std::setvbuf(stdout, nullptr, _IOLBF, 0);  // a log file sees each line as it is written
  ros::init(argc, argv, "airet_robot_sim");  // removes the ROS arguments from argv

  CLI::App app("airet_ros_sim: the Airet retail simulator as a ROS 1 robot");
  std::string world, robot;
  std::int64_t seed = -1;
  app.add_option("--world", world, "World file (YAML; else param ~world)");
  app.add_option("--robot", robot, "Robot of the world (else param ~robot, default Tiago1)");
  app.add_option("--seed", seed, "Seed of the random streams (else param ~seed, else the world's)");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  try {
    ros::NodeHandle private_nh("~");
    airet::ros::SimRobotOptions defaults;
    if (!world.empty()) private_nh.setParam("world", world);
    if (!robot.empty()) private_nh.setParam("robot", robot);
    if (seed >= 0) private_nh.setParam("seed", static_cast<int>(seed));
    const auto options = airet::ros::read_sim_parameters(private_nh, defaults);
    airet::ros::SimRobot sim(private_nh, options);
    const auto ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started);
    ROS_INFO_STREAM("airet_ros_sim: ready in " << ms.count() << " ms: " << options.robot << " in "
                                               << options.world << ", skills under "
                                               << options.skill_namespace);
    ros::spin();
  } catch (const std::exception& e) {  // airet::Error (world file, parameter), unknown robot
    std::cerr << "airet_ros_sim: " << e.what() << '\n';
    return 1;
  }
  return 0;
}
