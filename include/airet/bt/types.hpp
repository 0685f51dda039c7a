#pragma once
// Basic vocabulary of the behaviour-tree runtime: statuses, node types, a small `Expected`, the
// type-erased value `Any` stored in blackboards, and string conversion of port literals. The
// semantics follow BehaviorTree.CPP 4.10 (numbers are normalised to int64 / uint64 / double, the
// original type is remembered) so that trees written for it behave the same here.
#include <any>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <deque>
#include <limits>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <typeindex>
#include <typeinfo>
#include <variant>
#include <vector>

#include "airet/error.hpp"

namespace airet::bt {

enum class NodeStatus { IDLE = 0, RUNNING = 1, SUCCESS = 2, FAILURE = 3, SKIPPED = 4 };
enum class NodeType { UNDEFINED = 0, ACTION, CONDITION, CONTROL, DECORATOR, SUBTREE };
enum class PortDirection { INPUT, OUTPUT, INOUT };

const char* toStr(NodeStatus status);
const char* toStr(NodeType type);
const char* toStr(PortDirection direction);
inline bool isStatusCompleted(NodeStatus s) {
  return s == NodeStatus::SUCCESS || s == NodeStatus::FAILURE;
}
inline bool isStatusActive(NodeStatus s) {
  return s != NodeStatus::IDLE && s != NodeStatus::SKIPPED;
}

// Thrown for errors in the tree definition (load time) and for misuse at tick time.
class RuntimeError : public airet::Error {
 public:
  explicit RuntimeError(const std::string& message) : airet::Error(message, "tree") {}
};
// Misuse of the API (a bad registration, a wrong port type in C++): a programming error.
class LogicError : public airet::Error {
 public:
  explicit LogicError(const std::string& message) : airet::Error(message, "tree_api") {}
};

// Value-or-error, as returned by TreeNode::getInput (std::expected is C++23).
template <class T>
class Expected {
 public:
  Expected(T value) : value_(std::move(value)) {}  // NOLINT: implicit like std::expected
  static Expected failure(std::string error) {
    Expected e;
    e.error_ = std::move(error);
    return e;
  }
  explicit operator bool() const { return value_.has_value(); }
  bool has_value() const { return value_.has_value(); }
  const T& value() const {
    if (!value_) throw RuntimeError(error_);
    return *value_;
  }
  T& value() {
    if (!value_) throw RuntimeError(error_);
    return *value_;
  }
  const T& operator*() const { return value(); }
  const std::string& error() const { return error_; }

