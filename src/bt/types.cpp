
#include <cstdio>
#include <cstdlib>
#include <memory>

#include "airet/bt/blackboard.hpp"
#include "demangle.hpp"

namespace airet::bt {

const char* toStr(NodeStatus status) {
  switch (status) {
    case NodeStatus::IDLE:
      return "IDLE";
    case NodeStatus::RUNNING:
      return "RUNNING";
    case NodeStatus::SUCCESS:
      return "SUCCESS";
    case NodeStatus::FAILURE:
      return "FAILURE";
    case NodeStatus::SKIPPED:
      return "SKIPPED";
  }
  return "UNDEFINED";
}

const char* toStr(NodeType type) {
  switch (type) {
    case NodeType::ACTION:
      return "Action";
    case NodeType::CONDITION:
      return "Condition";
    case NodeType::CONTROL:
      return "Control";
    case NodeType::DECORATOR:
      return "Decorator";
    case NodeType::SUBTREE:
      return "SubTree";
    case NodeType::UNDEFINED:
      break;
  }
  return "Undefined";
}

const char* toStr(PortDirection direction) {
  switch (direction) {
    case PortDirection::INPUT:
      return "Input";
    case PortDirection::OUTPUT:
      return "Output";
    case PortDirection::INOUT:
      return "InOut";
  }
  return "InOut";
}

std::vector<std::string_view> splitString(std::string_view text, char separator) {
  std::vector<std::string_view> parts;
  // As BT.CPP: "" gives no part and a trailing separator adds none.
  size_t start = 0;
  while (start < text.size()) {
    size_t end = text.find(separator, start);
    if (end == std::string_view::npos) end = text.size();
    parts.push_back(text.substr(start, end - start));
    start = end + 1;
  }
  return parts;
}

std::string trim(std::string_view text) {
  size_t b = 0, e = text.size();
  while (b < e && (text[b] == ' ' || text[b] == '\t' || text[b] == '\n' || text[b] == '\r')) ++b;
  while (e > b &&
         (text[e - 1] == ' ' || text[e - 1] == '\t' || text[e - 1] == '\n' || text[e - 1] == '\r'))
    --e;
  return std::string(text.substr(b, e - b));
}

template <>
std::string convertFromString<std::string>(std::string_view text) {
  return std::string(text);
}

template <>
bool convertFromString<bool>(std::string_view text) {
  const std::string s = trim(text);
  if (s == "true" || s == "True" || s == "TRUE" || s == "1") return true;
  if (s == "false" || s == "False" || s == "FALSE" || s == "0") return false;
  throw RuntimeError("can't convert \"" + s + "\" to bool");
}

template <>
NodeStatus convertFromString<NodeStatus>(std::string_view text) {
  const std::string s = trim(text);
  for (auto st : {NodeStatus::IDLE, NodeStatus::RUNNING, NodeStatus::SUCCESS, NodeStatus::FAILURE,
                  NodeStatus::SKIPPED})
    if (s == toStr(st)) return st;
  throw RuntimeError("can't convert \"" + s + "\" to NodeStatus");
}

template <>
NodeType convertFromString<NodeType>(std::string_view text) {
  const std::string s = trim(text);
  for (auto t : {NodeType::ACTION, NodeType::CONDITION, NodeType::CONTROL, NodeType::DECORATOR,
                 NodeType::SUBTREE})
    if (s == toStr(t)) return t;
  throw RuntimeError("can't convert \"" + s + "\" to NodeType");
}

template <>
PortDirection convertFromString<PortDirection>(std::string_view text) {
  const std::string s = trim(text);
  if (s == "Input" || s == "INPUT") return PortDirection::INPUT;
  if (s == "Output" || s == "OUTPUT") return PortDirection::OUTPUT;
  if (s == "InOut" || s == "INOUT") return PortDirection::INOUT;
  throw RuntimeError("can't convert \"" + s + "\" to PortDirection");
}

std::string typeName(std::type_index type) {
  static const std::vector<std::pair<std::type_index, const char*>> names = {
      {typeid(bool), "bool"},
      {typeid(int), "int"},
      {typeid(unsigned), "unsigned int"},
      {typeid(long), "long"},
      {typeid(unsigned long), "unsigned long"},
      {typeid(long long), "long long"},
      {typeid(unsigned long long), "unsigned long long"},
      {typeid(short), "short"},
      {typeid(unsigned short), "unsigned short"},
      {typeid(char), "char"},
      {typeid(signed char), "signed char"},
      {typeid(unsigned char), "unsigned char"},
      {typeid(float), "float"},
      {typeid(double), "double"},
      {typeid(std::string), "std::string"},
      {typeid(NodeStatus), "BT::NodeStatus"},
      {typeid(AnyTypeAllowed), "AnyTypeAllowed"},
      {typeid(Any), "BT::Any"},
      {typeid(std::vector<int>), "std::vector<int>"},
      {typeid(std::vector<double>), "std::vector<double>"},
      {typeid(std::vector<std::string>), "std::vector<std::string>"},
      {typeid(SharedQueue<int>), "std::shared_ptr<std::deque<int>>"},
      {typeid(SharedQueue<bool>), "std::shared_ptr<std::deque<bool>>"},
      {typeid(SharedQueue<double>), "std::shared_ptr<std::deque<double>>"},
      {typeid(SharedQueue<std::string>), "std::shared_ptr<std::deque<std::string>>"},
      {typeid(void), "void"},
  };
  for (const auto& [t, n] : names)
    if (t == type) return n;
  // Other types (custom nodes' ports): the readable C++ name, as BT.CPP's demangle() gives it.
  return detail::demangled_name(type);
}

void Any::copyInto(Any& dst) const {
  if (dst.empty()) {
    dst = *this;
    return;
  }
  if (data_.index() == dst.data_.index()) {
    dst.data_ = data_;
    return;
  }
  if (isNumber() && dst.isNumber()) {
    switch (dst.data_.index()) {
      case 1:
        dst.data_ = cast<int64_t>();
        return;
      case 2:
        dst.data_ = cast<uint64_t>();
        return;
      case 3:
        dst.data_ = cast<double>();
        return;
      default:
        break;
    }
  }
  throw RuntimeError("Any::copyInto fails: can't convert " + typeName(type_) + " to " +
                     typeName(dst.type_));
}

std::string Any::toString() const {
  if (empty()) return {};
  if (type_ == typeid(bool) && isNumber()) return castNumber<bool>().value() ? "true" : "false";
  if (auto s = tryCast<std::string>()) return s.value();
  if (type_ == typeid(SharedQueue<int>) || type_ == typeid(SharedQueue<double>) ||
      type_ == typeid(SharedQueue<bool>) || type_ == typeid(SharedQueue<std::string>)) {
    std::string out;
    auto join = [&](const auto& q) {
      for (const auto& v : *q) {
        if (!out.empty()) out += ';';
        out += toStr(v);
      }
    };
    if (auto* q = castPtr<SharedQueue<int>>()) join(*q);
    if (auto* q = castPtr<SharedQueue<double>>()) join(*q);
    if (auto* q = castPtr<SharedQueue<bool>>()) join(*q);
    if (auto* q = castPtr<SharedQueue<std::string>>()) join(*q);
    return out;
  }
  return {};
}

}  // namespace airet::bt
