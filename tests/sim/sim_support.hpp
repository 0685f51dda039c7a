#pragma once
// A tiny store for the rule tests: one shelf beside the robot's start, one servo-electric arm and
// one vacuum arm, no noise, every probability 1 unless a test says otherwise.
#include <cmath>
#include <string>

#include "airet/sim/simulator.hpp"
#include "support/run_cli.hpp"

namespace airet::sim::testing {

inline const char* tiny_world = R"(airet_world: 1
name: tiny
seed: 7
locations:
  - {name: Home, position: [0, 0]}
places:
  - name: Shelf
    type: shelf
    position: [4, 3]
    slots:
      - {name: S1, width: 0.30, height: 0.40, depth: 0.40, elevation: 0.8}
      - {name: S2, width: 0.30, height: 0.40, depth: 0.40, elevation: 0.8}
      - {name: S3, width: 0.30, height: 0.40, depth: 0.40, elevation: 0.8}
      - {name: High, width: 0.30, height: 0.40, depth: 0.40, elevation: 1.9}
  - name: Tray
    type: basket
    position: [0, 1]
    slots:
      - {name: T1, width: 0.30, height: 0.40, depth: 0.40, elevation: 0.6}
products:
  - {name: Wide, shape: box, width: 0.20, depth: 0.07, height: 0.30, mass: 0.5, material: cardboard, slot: S1}
  - {name: Small, shape: box, width: 0.10, depth: 0.06, height: 0.15, mass: 0.4, material: cardboard, slot: S2}
  - {name: Bottle, shape: cylinder, diameter: 0.07, height: 0.18, mass: 0.5, material: plastic, slot: S3}
  - {name: Top, shape: box, width: 0.10, depth: 0.06, height: 0.15, mass: 0.4, material: cardboard, slot: High}
robots:
  - name: Bot
    start: Home
    mobile_base:
      name: Base
      speed: 0.5
      components: [{name: Drive, kind: drive}]
    torso: {name: Torso, reach_min: 0.4, reach_max: 1.5}
    arms:
      - name: ServoArm
        side: right
        payload: 2.0
        components:
          - {name: ServoMotor, kind: servomotor}
          - {name: ServoController, kind: hardware_controller}
        gripper: {name: Servo, type: servo_electric, max_opening: 0.15, payload: 1.5, success_probability: 1.0}
      - name: VacArm
        side: left
        payload: 2.0
        components:
          - {name: VacMotor, kind: servomotor}
        gripper:
          name: Vac
          type: vacuum
          min_contact_width: 0.04
          payload: 1.0
          holds_surfaces: [cardboard]
          success_probability: 1.0
          components: [{name: Pump, kind: vacuum_pump}]
detection: {delay: 5.0, failed_attempts: 0, confidence: 0.9}
rules: {place_success_probability: 1.0, push_tip_probability: 0.0}
durations: {pick: 6, place: 5, push: 4, align: 2, idle: 1, arm_stall: 3, base_settle: 1}
)";

// The tiny world with `extra` YAML appended (later keys of a section must not repeat: use
// replace_in for changes inside existing sections).
inline std::string tiny_with(const std::string& extra) {
  return std::string(tiny_world) + extra;
}

inline std::string replace_in(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  if (at == std::string::npos) throw std::logic_error("replace_in: '" + from + "' not found");
  return text.replace(at, from.size(), to);
}

inline Simulator tiny_sim(const std::string& text = tiny_world, std::uint64_t seed = 7) {
  return Simulator(parse_world(text, "tiny.yaml"), "Bot", seed);
}

inline skills::SkillRequest pick(const std::string& arm, const std::string& object) {
  return skills::SkillRequest("pick").with("arm", arm).with("object", object);
}
inline skills::SkillRequest place(const std::string& arm, const std::string& target) {
  return skills::SkillRequest("place").with("arm", arm).with("target", target);
}
inline skills::SkillRequest move_base(const std::string& location) {
  return skills::SkillRequest("move_base").with("location", location);
}

// |observed − p| within `sigmas` binomial standard deviations over n trials.
inline bool within_binomial(int successes, int n, double p, double sigmas = 4.5) {
  const double sd = std::sqrt(p * (1 - p) / n);
  return std::abs(static_cast<double>(successes) / n - p) <= sigmas * sd + 1e-12;
}

inline std::string airlab(const std::string& file = "world.yaml") {
  return airet::testing::source_path("worlds/airlab/" + file).string();
}

}  // namespace airet::sim::testing
