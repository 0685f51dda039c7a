#pragma once
// The live event log of airetd (GET /v1/events): decisions, fault reports, repairs, knowledge
// changes and mission progress, each with an increasing id, kept in a bounded ring so that a
// subscriber that reconnects with Last-Event-ID gets what it missed (as long as the ring still
// holds it). Thread-safe; publishing never blocks on a subscriber: it only calls their wakers,
// which must be cheap (airetd posts a wake-up to the stream's strand).
#include <cstddef>
#include <cstdint>
#include <deque>
#include <functional>
#include <map>
#include <mutex>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace airet::service {

struct Event {
  std::uint64_t id = 0;
  std::string type;  // "decision" | "fault" | "repair" | "knowledge" | "mission"
  std::string data;  // one line of JSON
};

class EventLog {
 public:
  explicit EventLog(std::size_t capacity = 8192);

  // Appends an event (the data gets no id: the SSE frame carries it) and wakes every subscriber.
  std::uint64_t publish(std::string type, const nlohmann::json& data);
  // The same with `data` already written as one line of JSON (airetd keeps a query's decision
  // written per knowledge version, so a repeated query does not build and write it again).
  std::uint64_t publish_text(std::string type, std::string data);

  // Events with an id above `after`, at most `max`. `gap` is set when some of the events after
  // `after` have already left the ring.
  std::vector<Event> since(std::uint64_t after, std::size_t max, bool* gap = nullptr) const;
  [[nodiscard]] std::uint64_t last_id() const;

  using Waker = std::function<void()>;
  std::uint64_t subscribe(Waker waker);
  void unsubscribe(std::uint64_t subscription);
  [[nodiscard]] std::size_t subscribers() const;

 private:
  mutable std::mutex mutex_;
  std::size_t capacity_;
  std::deque<Event> ring_;
  std::uint64_t next_id_ = 1;
  std::uint64_t next_subscription_ = 1;
  std::map<std::uint64_t, Waker> wakers_;
};

}  // namespace airet::service
