#include "actions/set_blackboard_node.hpp"

namespace airet::bt {

NodeStatus SetBlackboardNode::tick() {
  // output_key is read like any input: "{k}" names the entry that holds the key (indirect).
  std::string key;
  if (!getInput("output_key", key) || key.empty()) throw RuntimeError("missing port [output_key]");
  std::string_view stripped;
  const std::string value_text = getRawPortValue("value");
  auto& bb = *config().blackboard;
  auto dst = bb.getEntry(key);
  Any out;
  if (isBlackboardPointer(value_text, &stripped)) {
    auto src = bb.getEntry(std::string(stripped));
    if (!src) throw RuntimeError("Can't find the port referred by [value]");
    if (!dst) {
      PortInfo info;
      {
        std::scoped_lock lock(src->mutex);
        info = src->info;
      }
      dst = bb.createEntry(key, info);
    }
    std::scoped_lock lock(src->mutex);
    out = src->value;
  } else {
    out = Any(value_text);
  }
  if (out.empty()) return NodeStatus::FAILURE;
  const PortInfo dst_info = [&] {
    if (!dst) return PortInfo();
    std::scoped_lock lock(dst->mutex);
    return dst->info;
  }();
  if (dst && dst_info.type() != typeid(std::string) && dst_info.isStronglyTyped() &&
      out.isString()) {
    try {
      out = dst_info.parseString(out.cast<std::string>());
    } catch (const std::exception& e) {
      throw LogicError("Can't convert string [" + out.cast<std::string>() + "] to type [" +
                       dst_info.typeName() + "]: " + e.what());
    }
  }
  bb.set(key, out);
  return NodeStatus::SUCCESS;
}

}  // namespace airet::bt
