#pragma once
// A C++ type's readable name, as BT.CPP's demangle() gives it: the names of custom ports' types in
// conversion errors (types.cpp) and in the TreeNodesModel (xml_writer.cpp).
#include <cxxabi.h>

#include <cstdlib>
#include <memory>
#include <string>
#include <typeindex>

namespace airet::bt::detail {

inline std::string demangled_name(std::type_index type) {
  int status = 0;
  const std::unique_ptr<char, void (*)(void*)> readable(
      abi::__cxa_demangle(type.name(), nullptr, nullptr, &status), std::free);
  return status == 0 && readable ? std::string(readable.get()) : std::string(type.name());
}

}  // namespace airet::bt::detail
