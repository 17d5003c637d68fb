// How the layout stage writes a point in its defect messages: "(x, y)" with 4
// significant digits (enough to find the place in a picture, short in a report).
#pragma once

#include <sstream>
#include <string>

#include <Eigen/Core>

namespace crossquad {

inline std::string pointText(const Eigen::Vector2d& p) {
  std::ostringstream s;
  s.precision(4);
  s << "(" << p.x() << ", " << p.y() << ")";
  return s.str();
}

}  // namespace crossquad