 private:
  Expected() = default;
  std::optional<T> value_;
  std::string error_;
};

// A port declared without a type accepts anything (BT.CPP's AnyTypeAllowed).
struct AnyTypeAllowed {};

// Queue type of the Loop* decorators (shared, so that popping consumes the blackboard value).
template <class T>
using SharedQueue = std::shared_ptr<std::deque<T>>;

template <class T>
struct is_shared_queue : std::false_type {};
template <class T>
struct is_shared_queue<std::shared_ptr<std::deque<T>>> : std::true_type {
  using value_type = T;
};
template <class T>
struct is_vector : std::false_type {};
template <class T>
struct is_vector<std::vector<T>> : std::true_type {
  using value_type = T;
};

std::vector<std::string_view> splitString(std::string_view text, char separator);
std::string trim(std::string_view text);

// Converts a port literal to T. Specialise it for your own types:
//   template <> Pose airet::bt::convertFromString<Pose>(std::string_view text) { ... }
template <class T>
T convertFromString(std::string_view text);

template <>
std::string convertFromString<std::string>(std::string_view text);
template <>
bool convertFromString<bool>(std::string_view text);
template <>
NodeStatus convertFromString<NodeStatus>(std::string_view text);
template <>
NodeType convertFromString<NodeType>(std::string_view text);
template <>
PortDirection convertFromString<PortDirection>(std::string_view text);

namespace detail {
template <class T>
T parseNumber(std::string_view text) {
  const std::string s = trim(text);
  T out{};
  const char* first = s.data();
  const char* last = s.data() + s.size();
  if (!s.empty() && s[0] == '+') ++first;
  if constexpr (std::is_integral_v<T>) {
    if (last - first > 2 && first[0] == '0' && (first[1] == 'x' || first[1] == 'X')) {
      auto [ptr, ec] = std::from_chars(first + 2, last, out, 16);
      if (ec == std::errc() && ptr == last) return out;
      throw RuntimeError("can't convert \"" + s + "\" to an integer");
    }
  }
  auto [ptr, ec] = std::from_chars(first, last, out);
  if (ec != std::errc() || ptr != last || first == last)
    throw RuntimeError("can't convert \"" + s + "\" to a number");
  return out;
}
}  // namespace detail

template <class T>
T convertFromString(std::string_view text) {
  if constexpr (std::is_arithmetic_v<T>) {
    return detail::parseNumber<T>(text);
  } else if constexpr (std::is_enum_v<T>) {
    return static_cast<T>(detail::parseNumber<int64_t>(text));
  } else if constexpr (is_vector<T>::value) {
    T out;
    if (text.empty()) return out;
    for (auto part : splitString(text, ';'))
      out.push_back(convertFromString<typename is_vector<T>::value_type>(part));
    return out;
  } else if constexpr (is_shared_queue<T>::value) {
    auto out = std::make_shared<std::deque<typename is_shared_queue<T>::value_type>>();
    if (text.empty()) return out;
    for (auto part : splitString(text, ';'))
      out->push_back(convertFromString<typename is_shared_queue<T>::value_type>(part));
    return out;
  } else {
    throw RuntimeError(std::string("no convertFromString() for type ") + typeid(T).name());
  }
}

// Human-readable type name of the types the runtime knows ("int", "double", "std::string", ...).
std::string typeName(std::type_index type);

// BT.CPP's type-erased value: integers and enums are stored as int64 (or uint64), floats as
// double, strings as strings, everything else as std::any; `type()` is the original type.
class Any {
 public:
  Any() = default;
  explicit Any(std::type_index declared_type) : type_(declared_type) {}
  explicit Any(const char* s) : data_(std::string(s)), type_(typeid(std::string)) {}
  explicit Any(std::string s) : data_(std::move(s)), type_(typeid(std::string)) {}
  explicit Any(std::string_view s) : data_(std::string(s)), type_(typeid(std::string)) {}
  explicit Any(double v) : data_(v), type_(typeid(double)) {}
  explicit Any(float v) : data_(static_cast<double>(v)), type_(typeid(float)) {}
  explicit Any(uint64_t v) : data_(v), type_(typeid(uint64_t)) {}
  template <class T, std::enable_if_t<(std::is_integral_v<T> ||
                                       std::is_enum_v<T>)&&!std::is_same_v<T, uint64_t>,
                                      int> = 0>
  explicit Any(const T& v) : data_(static_cast<int64_t>(v)), type_(typeid(T)) {}
  template <class T,
            std::enable_if_t<!std::is_arithmetic_v<T> && !std::is_enum_v<T> &&
                                 !std::is_same_v<T, std::string> && !std::is_same_v<T, Any> &&
                                 !std::is_same_v<T, std::string_view> &&
                                 !std::is_same_v<T, std::type_index> && !std::is_array_v<T>,
                             int> = 0>
  explicit Any(const T& v) : data_(std::any(v)), type_(typeid(T)) {}

  bool empty() const { return data_.index() == 0; }
  bool isNumber() const { return data_.index() >= 1 && data_.index() <= 3; }
  bool isIntegral() const { return data_.index() == 1 || data_.index() == 2; }
  bool isString() const { return data_.index() == 4; }
  std::type_index type() const { return type_; }
  template <class T>
  bool isType() const {
    return type_ == std::type_index(typeid(T));
  }
  // Copies the value into dst, converting numbers to dst's stored kind (BT.CPP's copyInto).
  void copyInto(Any& dst) const;

  template <class T>
  Expected<T> tryCast() const;
  template <class T>
  T cast() const {
    auto r = tryCast<T>();
    if (!r) throw RuntimeError(r.error());
    return r.value();
  }
  template <class T>
  const T* castPtr() const {
    if (auto* a = std::get_if<std::any>(&data_)) return std::any_cast<T>(a);
    return nullptr;
  }
  // Text as BT.CPP's cast<std::string>() gives it (std::to_string for numbers), with booleans
  // printed as true/false; empty for values without a text form.
  std::string toString() const;

 private:
  using Data = std::variant<std::monostate, int64_t, uint64_t, double, std::string, std::any>;
  Data data_;
  std::type_index type_ = typeid(void);

