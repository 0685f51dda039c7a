#pragma once
// Fault detection & isolation, as low-level controllers would report it: a component, what is
// wrong with it and how sure the detector is. The agent turns these into knowledge updates.
#include <string>
#include <vector>

#include "airet/vocabulary.hpp"

namespace airet::skills {

struct FaultSignal {
  std::string component;               // local name, e.g. "ServomotorLeftTiago1"
  FaultKind kind = FaultKind::failed;  // failed | overheated | recovered
  double confidence = 1.0;
  double time = 0;  // backend time of the report, seconds
};

// A fault signal as JSON: {"component", "kind", "confidence", "time"} (nlohmann::json's to_json
// hook, so `json j = signal;` works for any nlohmann::basic_json without this header needing it).
template <class Json>
void to_json(Json& j, const FaultSignal& signal) {
  j = Json{{"component", signal.component},
           {"kind", std::string(to_string(signal.kind))},
           {"confidence", signal.confidence},
           {"time", signal.time}};
}

class FaultSignalSource {
 public:
  virtual ~FaultSignalSource() = default;
  // Signals reported since the previous call, oldest first.
  virtual std::vector<FaultSignal> poll_fault_signals() = 0;
};

}  // namespace airet::skills
