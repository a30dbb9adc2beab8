#pragma once
// Command-line values: a number, a point x,y,z. Each bad value is a bics::Error naming the option.
#include <Eigen/Core>
#include <sstream>
#include <string>

#include "bics/util/error.hpp"

namespace bics::app {

inline Eigen::Vector3d parse_point(const std::string& key, const std::string& v) {
  std::stringstream ss(v);
  Eigen::Vector3d p;
  char c1 = 0, c2 = 0;
  if (!(ss >> p[0] >> c1 >> p[1] >> c2 >> p[2]) || c1 != ',' || c2 != ',' || !ss.eof())
    throw Error(key + " takes three comma-separated numbers such as 0.5,0,1.2 (got '" + v + "')");
  return p;
}

inline double parse_number(const std::string& key, const std::string& v) {
  try {
    std::size_t n = 0;
    const double d = std::stod(v, &n);
    if (n == v.size()) return d;
  } catch (const std::exception&) {
  }
  throw Error(key + " takes a number (got '" + v + "')");
}

}  // namespace bics::app
