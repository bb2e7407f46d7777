#pragma once
// Numbers in the planner's messages: three significant digits, as a user
// reads them ("4.38 m/s", "[0, 1.5, 6]").

#include <string>

#include <glm/glm.hpp>

#include "base/number_text.h"

namespace papilio::plan {

inline std::string number(double v) { return number_text(v, 3); }

inline std::string vector_text(const glm::dvec3& p) {
  return '[' + number(p.x) + ", " + number(p.y) + ", " + number(p.z) + ']';
}

}  // namespace papilio::plan
