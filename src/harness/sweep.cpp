#include "airet/harness/sweep.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace airet::harness {
namespace {

constexpr int kIterations = 100;  // E in steps of 0.01 from 0 to 1

struct Snapshot {
  inference::Domain domain = inference::thesis_pick_domain();
  std::vector<inference::Literal> desired = {{"isHolding", true, {}}};
  std::vector<double> p_true = {0.0, 1.0};  // not holding, object reachable
  std::size_t idle = 0, left = 0, right = 0, place = 0;
  Snapshot() {
    for (std::size_t i = 0; i < domain.actions.size(); ++i) {
      const auto& n = domain.actions[i].name;
      if (n == "idle") idle = i;
      if (n == "pickLeft") left = i;
      if (n == "pickRight") right = i;
      if (n == "place") place = i;
    }
  }
  // Idle keeps the baseline's habit 1.01, so that placing (which cannot make the robot hold
  // anything) always ranks just below idle, "by design" as thesis §4-3 says.
  std::vector<double> habits(double e_left, double e_right) const {
    std::vector<double> E(domain.actions.size(), 1.0);
    E[idle] = 1.01;
    E[left] = e_left;
    E[right] = e_right;
    return E;
  }
};

// Bisection for a sign change of f on [lo, hi].
template <class F>
std::optional<double> bisect(F f, double lo, double hi) {
  double flo = f(lo);
  if (flo * f(hi) > 0) return std::nullopt;
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    const double fm = f(mid);
    if ((fm > 0) == (flo > 0)) {
      lo = mid;
      flo = fm;
    } else {
      hi = mid;
    }
  }
  return 0.5 * (lo + hi);
}

}  // namespace

std::optional<Figure> parse_figure(std::string_view text) {
  if (text == "4-6") return Figure::Opposite4_6;
  if (text == "4-7") return Figure::Together4_7;
  return std::nullopt;
}

Sweep compute_sweep(Figure figure, const inference::SelectorOptions& options) {
  const Snapshot s;
  Sweep out;
  out.figure = figure;
  for (const auto& a : s.domain.actions) out.actions.push_back(a.name);
  for (int i = 0; i <= kIterations; ++i) {
    const double x = i / static_cast<double>(kIterations);
    const double e_left = x;
    const double e_right = figure == Figure::Opposite4_6 ? 1.0 - x : x;
    const auto eval = inference::evaluate_snapshot(s.domain, s.desired, s.p_true,
                                                   s.habits(e_left, e_right), options);
    out.E_left.push_back(e_left);
    out.E_right.push_back(e_right);
    out.q_pi.push_back(eval.q_pi);
    out.chosen.push_back(eval.chosen);
  }
  auto q = [&](double e_left, double e_right) {
    return inference::evaluate_snapshot(s.domain, s.desired, s.p_true, s.habits(e_left, e_right),
                                        options)
        .q_pi;
  };
  if (figure == Figure::Together4_7) {
    out.crossing = bisect(
        [&](double e) {
          auto p = q(e, e);
          return std::max(p[s.left], p[s.right]) - p[s.idle];
        },
        0.0, 1.0);
    out.crossing_label = "idle and picking are equally probable";
  } else {
    out.crossing = bisect(
        [&](double e) {
          auto p = q(e, 1.0 - e);
          return p[s.left] - p[s.right];
        },
        0.0, 1.0);
    out.crossing_label = "picking left and right are equally probable";
  }
  return out;
}

std::string sweep_summary(const Sweep& sweep) {
  std::string out = fmt::format(
      "Figure {}: policy posterior while E of the picks {}\n",
      sweep.figure == Figure::Together4_7 ? "4-7" : "4-6",
      sweep.figure == Figure::Together4_7 ? "rises together" : "moves in opposite directions");
  out += fmt::format("{:>5} {:>7} {:>7}", "iter", "E_left", "E_right");
  for (const auto& a : sweep.actions) out += fmt::format(" {:>10}", a);
  out += "  chosen\n";
  for (std::size_t i = 0; i < sweep.q_pi.size(); i += 10) {
    out += fmt::format("{:>5} {:>7.2f} {:>7.2f}", i, sweep.E_left[i], sweep.E_right[i]);
    for (double v : sweep.q_pi[i]) out += fmt::format(" {:>10.4f}", v);
    out += "  " + sweep.actions[sweep.chosen[i]] + "\n";
  }
  if (sweep.crossing)
    out += fmt::format("crossing: {} at E = {:.4f} (iteration {:.1f})\n", sweep.crossing_label,
                       *sweep.crossing, *sweep.crossing * kIterations);
  else
    out += "crossing: none in [0, 1]\n";
  return out;
}

std::string sweep_csv(const Sweep& sweep) {
  std::string out = "iteration,E_left,E_right";
  for (const auto& a : sweep.actions) out += ",q_" + a;
  out += ",chosen\n";
  for (std::size_t i = 0; i < sweep.q_pi.size(); ++i) {
    out += fmt::format("{},{:.2f},{:.2f}", i, sweep.E_left[i], sweep.E_right[i]);
    for (double v : sweep.q_pi[i]) out += fmt::format(",{:.6f}", v);
    out += "," + sweep.actions[sweep.chosen[i]] + "\n";
  }
  return out;
}

