#pragma once
// The request decoder of airetd: a request body (JSON) into a typed request, strictly. Malformed
// JSON, a body that is not an object, a missing or wrongly typed field and an unknown field are
// each a RequestError naming the field, never a crash. No knowledge is needed here (names are
// resolved by the service), so the decoder can be fuzzed on its own (fuzz/service).
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "airet/error.hpp"
#include "airet/vocabulary.hpp"

namespace airet::service {

// A bad request: `status` is the HTTP status it answers (400 malformed, 413 too large, 422 well
// formed but not acceptable); `field` the JSON member at fault ("" when the whole body is).
class RequestError : public airet::Error {
 public:
  RequestError(int status, std::string field, const std::string& message)
      : airet::Error(message, "request"), status_(status), field_(std::move(field)) {}
  [[nodiscard]] int status() const { return status_; }
  [[nodiscard]] const std::string& field() const { return field_; }

 private:
  int status_;
  std::string field_;
};

// A JSON document as text; bytes that are not UTF-8 (a name from a percent-escaped path such as
// %FF) are written as U+FFFD instead of throwing nlohmann's type_error 316, so an answer about a
// hostile name is still a 4xx, never a dead connection.
template <typename Json>
std::string json_text(const Json& doc) {
  return doc.dump(-1, ' ', false, Json::error_handler_t::replace);
}

// Names longer than this are refused before any lookup.
inline constexpr std::size_t kMaxNameBytes = 1024;

// POST /v1/reason: {"robot", "task": "pick"|"place"|"move", "object", "target"?}
struct ReasonRequest {
  std::string robot;
  Task task = Task::pick;  // pick | place | move
  std::string object;
  std::optional<std::string> target;
};
ReasonRequest decode_reason(std::string_view body);

// POST /v1/faults, /v1/repairs: {"component", "out_of_service"?: bool} (out_of_service: faults
// only; the component is known unusable rather than failed with its failedPriorPlan).
struct ComponentRequest {
  std::string component;
  bool out_of_service = false;
};
ComponentRequest decode_component(std::string_view body, bool allow_out_of_service);

// PUT /v1/knowledge/{individual}/{property}: {"value", "mode"?: "set"|"add"|"remove"}. A JSON
// number or boolean value is taken as its text, as `kb set` takes it from the command line.
struct ValueRequest {
  std::string value;
  std::string mode = "set";
};
ValueRequest decode_value(std::string_view body);

// POST /v1/aif/step: {"model": {...}, "observations": [[int ...] ...]?} — the model document
// `airet aif --model` reads (docs/inference.md, pymdp 0.0.7.1 conventions) and, when given, the
// observations (one list of modality outcomes per step) that replace the model's own "obs".
struct AifStepRequest {
  std::string model_json;  // the model document as JSON text (checked by the engine's reader)
  std::vector<std::vector<int>> observations;
};
inline constexpr std::size_t kMaxAifSteps = 1000;
AifStepRequest decode_aif_step(std::string_view body);

// One path segment decoded (%XX), refused when it is empty, too long or holds '/' or NUL.
std::string decode_path_segment(std::string_view segment, std::string_view what);

}  // namespace airet::service