  template <class T>
  Expected<T> castNumber() const;
};

template <class T>
Expected<T> Any::castNumber() const {
  auto fail = [&] {
    return Expected<T>::failure("value out of range or not representable as " +
                                typeName(typeid(T)));
  };
  if constexpr (std::is_same_v<T, bool>) {
    double v = 0;
    if (auto* i = std::get_if<int64_t>(&data_)) v = static_cast<double>(*i);
    if (auto* u = std::get_if<uint64_t>(&data_)) v = static_cast<double>(*u);
    if (auto* d = std::get_if<double>(&data_)) v = *d;
    return v != 0.0;
  } else if constexpr (std::is_floating_point_v<T>) {
    if (auto* i = std::get_if<int64_t>(&data_)) return static_cast<T>(*i);
    if (auto* u = std::get_if<uint64_t>(&data_)) return static_cast<T>(*u);
    return static_cast<T>(std::get<double>(data_));
  } else {
    if (auto* i = std::get_if<int64_t>(&data_)) {
      if constexpr (std::is_unsigned_v<T>) {
        if (*i < 0 || static_cast<uint64_t>(*i) > std::numeric_limits<T>::max()) return fail();
      } else {
        if (*i < std::numeric_limits<T>::min() || *i > std::numeric_limits<T>::max()) return fail();
      }
      return static_cast<T>(*i);
    }
    if (auto* u = std::get_if<uint64_t>(&data_)) {
      if (*u > static_cast<uint64_t>(std::numeric_limits<T>::max())) return fail();
      return static_cast<T>(*u);
    }
    const double d = std::get<double>(data_);
    if (!(d >= static_cast<double>(std::numeric_limits<T>::lowest()) &&
          d <= static_cast<double>(std::numeric_limits<T>::max())) ||
        std::trunc(d) != d)
      return fail();
    return static_cast<T>(d);
  }
}

template <class T>
Expected<T> Any::tryCast() const {
  if (empty()) return Expected<T>::failure("Any::cast failed because it is empty");
  if constexpr (std::is_same_v<T, Any>) {
    return *this;
  } else if constexpr (std::is_same_v<T, std::string>) {
    if (auto* s = std::get_if<std::string>(&data_)) return *s;
    if (auto* i = std::get_if<int64_t>(&data_)) return std::to_string(*i);
    if (auto* u = std::get_if<uint64_t>(&data_)) return std::to_string(*u);
    if (auto* d = std::get_if<double>(&data_)) return std::to_string(*d);
    return Expected<T>::failure("no conversion from " + typeName(type_) + " to std::string");
  } else if constexpr (std::is_arithmetic_v<T> || std::is_enum_v<T>) {
    if (auto* s = std::get_if<std::string>(&data_)) {
      try {
        if constexpr (std::is_enum_v<T>) {
          return static_cast<T>(detail::parseNumber<int64_t>(*s));
        } else {
          return convertFromString<T>(*s);
        }
      } catch (const std::exception& e) {
        return Expected<T>::failure(e.what());
      }
    }
    if (!isNumber())
      return Expected<T>::failure("no conversion from " + typeName(type_) + " to a number");
    if constexpr (std::is_enum_v<T>) {
      auto n = castNumber<int64_t>();
      if (!n) return Expected<T>::failure(n.error());
      return static_cast<T>(n.value());
    } else {
      return castNumber<T>();
    }
  } else {
    if (auto* a = std::get_if<std::any>(&data_)) {
      if (auto* p = std::any_cast<T>(a)) return *p;
    }
    if (auto* s = std::get_if<std::string>(&data_)) {
      try {
        return convertFromString<T>(*s);
      } catch (const std::exception& e) {
        return Expected<T>::failure(e.what());
      }
    }
    return Expected<T>::failure("no conversion from " + typeName(type_) + " to " +
                                typeName(typeid(T)));
  }
}

// toStr for port defaults and XML export.
template <class T>
std::string toStr(const T& value) {
  if constexpr (std::is_same_v<T, std::string>) {
    return value;
  } else if constexpr (std::is_same_v<T, bool>) {
    return value ? "true" : "false";
  } else if constexpr (std::is_same_v<T, NodeStatus> || std::is_same_v<T, NodeType>) {
    return toStr(value);
  } else if constexpr (std::is_arithmetic_v<T>) {
    return std::to_string(value);
  } else if constexpr (std::is_enum_v<T>) {
    return std::to_string(static_cast<int64_t>(value));
  } else if constexpr (std::is_convertible_v<T, std::string_view>) {
    return std::string(std::string_view(value));
  } else {
    return {};
  }
}

}  // namespace airet::bt
