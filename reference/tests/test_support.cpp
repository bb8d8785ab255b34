// SPDX-License-Identifier: MIT
#include "test_support.hpp"

#include <cmath>

#include "sams/scalar.hpp"

namespace sams::reference::test {

void Tally::add(Status s) {
  if (s == Status::safe) {
    ++accepted;
  } else {
    ++rejected[status_name(s)];
  }
}

std::string Tally::str() const {
  std::string out = std::to_string(accepted) + " accepted";
  for (const auto& [name, count] : rejected) {
    out += ", " + std::to_string(count) + " " + name;
  }
  return out;
}

bool fov_is_float_pi(const Input& in) {
  const float pi = ScalarTraits<float>::pi();
  return in.has_scanner && (std::fabs(in.scanner.fov_min) == pi || std::fabs(in.scanner.fov_max) == pi);
}

}  // namespace sams::reference::test
