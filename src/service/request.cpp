// Strict decoding of airetd's request bodies (see request.hpp).
#include "airet/service/request.hpp"

#include <initializer_list>

#include <nlohmann/json.hpp>

namespace airet::service {

namespace {

using json = nlohmann::json;

json parse_object(std::string_view body, std::initializer_list<std::string_view> allowed) {
  json doc;
  try {
    doc = json::parse(body.begin(), body.end());
  } catch (const json::parse_error& e) {
    throw RequestError(400, "",
                       "the body is not valid JSON (byte " + std::to_string(e.byte) +
                           "): " + std::string(e.what()).substr(0, 200));
  } catch (const json::exception& e) {
    // A number beyond double's range (1e999) is nlohmann's out_of_range 406, not a parse_error.
    throw RequestError(400, "",
                       "the body is not valid JSON: " + std::string(e.what()).substr(0, 200));
  }
  if (!doc.is_object())
    throw RequestError(400, "",
                       std::string("the body must be a JSON object, not ") + doc.type_name());
  for (const auto& [key, value] : doc.items()) {
    bool known = false;
    for (auto a : allowed) known = known || key == a;
    if (!known) {
      std::string names;
      for (auto a : allowed) names += (names.empty() ? "" : ", ") + std::string(a);
      throw RequestError(400, key.substr(0, 100),
                         "unknown field '" + key.substr(0, 100) + "' (known: " + names + ")");
    }
  }
  return doc;
}

std::string name_field(const json& doc, const char* field, bool required) {
  const auto it = doc.find(field);
  if (it == doc.end() || (it->is_null() && !required)) {
    if (required) throw RequestError(400, field, std::string("missing field '") + field + "'");
    return {};
  }
  if (!it->is_string())
    throw RequestError(
        400, field, std::string("field '") + field + "' must be a string, not " + it->type_name());
  const auto& text = it->get_ref<const std::string&>();
  if (text.empty()) throw RequestError(400, field, std::string("field '") + field + "' is empty");
  if (text.size() > kMaxNameBytes)
    throw RequestError(400, field,
                       std::string("field '") + field + "' is longer than " +
                           std::to_string(kMaxNameBytes) + " bytes");
  return text;
}

}  // namespace

ReasonRequest decode_reason(std::string_view body) {
  const json doc = parse_object(body, {"robot", "task", "object", "target"});
  ReasonRequest r;
  r.robot = name_field(doc, "robot", true);
  const std::string task = name_field(doc, "task", true);
  const auto parsed = from_string<Task>(task);
  if (!parsed || *parsed == Task::idle)
    throw RequestError(
        400, "task", "field 'task' must be pick, place or move, not '" + task.substr(0, 100) + "'");
  r.task = *parsed;
  r.object = name_field(doc, "object", true);
  if (auto target = name_field(doc, "target", false); !target.empty()) r.target = target;
  return r;
}

ComponentRequest decode_component(std::string_view body, bool allow_out_of_service) {
  const json doc = allow_out_of_service ? parse_object(body, {"component", "out_of_service"})
                                        : parse_object(body, {"component"});
  ComponentRequest r;
  r.component = name_field(doc, "component", true);
  if (const auto it = doc.find("out_of_service"); it != doc.end()) {
    if (!it->is_boolean())
      throw RequestError(
          400, "out_of_service",
          std::string("field 'out_of_service' must be a boolean, not ") + it->type_name());
    r.out_of_service = it->get<bool>();
  }
  return r;
}

ValueRequest decode_value(std::string_view body) {
  const json doc = parse_object(body, {"value", "mode"});
  ValueRequest r;
  const auto it = doc.find("value");
  if (it == doc.end()) throw RequestError(400, "value", "missing field 'value'");
  if (it->is_string())
    r.value = it->get<std::string>();
  else if (it->is_number_integer() || it->is_number_unsigned() || it->is_boolean())
    r.value = it->dump();
  else if (it->is_number_float())
    r.value = it->dump();  // nlohmann writes the shortest text that reads back exactly
  else
    throw RequestError(
        400, "value",
        std::string("field 'value' must be a string, number or boolean, not ") + it->type_name());
  if (r.value.empty()) throw RequestError(400, "value", "field 'value' is empty");
  if (r.value.size() > kMaxNameBytes)
    throw RequestError(400, "value",
                       "field 'value' is longer than " + std::to_string(kMaxNameBytes) + " bytes");
  if (doc.contains("mode")) {
    r.mode = name_field(doc, "mode", true);
    if (r.mode != "set" && r.mode != "add" && r.mode != "remove")
      throw RequestError(
          400, "mode",
          "field 'mode' must be set, add or remove, not '" + r.mode.substr(0, 100) + "'");
  }
  return r;
}

AifStepRequest decode_aif_step(std::string_view body) {
  const json doc = parse_object(body, {"model", "observations"});
  AifStepRequest r;
  const auto model = doc.find("model");
  if (model == doc.end()) throw RequestError(400, "model", "missing field 'model'");
  if (!model->is_object())
    throw RequestError(400, "model",
                       std::string("field 'model' must be an object (the model document), not ") +
                           model->type_name());
  r.model_json = json_text(*model);
  if (const auto obs = doc.find("observations"); obs != doc.end()) {
    if (!obs->is_array())
      throw RequestError(400, "observations", "field 'observations' must be an array of arrays");
    if (obs->size() > kMaxAifSteps)
      throw RequestError(400, "observations",
                         "at most " + std::to_string(kMaxAifSteps) + " steps per request");
    for (const auto& step : *obs) {
      if (!step.is_array())
        throw RequestError(400, "observations",
                           "field 'observations' must be an array of arrays of integers");
      std::vector<int> outcomes;
      for (const auto& o : step) {
        if (!o.is_number_integer() || o.get<long long>() < 0 || o.get<long long>() > 1'000'000)
          throw RequestError(400, "observations",
                             "every observation must be an integer outcome index in 0..1000000");
        outcomes.push_back(o.get<int>());
      }
      r.observations.push_back(std::move(outcomes));
    }
  }
  return r;
}

std::string decode_path_segment(std::string_view segment, std::string_view what) {
  std::string out;
  for (std::size_t i = 0; i < segment.size(); ++i) {
    char c = segment[i];
    if (c == '%') {
      auto hex = [&](std::size_t at) -> int {
        if (at >= segment.size()) return -1;
        const char h = segment[at];
        if (h >= '0' && h <= '9') return h - '0';
        if (h >= 'a' && h <= 'f') return h - 'a' + 10;
        if (h >= 'A' && h <= 'F') return h - 'A' + 10;
        return -1;
      };
      const int hi = hex(i + 1), lo = hex(i + 2);
      if (hi < 0 || lo < 0)
        throw RequestError(400, std::string(what),
                           "bad percent-escape in the " + std::string(what) + " of the path");
      c = static_cast<char>(hi * 16 + lo);
      i += 2;
    }
    if (c == '/' || c == '\0')
      throw RequestError(400, std::string(what),
                         "the " + std::string(what) + " in the path holds '/' or NUL");
    out += c;
  }
  if (out.empty())
    throw RequestError(400, std::string(what),
                       "the " + std::string(what) + " in the path is empty");
  if (out.size() > kMaxNameBytes)
    throw RequestError(400, std::string(what), "the " + std::string(what) + " is too long");
  return out;
}

}  // namespace airet::service
