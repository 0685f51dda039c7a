#include "airet/inference/io.hpp"
// GCC 12 reports a false -Wrestrict inside std::string's operator+ at -O3 (GCC bug 105329).
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wrestrict"
#endif

#include <cstdio>
#include <sstream>

#include "airet/bounded_input.hpp"

namespace airet::inference {
namespace {

using nlohmann::json;

[[noreturn]] void fail(const std::string& path, const std::string& what) {
  throw ModelError(path + ": " + what);
}

// Built by appending: GCC 12 warns (-Wrestrict, a false positive) on "literal" + std::string&&.
std::string idx(std::size_t i) {
  std::string s(1, '[');
  s += std::to_string(i);
  s += ']';
  return s;
}

std::string shape_text(const std::vector<int>& shape) {
  std::string s = "[";
  for (std::size_t i = 0; i < shape.size(); ++i) s += (i ? "," : "") + std::to_string(shape[i]);
  return s + "]";
}

// A nested list of numbers as a C-order flat array with its shape.
struct Tensor {
  std::vector<int> shape;
  std::vector<double> data;
};

void infer_shape(const json& j, std::vector<int>& shape) {
  const json* cur = &j;
  while (cur->is_array()) {
    shape.push_back(static_cast<int>(cur->size()));
    if (cur->empty()) break;
    cur = &(*cur)[0];
  }
}

void flatten(const json& j, const std::string& path, const std::vector<int>& shape,
             std::size_t depth, std::vector<double>& out) {
  if (depth == shape.size()) {
    if (!j.is_number()) fail(path, "expected a number");
    out.push_back(j.get<double>());
    return;
  }
  if (!j.is_array()) fail(path, "expected a list of " + std::to_string(shape[depth]) + " entries");
  if (static_cast<int>(j.size()) != shape[depth])
    fail(path, "has " + std::to_string(j.size()) + " entries, expected " +
                   std::to_string(shape[depth]) + " (ragged array)");
  for (std::size_t i = 0; i < j.size(); ++i) flatten(j[i], path + idx(i), shape, depth + 1, out);
}

Tensor tensor(const json& j, const std::string& path) {
  Tensor t;
  if (!j.is_array()) fail(path, "expected a (nested) list of numbers");
  infer_shape(j, t.shape);
  for (int n : t.shape)
    if (n == 0) fail(path, "has an empty dimension");
  flatten(j, path, t.shape, 0, t.data);
  return t;
}

const json& list(const json& doc, const char* key) {
  const json& j = doc.at(key);
  if (!j.is_array()) fail(key, "expected a list (one entry per factor or modality)");
  return j;
}

int integer(const json& j, const std::string& path) {
  if (!j.is_number_integer()) fail(path, "expected an integer");
  return j.get<int>();
}

std::vector<std::vector<int>> int_matrix(const json& j, const std::string& path) {
  if (!j.is_array()) fail(path, "expected a list");
  std::vector<std::vector<int>> out;
  for (std::size_t i = 0; i < j.size(); ++i) {
    if (!j[i].is_array()) fail(path + idx(i), "expected a list of integers");
    std::vector<int> row;
    for (std::size_t k = 0; k < j[i].size(); ++k)
      row.push_back(integer(j[i][k], path + idx(i) + idx(k)));
    out.push_back(std::move(row));
  }
  return out;
}

std::vector<std::vector<Matrix>> parse_B(const json& j, const char* name, std::vector<int>* ns,
                                         std::vector<int>* nc) {
  if (!j.is_array() || j.empty()) fail(name, "expected a non-empty list, one tensor per factor");
  std::vector<std::vector<Matrix>> out;
  for (std::size_t f = 0; f < j.size(); ++f) {
    const std::string path = std::string(name) + idx(f);
    Tensor t = tensor(j[f], path);
    if (t.shape.size() != 3)
      fail(path,
           "expected B[f][s_next][s_prev][u] (3 dimensions), got shape " + shape_text(t.shape));
    if (t.shape[0] != t.shape[1])
      fail(path, "is not square over states: shape " + shape_text(t.shape));
    const int n = t.shape[0], u = t.shape[2];
    if (ns) {
      ns->push_back(n);
      nc->push_back(u);
    }
    std::vector<Matrix> slices(static_cast<std::size_t>(u), Matrix(n, n));
    for (int sp = 0; sp < n; ++sp)
      for (int s = 0; s < n; ++s)
        for (int a = 0; a < u; ++a)
          slices[static_cast<std::size_t>(a)](sp, s) =
              t.data[static_cast<std::size_t>((sp * n + s) * u + a)];
    out.push_back(std::move(slices));
  }
  return out;
}

std::vector<Matrix> parse_A(const json& j, const char* name, const std::vector<int>& ns,
                            std::vector<int>* num_obs) {
  if (!j.is_array() || j.empty()) fail(name, "expected a non-empty list, one tensor per modality");
  std::vector<Matrix> out;
  for (std::size_t m = 0; m < j.size(); ++m) {
    const std::string path = std::string(name) + idx(m);
    Tensor t = tensor(j[m], path);
    const std::vector<int> states(t.shape.begin() + 1, t.shape.end());
    if (states != ns)
      fail(path, "shape " + shape_text(t.shape) + " does not match [num_obs] + the state factors " +
                     shape_text(ns) + " of B");
    if (num_obs) num_obs->push_back(t.shape[0]);
    const auto S = static_cast<Eigen::Index>(joint_size(ns));
    Matrix a(t.shape[0], S);
    for (int o = 0; o < t.shape[0]; ++o)
      for (Eigen::Index x = 0; x < S; ++x) a(o, x) = t.data[static_cast<std::size_t>(o * S + x)];
    out.push_back(std::move(a));
  }
  return out;
}

std::vector<Vector> parse_vectors(const json& j, const char* name) {
  if (!j.is_array()) fail(name, "expected a list, one vector per factor");
  std::vector<Vector> out;
  for (std::size_t f = 0; f < j.size(); ++f) {
    const std::string path = std::string(name) + idx(f);
    Tensor t = tensor(j[f], path);
    if (t.shape.size() != 1) fail(path, "expected a vector, got shape " + shape_text(t.shape));
    out.push_back(Eigen::Map<Vector>(t.data.data(), static_cast<Eigen::Index>(t.data.size())));
  }
  return out;
}

bool flag(const json& p, const char* key, bool dflt) {
  if (!p.contains(key)) return dflt;
  if (!p[key].is_boolean()) fail(std::string("params.") + key, "expected true or false");
  return p[key].get<bool>();
}

double real(const json& p, const char* key, double dflt) {
  if (!p.contains(key)) return dflt;
  if (!p[key].is_number()) fail(std::string("params.") + key, "expected a number");
  return p[key].get<double>();
}

std::string choice(const json& p, const char* key, const std::string& dflt,
                   std::initializer_list<const char*> allowed) {
  if (!p.contains(key)) return dflt;
  const std::string path = std::string("params.") + key;
  if (!p[key].is_string()) fail(path, "expected a string");
  const auto v = p[key].get<std::string>();
  std::string names;
  for (const char* a : allowed) {
    if (v == a) return v;
    names += std::string(names.empty() ? "" : ", ") + a;
  }
  fail(path, "unknown value \"" + v + "\" (expected one of " + names + ")");
}

Params parse_params(const json& doc) {
  Params p;
  if (!doc.contains("params") || doc["params"].is_null()) return p;
  const json& j = doc["params"];
  if (!j.is_object()) fail("params", "expected an object");
  static const std::set<std::string> known{"policy_len",
                                           "gamma",
                                           "alpha",
                                           "use_utility",
                                           "use_states_info_gain",
                                           "use_param_info_gain",
                                           "info_gain",
                                           "action_selection",
                                           "sampling_mode",
                                           "num_iter",
                                           "dF",
                                           "dF_tol",
                                           "lr_pA",
                                           "lr_pB",
                                           "lr_pD",
                                           "seed"};
  for (const auto& [key, value] : j.items())
    if (!known.count(key)) fail("params." + key, "unknown parameter");
  if (j.contains("policy_len")) p.policy_len = integer(j["policy_len"], "params.policy_len");
  if (j.contains("num_iter")) p.num_iter = integer(j["num_iter"], "params.num_iter");
  if (j.contains("seed")) {
    if (!j["seed"].is_number_unsigned()) fail("params.seed", "expected a non-negative integer");
    p.seed = j["seed"].get<std::uint64_t>();
  }
  p.gamma = real(j, "gamma", p.gamma);
  p.alpha = real(j, "alpha", p.alpha);
  p.dF = real(j, "dF", p.dF);
  p.dF_tol = real(j, "dF_tol", p.dF_tol);
  p.lr_pA = real(j, "lr_pA", p.lr_pA);
  p.lr_pB = real(j, "lr_pB", p.lr_pB);
  p.lr_pD = real(j, "lr_pD", p.lr_pD);
  p.use_utility = flag(j, "use_utility", p.use_utility);
  p.use_states_info_gain = flag(j, "use_states_info_gain", p.use_states_info_gain);
  p.use_param_info_gain = flag(j, "use_param_info_gain", p.use_param_info_gain);
  p.info_gain = choice(j, "info_gain", "joint", {"joint", "per_modality"}) == "joint"
                    ? InfoGain::Joint
                    : InfoGain::PerModality;
  p.action_selection = choice(j, "action_selection", "deterministic",
                              {"deterministic", "stochastic"}) == "deterministic"
                           ? ActionSelection::Deterministic
                           : ActionSelection::Stochastic;
  p.sampling_mode = choice(j, "sampling_mode", "marginal", {"marginal", "full"}) == "marginal"
                        ? SamplingMode::Marginal
                        : SamplingMode::Full;
  return p;
}

bool present(const json& doc, const char* key) {
  return doc.contains(key) && !doc[key].is_null();
}

}  // namespace

ModelFile parse_model(const json& doc) {
  if (!doc.is_object()) fail("(document)", "expected a JSON object with A, B, ... keys");
  static const std::set<std::string> known{
      "A",    "B", "C", "D", "E", "pA", "pB", "pD", "policies", "params", "obs", "actions_taken",
      "learn"};
  for (const auto& [key, value] : doc.items())
    if (!known.count(key)) fail(key, "unknown key");
  if (!present(doc, "B")) fail("B", "is required");
  if (!present(doc, "A")) fail("A", "is required");
  ModelFile file;
  GenerativeModel& m = file.model;
  m.B = parse_B(doc["B"], "B", &m.num_states, &m.num_controls);
  m.A = parse_A(doc["A"], "A", m.num_states, &m.num_obs);
  if (present(doc, "C")) {
    const json& c = list(doc, "C");
    for (std::size_t k = 0; k < c.size(); ++k) {
      const std::string path = "C" + idx(k);
      Tensor t = tensor(c[k], path);
      if (t.shape.size() > 2)
        fail(path, "expected [num_obs] or [num_obs][T], got shape " + shape_text(t.shape));
      const int rows = t.shape[0], cols = t.shape.size() == 2 ? t.shape[1] : 1;
      Matrix cm(rows, cols);
      for (int r = 0; r < rows; ++r)
        for (int q = 0; q < cols; ++q) cm(r, q) = t.data[static_cast<std::size_t>(r * cols + q)];
      m.C.push_back(std::move(cm));
    }
    if (m.C.empty()) fail("C", "is empty");
  }
  if (present(doc, "D")) m.D = parse_vectors(doc["D"], "D");
  if (present(doc, "E")) {
    Tensor t = tensor(doc["E"], "E");
    if (t.shape.size() != 1)
      fail("E", "expected a vector over policies, got shape " + shape_text(t.shape));
    m.E = Eigen::Map<Vector>(t.data.data(), static_cast<Eigen::Index>(t.data.size()));
  }
  if (present(doc, "pA")) m.pA = parse_A(doc["pA"], "pA", m.num_states, nullptr);
  if (present(doc, "pB")) {
    std::vector<int> ns, nc;
    m.pB = parse_B(doc["pB"], "pB", &ns, &nc);
    if (ns != m.num_states || nc != m.num_controls) fail("pB", "shape does not match B");
  }
  if (present(doc, "pD")) m.pD = parse_vectors(doc["pD"], "pD");
  if (m.pA)
    for (std::size_t k = 0; k < m.pA->size() && k < m.num_obs.size(); ++k)
      if ((*m.pA)[k].rows() != m.num_obs[k]) fail("pA" + idx(k), "shape does not match A");
  file.params = parse_params(doc);
  check_model_size(m, file.params, !present(doc, "policies"));
  if (present(doc, "policies")) {
    const json& p = doc["policies"];
    if (!p.is_array()) fail("policies", "expected [policy][step][factor] action indices");
    std::vector<Policy> policies;
    for (std::size_t i = 0; i < p.size(); ++i)
      policies.push_back(int_matrix(p[i], "policies" + idx(i)));
    file.policies = std::move(policies);
  }
  if (!present(doc, "obs")) fail("obs", "is required ([step][modality] observation indices)");
  file.obs = int_matrix(doc["obs"], "obs");
  if (present(doc, "actions_taken"))
    file.actions_taken = int_matrix(doc["actions_taken"], "actions_taken");
  if (present(doc, "learn")) {
    const json& l = doc["learn"];
    if (!l.is_array()) fail("learn", "expected a list such as [\"A\", \"B\"]");
    for (std::size_t i = 0; i < l.size(); ++i) {
      const std::string v = l[i].is_string() ? l[i].get<std::string>() : "";
      if (v == "A")
        file.learn.insert(Learn::A);
      else if (v == "B")
        file.learn.insert(Learn::B);
      else if (v == "D")
        file.learn.insert(Learn::D);
      else
        fail("learn" + idx(i), "expected \"A\", \"B\" or \"D\"");
    }
  }
  // Validation of the numbers happens where the policy count is known.
  std::vector<Policy> policies =
      file.policies ? *file.policies
                    : (file.params.policy_len >= 1
                           ? construct_policies(m.num_controls, file.params.policy_len)
                           : std::vector<Policy>{});
  if (file.policies) {
    validate_policies(m, policies);
    file.params.policy_len = static_cast<int>(policies.front().size());
  }
  complete_and_validate(m, file.params, policies.size());
  for (std::size_t t = 0; t < file.obs.size(); ++t) {
    if (file.obs[t].size() != m.num_modalities())
      fail("obs" + idx(t), "has " + std::to_string(file.obs[t].size()) +
                               " observations, expected one per modality (" +
                               std::to_string(m.num_modalities()) + ")");
    for (std::size_t k = 0; k < file.obs[t].size(); ++k)
      if (file.obs[t][k] < 0 || file.obs[t][k] >= m.num_obs[k])
        fail("obs" + idx(t) + idx(k), "outcome " + std::to_string(file.obs[t][k]) +
                                          " out of range (modality has " +
                                          std::to_string(m.num_obs[k]) + " outcomes)");
  }
  if (file.actions_taken) {
    if (file.actions_taken->size() < file.obs.size())
      fail("actions_taken", "has " + std::to_string(file.actions_taken->size()) +
                                " steps, fewer than obs (" + std::to_string(file.obs.size()) + ")");
    for (std::size_t t = 0; t < file.actions_taken->size(); ++t) {
      const auto& a = (*file.actions_taken)[t];
      if (a.size() != m.num_factors())
        fail("actions_taken" + idx(t),
             "expected one action per factor (" + std::to_string(m.num_factors()) + ")");
      for (std::size_t f = 0; f < a.size(); ++f)
        if (a[f] < 0 || a[f] >= m.num_controls[f])
          fail("actions_taken" + idx(t) + idx(f),
               "action " + std::to_string(a[f]) + " out of range (factor has " +
                   std::to_string(m.num_controls[f]) + " controls)");
    }
  }
  if (file.learn.count(Learn::A) && !m.pA) fail("learn", "\"A\" needs pA");
  if (file.learn.count(Learn::B) && !m.pB) fail("learn", "\"B\" needs pB");
  if (file.learn.count(Learn::D) && !m.pD) fail("learn", "\"D\" needs pD");
  return file;
}

namespace {

constexpr std::size_t kMaxModelBytes = std::size_t{64} << 20;

// nlohmann's DOM builder, but a syntax error or a number out of double range ("1e999") is
// reported with its line and column: nlohmann's own out_of_range error carries no position.
class LocatingParser : public nlohmann::json_sax<json> {
 public:
  LocatingParser(json& result, const std::string& text, std::string file)
      : dom_(result, false), text_(text), file_(std::move(file)) {}

