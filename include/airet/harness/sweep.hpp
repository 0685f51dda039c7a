#pragma once
// The decision sweeps of thesis §4-3 (Figures 4-6 and 4-7), recomputed with the engine: the
// policy posterior of pick-left, pick-right, place and idle at the snapshot before a pick (not
// holding, object reachable, desire "holding") while E of the picks varies in steps of 0.01.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "airet/inference/action_selection.hpp"

namespace airet::harness {

enum class Figure { Opposite4_6, Together4_7 };
std::optional<Figure> parse_figure(std::string_view text);  // "4-6" | "4-7"

struct Sweep {
  Figure figure = Figure::Together4_7;
  std::vector<std::string> actions;       // idle, pickLeft, pickRight, place
  std::vector<double> E_left, E_right;    // per iteration (0..100)
  std::vector<std::vector<double>> q_pi;  // [iteration][action]
  std::vector<std::size_t> chosen;        // per iteration
  // 4-7: the E at which idle and the best pick are equally probable (the thesis found 0.37);
  // 4-6: the E of pick-left at which both picks are equally probable (0.5 by symmetry).
  std::optional<double> crossing;
  std::string crossing_label;
};

Sweep compute_sweep(Figure figure, const inference::SelectorOptions& options = {});

std::string sweep_summary(const Sweep& sweep);
std::string sweep_csv(const Sweep& sweep);
std::string sweep_svg(const Sweep& sweep);
nlohmann::ordered_json sweep_json(const Sweep& sweep);

// Writes a file whole or not at all (temporary file, fsync, rename).
void write_file_atomically(const std::filesystem::path& path, const std::string& content);

}  // namespace airet::harness
