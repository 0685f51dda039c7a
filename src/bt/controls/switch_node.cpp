#include "controls/switch_node.hpp"

#include <cmath>
#include <limits>

namespace airet::bt {

bool checkStringEquality(const std::string& a, const std::string& b, const ScriptingEnums* enums) {
  if (a == b) return true;
  auto toInt = [&](const std::string& s, int64_t& out) {
    if (enums) {
      if (auto it = enums->find(s); it != enums->end()) {
        out = it->second;
        return true;
      }
    }
    try {
      out = convertFromString<int64_t>(s);
      return true;
    } catch (const std::exception&) {
      return false;
    }
  };
  int64_t ia = 0, ib = 0;
  if (toInt(a, ia) && toInt(b, ib) && ia == ib) return true;
  auto toReal = [](const std::string& s, double& out) {
    try {
      out = convertFromString<double>(s);
      return true;
    } catch (const std::exception&) {
      return false;
    }
  };
  double da = 0, db = 0;
  return toReal(a, da) && toReal(b, db) &&
         std::abs(da - db) <= static_cast<double>(std::numeric_limits<float>::epsilon());
}

}  // namespace airet::bt
