#pragma once
// Ports (typed, with defaults and a string converter) and the blackboard they point into.
// Blackboards nest: a SubTree gets a child blackboard whose keys are remapped to its parent's
// (explicitly, or all of them with _autoremap); "@key" always means the root blackboard.
#include <chrono>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <unordered_map>
#include <vector>

#include "airet/bt/types.hpp"

namespace airet::bt {

class PortInfo {
 public:
  using Converter = std::function<Any(std::string_view)>;
  explicit PortInfo(PortDirection direction = PortDirection::INOUT,
                    std::type_index type = typeid(AnyTypeAllowed), Converter converter = {})
      : direction_(direction), type_(type), converter_(std::move(converter)) {}

  PortDirection direction() const { return direction_; }
  std::type_index type() const { return type_; }
  std::string typeName() const;
  bool isStronglyTyped() const { return type_ != typeid(AnyTypeAllowed) && type_ != typeid(Any); }
  const Converter& converter() const { return converter_; }
  // Converts a literal to this port's type (a string Any when the port is untyped).
  Any parseString(std::string_view text) const;

  const std::string& description() const { return description_; }
  void setDescription(std::string d) { description_ = std::move(d); }
  const std::string& defaultValueString() const { return default_string_; }
  bool hasDefault() const { return has_default_; }
  void setDefault(std::string text) {
    default_string_ = std::move(text);
    has_default_ = true;
  }

 private:
  PortDirection direction_;
  std::type_index type_;
  Converter converter_;
  std::string description_;
  std::string default_string_;
  bool has_default_ = false;
};

using PortsList = std::map<std::string, PortInfo>;

namespace detail {
template <class T>
PortInfo::Converter makeConverter() {
  if constexpr (std::is_same_v<T, AnyTypeAllowed> || std::is_same_v<T, Any>) {
    return {};
  } else {
    return [](std::string_view text) { return Any(convertFromString<T>(text)); };
  }
}
template <class T>
std::pair<std::string, PortInfo> makePort(PortDirection dir, std::string name,
                                          std::string description) {
  PortInfo info(dir, typeid(T), makeConverter<T>());
  info.setDescription(std::move(description));
  return {std::move(name), std::move(info)};
}
}  // namespace detail

template <class T = AnyTypeAllowed>
std::pair<std::string, PortInfo> InputPort(std::string name, std::string description = {}) {
  return detail::makePort<T>(PortDirection::INPUT, std::move(name), std::move(description));
}
template <class T>
std::pair<std::string, PortInfo> InputPort(std::string name, const T& default_value,
                                           std::string description) {
  auto port = detail::makePort<T>(PortDirection::INPUT, std::move(name), std::move(description));
  port.second.setDefault(toStr(default_value));
  return port;
}
template <class T = AnyTypeAllowed>
std::pair<std::string, PortInfo> OutputPort(std::string name, std::string description = {}) {
  return detail::makePort<T>(PortDirection::OUTPUT, std::move(name), std::move(description));
}
// An output port whose default target is a blackboard key, e.g. "{result}".
template <class T = AnyTypeAllowed>
std::pair<std::string, PortInfo> OutputPort(std::string name, std::string default_key,
                                            std::string description) {
  auto port = detail::makePort<T>(PortDirection::OUTPUT, std::move(name), std::move(description));
  port.second.setDefault(std::move(default_key));
  return port;
}
template <class T = AnyTypeAllowed>
std::pair<std::string, PortInfo> BidirectionalPort(std::string name, std::string description = {}) {
  return detail::makePort<T>(PortDirection::INOUT, std::move(name), std::move(description));
}

class Blackboard : public std::enable_shared_from_this<Blackboard> {
 public:
  using Ptr = std::shared_ptr<Blackboard>;
  // One value. Its own mutex guards value, info, sequence_id and stamp, as BT.CPP's
  // entry_mutex: a SubTree writing through a remapped key and a reader of the parent blackboard
  // (a logger, Groot2's 'B' request) reach the same entry through different blackboards, so a
  // blackboard's mutex (which only guards its map of keys) cannot serialise them.
  struct Entry {
    Any value;
    PortInfo info;
    uint64_t sequence_id = 0;
    std::chrono::steady_clock::duration stamp{};
    mutable std::mutex mutex;
    explicit Entry(PortInfo i) : info(std::move(i)) {}
  };

  static Ptr create(const Ptr& parent = nullptr);

  // The entry behind `key` (following remapping and "@"), or nullptr.
  std::shared_ptr<Entry> getEntry(const std::string& key);
  const PortInfo* entryInfo(const std::string& key);
  // Creates the entry (where remapping sends it) unless it exists; type changes are errors.
  std::shared_ptr<Entry> createEntry(const std::string& key, const PortInfo& info);

  // Writes `value`, creating the entry if needed; an existing typed entry keeps its type.
  template <class T>
  void set(const std::string& key, const T& value) {
    if constexpr (std::is_same_v<T, Any>) {
      setAny(key, value, true, nullptr);
    } else if constexpr (std::is_convertible_v<const T&, std::string_view> &&
                         !std::is_same_v<T, std::string>) {
      setAny(key, Any(std::string(std::string_view(value))), false, nullptr);
    } else {
      PortInfo info(PortDirection::INOUT, typeid(T), detail::makeConverter<T>());
      if constexpr (std::is_same_v<T, std::string>) info = PortInfo(PortDirection::INOUT);
      setAny(key, Any(value), false, &info);
    }
  }
  // Value of `key` converted to T; empty Expected if missing, empty or not convertible.
  template <class T>
  Expected<T> get(const std::string& key) {
    auto entry = getEntry(key);
    if (!entry) return Expected<T>::failure("blackboard entry [" + key + "] not found");
    std::scoped_lock lock(entry->mutex);
    if (entry->value.empty())
      return Expected<T>::failure("blackboard entry [" + key + "] has no value");
    return entry->value.tryCast<T>();
  }
  Any getAny(const std::string& key);
  void unset(const std::string& key);
  std::vector<std::string> getKeys() const;  // local keys, sorted

  void addSubtreeRemapping(const std::string& internal, const std::string& external);
  void enableAutoRemapping(bool enable) { autoremapping_ = enable; }
  bool autoRemapping() const { return autoremapping_; }
  Ptr parent() const { return parent_.lock(); }
  Ptr rootBlackboard();

  // Low level write used by set<T>() and the scripting language.
  void setAny(const std::string& key, const Any& value, bool raw_any, const PortInfo* new_info);

 private:
  Blackboard() = default;
  std::shared_ptr<Entry> createEntryImpl(const std::string& key, const PortInfo& info);
  mutable std::recursive_mutex mutex_;  // storage_ and the remapping; values: Entry::mutex
  std::unordered_map<std::string, std::shared_ptr<Entry>> storage_;
  std::weak_ptr<Blackboard> parent_;
  std::unordered_map<std::string, std::string> internal_to_external_;
  bool autoremapping_ = false;
};

}  // namespace airet::bt
