// `airet aif` and `airet bench aif`: thin wrappers around the inference room.
#include <iostream>
#include <string>

#include <fmt/format.h>

#include "airet/inference/benchmarks.hpp"
#include "airet/inference/io.hpp"
#include "airet/testkit/latency.hpp"
#include "command.hpp"

namespace airet::app {
namespace {

using testkit::Latency;
using testkit::measure;
using testkit::print_latencies;

// A policy as its actions: one [u_f0,u_f1,...] per step, e.g. "[1]" or "[0,1] [1,1]".
std::string policy_name(const inference::Policy& policy) {
  std::string name;
  for (const auto& step : policy) {
    std::string actions;
    for (int u : step) actions += (actions.empty() ? "" : ",") + std::to_string(u);
    name += (name.empty() ? "[" : " [") + actions + "]";
  }
  return name;
}

void print_text(const inference::RunResult& result) {
  auto row = [](const inference::Vector& v) {
    std::string s;
    for (Eigen::Index i = 0; i < v.size(); ++i) s += fmt::format("{}{:.4f}", i ? " " : "", v(i));
    return s;
  };
  std::cout << fmt::format("{} policies\n", result.policies.size());
  for (std::size_t t = 0; t < result.steps.size(); ++t) {
    const auto& s = result.steps[t];
    std::cout << fmt::format("step {}: fpi iterations {}\n", t, s.fpi_iterations);
    for (std::size_t f = 0; f < s.qs.size(); ++f)
      std::cout << fmt::format("  qs[{}]      {}\n", f, row(s.qs[f]));
    if (s.posterior.q_pi.size() <= 16) {
      std::cout << fmt::format("  neg_efe    {}\n", row(s.posterior.neg_efe));
      std::cout << fmt::format("  q_pi       {}\n", row(s.posterior.q_pi));
      // Each policy by its actions beside its probability: the rows above are in this order.
      Eigen::Index best = 0;
      s.posterior.q_pi.maxCoeff(&best);
      for (std::size_t k = 0; k < result.policies.size(); ++k) {
        const auto i = static_cast<Eigen::Index>(k);
        std::cout << fmt::format("  policy {:<3} {:<16} q_pi {:.4f}  neg_efe {:.4f}{}\n", k,
                                 policy_name(result.policies[k]), s.posterior.q_pi(i),
                                 s.posterior.neg_efe(i), i == best ? "  <- most probable" : "");
      }
    } else {
      std::cout << fmt::format("  best policy {} (q_pi {:.4f})\n", s.choice.policy_index,
                               s.posterior.q_pi(static_cast<Eigen::Index>(s.choice.policy_index)));
    }
    std::string action, taken;
    for (int a : s.choice.action) action += (action.empty() ? "" : ",") + std::to_string(a);
    for (int a : result.actions_taken[t]) taken += (taken.empty() ? "" : ",") + std::to_string(a);
    std::cout << fmt::format("  action     [{}] (taken [{}])\n", action, taken);
  }
}

}  // namespace

void add_inference_commands(Commands& commands) {
  if (auto* aif = commands.add(
          "aif",
          "Run the discrete active-inference engine (pymdp 0.0.7.1 conventions) on a model")) {
    static std::string model_path;
    static bool json = false;
    aif->add_option("--model", model_path, "JSON model file (format in docs/inference.md)")
        ->required();
    aif->add_flag("--json", json, "print one JSON document on stdout");
    aif->callback([] {
      const inference::ModelFile file = inference::load_model_file(model_path);
      const inference::RunResult result = inference::run(file);
      if (json)
        std::cout << inference::to_json(result).dump() << '\n';
      else
        print_text(result);
    });
  }

  if (auto* bench_aif = commands.add(
          commands.bench(), "aif",
          "µs per active-inference step (infer states + policies + action) and per decision")) {
    static bool bench_json = false;
    static std::size_t samples = 0;
    bench_aif->add_flag("--json", bench_json, "print one JSON document on stdout");
    bench_aif->add_option("--samples", samples, "samples per case (default: chosen per case)");
    bench_aif->callback([] {
      std::vector<Latency> results;
      for (const auto& c : inference::benchmark_cases()) {
        std::size_t n = samples ? samples : c.default_samples;
        results.push_back(measure(c.name, c.run, n, std::max<std::size_t>(n / 20, 2)));
      }
      print_latencies(results, bench_json);
    });
  }
}

}  // namespace airet::app
