#pragma once
// Fault detection & isolation, as low-level controllers would report it: a component, what is
// wrong with it and how sure the detector is. The agent turns these into knowledge updates.
#include <string>
#include <vector>

namespace airet::skills {

struct FaultSignal {
  std::string component;  // local name, e.g. "ServomotorLeftTiago1"
  std::string kind;       // "failed" | "overheated" | "recovered"
  double confidence = 1.0;
  double time = 0;  // backend time of the report, seconds
};

class FaultSignalSource {
 public:
  virtual ~FaultSignalSource() = default;
  // Signals reported since the previous call, oldest first.
  virtual std::vector<FaultSignal> poll_fault_signals() = 0;
};

}  // namespace airet::skills
