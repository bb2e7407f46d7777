#pragma once
// Numbers in the planner's messages: three significant digits, as a user
// reads them ("4.38 m/s", "[0, 1.5, 6]").

#include <sstream>
#include <string>

#include <glm/glm.hpp>

namespace papilio::plan {

inline std::string number(double v) {
  std::ostringstream s;
  s.precision(3);
  s << v;
  return s.str();
}

inline std::string vector_text(const glm::dvec3& p) {
  std::ostringstream s;
  s.precision(3);
  s << '[' << p.x << ", " << p.y << ", " << p.z << ']';
  return s.str();
}

}  // namespace papilio::plan