  bool null() override { return dom_.null(); }
  bool boolean(bool v) override { return dom_.boolean(v); }
  bool number_integer(number_integer_t v) override { return dom_.number_integer(v); }
  bool number_unsigned(number_unsigned_t v) override { return dom_.number_unsigned(v); }
  bool number_float(number_float_t v, const string_t& s) override {
    return dom_.number_float(v, s);
  }
  bool string(string_t& v) override { return dom_.string(v); }
  bool binary(binary_t& v) override { return dom_.binary(v); }
  bool start_object(std::size_t n) override { return dom_.start_object(n); }
  bool key(string_t& v) override { return dom_.key(v); }
  bool end_object() override { return dom_.end_object(); }
  bool start_array(std::size_t n) override { return dom_.start_array(n); }
  bool end_array() override { return dom_.end_array(); }

  bool parse_error(std::size_t position, const std::string& token,
                   const nlohmann::detail::exception& e) override {
    // what() is "[json.exception.parse_error.101] parse error at line L, column C: WHAT" or
    // "[json.exception.out_of_range.406] number overflow parsing '1e999'" (no place).
    std::string what = e.what();
    if (const auto bracket = what.find("] "); bracket != std::string::npos)
      what.erase(0, bracket + 2);
    int line = 1, column = 1;
    if (std::sscanf(what.c_str(), "parse error at line %d, column %d", &line, &column) == 2) {
      if (const auto colon = what.find(": "); colon != std::string::npos) what.erase(0, colon + 2);
    } else {
      // `position` is the byte offset after the offending token (a number): its start.
      const std::size_t start = position >= token.size() ? position - token.size() : 0;
      for (std::size_t i = 0; i < start && i < text_.size(); ++i) {
        if (text_[i] == '\n') {
          ++line;
          column = 1;
        } else {
          ++column;
        }
      }
    }
    throw ModelError(file_ + ":" + std::to_string(line) + ":" + std::to_string(column) + ": " +
                         airet::shortened(what, 200),
                     airet::SourceLocation{file_, line, column});
  }

