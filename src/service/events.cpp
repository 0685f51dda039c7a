#include "airet/service/events.hpp"

#include <algorithm>

#include "airet/service/request.hpp"

namespace airet::service {

EventLog::EventLog(std::size_t capacity) : capacity_(std::max<std::size_t>(capacity, 1)) {}

std::uint64_t EventLog::publish(std::string type, const nlohmann::json& data) {
  return publish_text(std::move(type), json_text(data));
}

std::uint64_t EventLog::publish_text(std::string type, std::string data) {
  std::vector<Waker> wake;
  std::uint64_t id = 0;
  {
    std::lock_guard lock(mutex_);
    id = next_id_++;
    ring_.push_back(Event{id, std::move(type), std::move(data)});
    if (ring_.size() > capacity_) ring_.pop_front();
    if (!wakers_.empty()) wake.reserve(wakers_.size());
    for (const auto& [_, w] : wakers_) wake.push_back(w);
  }
  for (const auto& w : wake) w();
  return id;
}

std::vector<Event> EventLog::since(std::uint64_t after, std::size_t max, bool* gap) const {
  std::lock_guard lock(mutex_);
  std::vector<Event> out;
  if (gap != nullptr) *gap = !ring_.empty() && ring_.front().id > after + 1;
  if (ring_.empty() || ring_.back().id <= after) return out;
  // Ids are consecutive within the ring: index arithmetic, no search.
  const std::uint64_t first = ring_.front().id;
  std::size_t at = after + 1 > first ? static_cast<std::size_t>(after + 1 - first) : 0;
  for (; at < ring_.size() && out.size() < max; ++at) out.push_back(ring_[at]);
  return out;
}

std::uint64_t EventLog::last_id() const {
  std::lock_guard lock(mutex_);
  return next_id_ - 1;
}

std::uint64_t EventLog::subscribe(Waker waker) {
  std::lock_guard lock(mutex_);
  const auto id = next_subscription_++;
  wakers_.emplace(id, std::move(waker));
  return id;
}

void EventLog::unsubscribe(std::uint64_t subscription) {
  std::lock_guard lock(mutex_);
  wakers_.erase(subscription);
}

std::size_t EventLog::subscribers() const {
  std::lock_guard lock(mutex_);
  return wakers_.size();
}

}  // namespace airet::service