std::string sweep_svg(const Sweep& sweep) {
  // A plain line plot: x = iteration (E × 100), y = q(π) in [0, 1].
  const double W = 820, H = 440, left = 70, right = 270, top = 40, bottom = 60;
  const double pw = W - left - right, ph = H - top - bottom;
  auto X = [&](double i) { return left + pw * i / kIterations; };
  auto Y = [&](double q) { return top + ph * (1.0 - q); };
  const char* colours[] = {"#7b2cbf", "#1f77b4", "#d62728", "#2ca02c", "#ff7f0e"};
  std::string svg = fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{}\" height=\"{}\" "
      "font-family=\"sans-serif\" font-size=\"13\">\n<rect width=\"100%\" height=\"100%\" "
      "fill=\"white\"/>\n",
      W, H);
  svg += fmt::format(
      "<text x=\"{}\" y=\"22\" font-size=\"15\">Figure {}: policy posterior q(π) vs "
      "prior over plans E of the picks</text>\n",
      left, sweep.figure == Figure::Together4_7 ? "4-7" : "4-6");
  for (int t = 0; t <= 10; ++t) {  // grid and ticks
    const double gx = X(t * 10.0), gy = Y(t / 10.0);
    svg += fmt::format("<line x1=\"{0}\" y1=\"{1}\" x2=\"{0}\" y2=\"{2}\" stroke=\"#eee\"/>\n", gx,
                       top, top + ph);
    svg += fmt::format("<line x1=\"{0}\" y1=\"{1}\" x2=\"{2}\" y2=\"{1}\" stroke=\"#eee\"/>\n",
                       left, gy, left + pw);
    svg += fmt::format("<text x=\"{}\" y=\"{}\" text-anchor=\"middle\">{}</text>\n", gx,
                       top + ph + 18, t * 10);
    svg += fmt::format("<text x=\"{}\" y=\"{}\" text-anchor=\"end\">{:.1f}</text>\n", left - 6,
                       gy + 4, t / 10.0);
  }
  svg += fmt::format(
      "<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"none\" "
      "stroke=\"black\"/>\n",
      left, top, pw, ph);
  svg += fmt::format(
      "<text x=\"{}\" y=\"{}\" text-anchor=\"middle\">iteration (E of pick-left × "
      "100{})</text>\n",
      left + pw / 2, H - 18,
      sweep.figure == Figure::Opposite4_6 ? "; E of pick-right = 1 − E" : "");
  svg += fmt::format(
      "<text transform=\"translate(20,{}) rotate(-90)\" text-anchor=\"middle\">"
      "q(π)</text>\n",
      top + ph / 2);
  for (std::size_t a = 0; a < sweep.actions.size(); ++a) {
    std::string points;
    for (std::size_t i = 0; i < sweep.q_pi.size(); ++i)
      points += fmt::format("{:.2f},{:.2f} ", X(static_cast<double>(i)), Y(sweep.q_pi[i][a]));
    const char* colour = colours[a % 5];
    svg +=
        fmt::format("<polyline fill=\"none\" stroke=\"{}\" stroke-width=\"2\"{} points=\"{}\"/>\n",
                    colour, a % 2 == 1 ? " stroke-dasharray=\"6 3\"" : "", points);
    const double ly = top + 20 + 22.0 * static_cast<double>(a);
    svg += fmt::format(
        "<line x1=\"{0}\" y1=\"{1}\" x2=\"{2}\" y2=\"{1}\" stroke=\"{3}\" "
        "stroke-width=\"2\"/><text x=\"{4}\" y=\"{5}\">{6}</text>\n",
        left + pw + 15, ly, left + pw + 45, colour, left + pw + 52, ly + 4, sweep.actions[a]);
  }
  if (sweep.crossing) {
    const double cx = X(*sweep.crossing * kIterations);
    svg += fmt::format(
        "<line x1=\"{0}\" y1=\"{1}\" x2=\"{0}\" y2=\"{2}\" stroke=\"#555\" "
        "stroke-dasharray=\"2 3\"/>\n<text x=\"{3}\" y=\"{4}\">✱ E = {5:.2f}</text>\n",
        cx, top, top + ph, cx + 5, top + 14, *sweep.crossing);
    svg += fmt::format("<text x=\"{}\" y=\"{}\" font-size=\"11\">{}</text>\n", left + pw + 15,
                       top + 20 + 22.0 * static_cast<double>(sweep.actions.size()) + 10,
                       "✱ " + sweep.crossing_label);
  }
  svg += "</svg>\n";
  return svg;
}

nlohmann::ordered_json sweep_json(const Sweep& sweep) {
  nlohmann::ordered_json points = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < sweep.q_pi.size(); ++i) {
    nlohmann::ordered_json q = nlohmann::ordered_json::object();
    for (std::size_t a = 0; a < sweep.actions.size(); ++a) q[sweep.actions[a]] = sweep.q_pi[i][a];
    points.push_back({{"iteration", i},
                      {"E_left", sweep.E_left[i]},
                      {"E_right", sweep.E_right[i]},
                      {"q_pi", q},
                      {"chosen", sweep.actions[sweep.chosen[i]]}});
  }
  nlohmann::ordered_json doc = {{"figure", sweep.figure == Figure::Together4_7 ? "4-7" : "4-6"},
                                {"points", points}};
  doc["crossing"] = sweep.crossing ? nlohmann::ordered_json(*sweep.crossing) : nullptr;
  doc["crossing_label"] = sweep.crossing_label;
  return doc;
}

void write_file_atomically(const std::filesystem::path& path, const std::string& content) {
  const auto temporary = path.string() + ".tmp";
  const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd < 0) throw std::runtime_error(path.string() + ": cannot write");
  std::size_t written = 0;
  while (written < content.size()) {
    const auto n = ::write(fd, content.data() + written, content.size() - written);
    if (n <= 0) {
      ::close(fd);
      throw std::runtime_error(path.string() + ": write failed");
    }
    written += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0 || ::close(fd) != 0)
    throw std::runtime_error(path.string() + ": fsync failed");
  std::filesystem::rename(temporary, path);
}

}  // namespace airet::harness
