#include "airet/bt/blackboard.hpp"

#include <algorithm>

namespace airet::bt {

std::string PortInfo::typeName() const {
  return airet::bt::typeName(type_);
}

Any PortInfo::parseString(std::string_view text) const {
  if (converter_) return converter_(text);
  return Any(std::string(text));
}

Blackboard::Ptr Blackboard::create(const Ptr& parent) {
  Ptr bb(new Blackboard());
  bb->parent_ = parent;
  return bb;
}

Blackboard::Ptr Blackboard::rootBlackboard() {
  Ptr bb = shared_from_this();
  while (auto p = bb->parent()) bb = p;
  return bb;
}

void Blackboard::addSubtreeRemapping(const std::string& internal, const std::string& external) {
  std::scoped_lock lock(mutex_);
  internal_to_external_[internal] = external;
}

static bool isPrivateKey(const std::string& key) {
  return !key.empty() && key[0] == '_';
}

std::shared_ptr<Blackboard::Entry> Blackboard::getEntry(const std::string& key) {
  if (!key.empty() && key[0] == '@') return rootBlackboard()->getEntry(key.substr(1));
  std::unique_lock lock(mutex_);
  if (auto it = storage_.find(key); it != storage_.end()) return it->second;
  if (auto p = parent()) {
    if (auto r = internal_to_external_.find(key); r != internal_to_external_.end()) {
      const std::string external = r->second;
      lock.unlock();
      return p->getEntry(external);
    }
    if (autoremapping_ && !isPrivateKey(key)) {
      lock.unlock();
      return p->getEntry(key);
    }
  }
  return nullptr;
}

const PortInfo* Blackboard::entryInfo(const std::string& key) {
  auto entry = getEntry(key);
  return entry ? &entry->info : nullptr;
}

std::shared_ptr<Blackboard::Entry> Blackboard::createEntry(const std::string& key,
                                                           const PortInfo& info) {
  if (!key.empty() && key[0] == '@') return rootBlackboard()->createEntryImpl(key.substr(1), info);
  return createEntryImpl(key, info);
}

std::shared_ptr<Blackboard::Entry> Blackboard::createEntryImpl(const std::string& key,
                                                               const PortInfo& info) {
  std::unique_lock lock(mutex_);
  if (auto it = storage_.find(key); it != storage_.end()) {
    std::scoped_lock entry_lock(it->second->mutex);
    const auto& prev = it->second->info;
    if (prev.type() != info.type() && prev.isStronglyTyped() && info.isStronglyTyped())
      throw LogicError("Blackboard entry [" + key +
                       "]: once declared, the type of a port shall not change. Previously "
                       "declared type [" +
                       prev.typeName() + "], current type [" + info.typeName() + "]");
    return it->second;
  }
  if (auto r = internal_to_external_.find(key); r != internal_to_external_.end()) {
    const std::string external = r->second;
    auto p = parent();
    if (!p) throw RuntimeError("Missing parent blackboard");
    lock.unlock();
    return p->createEntryImpl(external, info);
  }
  if (autoremapping_ && !isPrivateKey(key)) {
    auto p = parent();
    if (!p) throw RuntimeError("Missing parent blackboard");
    lock.unlock();
    return p->createEntryImpl(key, info);
  }
  auto entry = std::make_shared<Entry>(info);
  entry->value = Any(info.type());
  storage_[key] = entry;
  return entry;
}

void Blackboard::setAny(const std::string& key, const Any& value, bool raw_any,
                        const PortInfo* new_info) {
  if (!key.empty() && key[0] == '@') {
    rootBlackboard()->setAny(key.substr(1), value, raw_any, new_info);
    return;
  }
  std::shared_ptr<Entry> local;
  {
    std::scoped_lock lock(mutex_);
    if (auto it = storage_.find(key); it != storage_.end()) local = it->second;
  }
  if (!local) {
    PortInfo info = new_info ? *new_info
                             : (value.isString() || value.empty()
                                    ? PortInfo(PortDirection::INOUT)
                                    : PortInfo(PortDirection::INOUT, value.type()));
    auto entry = createEntryImpl(key, info);
    std::scoped_lock entry_lock(entry->mutex);
    // An entry found through remapping may already be typed: keep its type.
    if (!entry->value.empty() && entry->info.isStronglyTyped() && !raw_any &&
        entry->value.type() != value.type()) {
      Any converted = value;
      if (value.isString() && entry->info.converter())
        converted = entry->info.parseString(value.cast<std::string>());
      converted.copyInto(entry->value);
    } else if (entry->value.empty() && entry->info.isStronglyTyped() && value.isString() &&
               entry->info.type() != typeid(std::string) && entry->info.converter()) {
      entry->value = entry->info.parseString(value.cast<std::string>());
    } else {
      entry->value = value;
    }
    entry->sequence_id++;
    entry->stamp = std::chrono::steady_clock::now().time_since_epoch();
    return;
  }
  Entry& entry = *local;
  std::scoped_lock entry_lock(entry.mutex);
  if (!entry.info.isStronglyTyped()) {
    if (new_info) entry.info = *new_info;
    entry.value = value;
    entry.sequence_id++;
    entry.stamp = std::chrono::steady_clock::now().time_since_epoch();
    return;
  }
  Any new_value = value;
  const std::type_index previous_type = entry.info.type();
  if (previous_type != value.type() && !raw_any) {
    bool mismatching = true;
    if (value.isString() && entry.info.converter()) {
      try {
        new_value = entry.info.parseString(value.cast<std::string>());
        mismatching = false;
      } catch (const std::exception&) {
      }
    }
    if (mismatching && value.isNumber()) {
      Any probe = entry.value.empty() ? Any() : entry.value;
      if (!probe.empty() && probe.isNumber()) {
        try {
          value.copyInto(probe);
          mismatching = false;
        } catch (const std::exception&) {
        }
      } else if (probe.empty()) {
        mismatching = !(previous_type == typeid(int) || previous_type == typeid(double) ||
                        previous_type == typeid(int64_t) || previous_type == typeid(uint64_t) ||
                        previous_type == typeid(unsigned) || previous_type == typeid(float));
      }
    }
    if (mismatching)
      throw LogicError("Blackboard::set(" + key +
                       "): once declared, the type of a port shall not change. Previously "
                       "declared type [" +
                       entry.info.typeName() + "], current type [" + typeName(value.type()) + "]");
  }
  if (raw_any || entry.value.empty())
    entry.value = new_value;
  else
    new_value.copyInto(entry.value);
  entry.sequence_id++;
  entry.stamp = std::chrono::steady_clock::now().time_since_epoch();
}

Any Blackboard::getAny(const std::string& key) {
  auto entry = getEntry(key);
  if (!entry) return {};
  std::scoped_lock lock(entry->mutex);
  return entry->value;
}

void Blackboard::unset(const std::string& key) {
  if (!key.empty() && key[0] == '@') {
    rootBlackboard()->unset(key.substr(1));
    return;
  }
  std::unique_lock lock(mutex_);
  if (storage_.erase(key)) return;
  if (auto r = internal_to_external_.find(key); r != internal_to_external_.end()) {
    const std::string external = r->second;
    lock.unlock();
    if (auto p = parent()) p->unset(external);
    return;
  }
  if (autoremapping_ && !isPrivateKey(key)) {
    lock.unlock();
    if (auto p = parent()) p->unset(key);
  }
}

std::vector<std::string> Blackboard::getKeys() const {
  std::scoped_lock lock(mutex_);
  std::vector<std::string> keys;
  for (const auto& [k, v] : storage_) keys.push_back(k);
  std::sort(keys.begin(), keys.end());
  return keys;
}

}  // namespace airet::bt