 private:
  nlohmann::detail::json_sax_dom_parser<json> dom_;
  const std::string& text_;
  std::string file_;
};

}  // namespace

ModelFile load_model_file(const std::string& path) {
  const airet::BoundedRead read = airet::read_bounded(path, kMaxModelBytes);
  if (!read.opened)
    throw ModelError(path + ": cannot open the model file", airet::SourceLocation{path, 0, 0});
  if (read.too_big)
    throw ModelError(path + ": the file is larger than a model file may be (" +
                         airet::byte_count(kMaxModelBytes) + "); refused before reading it",
                     airet::SourceLocation{path, 0, 0});
  json doc;
  LocatingParser parser(doc, read.text, path);
  (void)json::sax_parse(read.text, &parser);
  try {
    return parse_model(doc);
  } catch (const ModelError& e) {
    throw ModelError(path + ": " + e.what(), airet::SourceLocation{path, 0, 0});
  }
}

RunResult run(const ModelFile& file) {
  Agent agent(file.model, file.params, file.policies, file.learn);
  RunResult out;
  out.policies = agent.policies();
  for (std::size_t t = 0; t < file.obs.size(); ++t) {
    out.steps.push_back(agent.step(file.obs[t]));
    if (file.actions_taken) agent.set_action((*file.actions_taken)[t]);
    out.actions_taken.push_back(*agent.last_action());
  }
  return out;
}

nlohmann::json to_json(const RunResult& result) {
  auto vec = [](const Vector& v) { return std::vector<double>(v.data(), v.data() + v.size()); };
  auto vecs = [&](const std::vector<Vector>& vs) {
    json a = json::array();
    for (const auto& v : vs) a.push_back(vec(v));
    return a;
  };
  json doc;
  doc["policies"] = result.policies;
  doc["steps"] = json::array();
  for (std::size_t t = 0; t < result.steps.size(); ++t) {
    const StepResult& s = result.steps[t];
    doc["steps"].push_back({{"qs", vecs(s.qs)},
                            {"fpi_iterations", s.fpi_iterations},
                            {"neg_efe", vec(s.posterior.neg_efe)},
                            {"q_pi", vec(s.posterior.q_pi)},
                            {"action_marginals", vecs(s.choice.action_marginals)},
                            {"p_actions", vecs(s.choice.p_actions)},
                            {"p_policies", vec(s.choice.p_policies)},
                            {"action", s.choice.action},
                            {"action_taken", result.actions_taken[t]}});
  }
  return doc;
}

}  // namespace airet::inference
