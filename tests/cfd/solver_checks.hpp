#pragma once
// Checks on a solver's field shared by the cfd suites (tests/cfd, tests/cfd_sliding).
#include "cfd/solver.hpp"

#include <algorithm>
#include <cmath>

namespace cfd::test {

// Largest |w_c[k] - expected[k]| over every cell and primitive variable.
inline double max_deviation(const Solver& solver, const Mesh& mesh, const Primitive& expected) {
  double deviation = 0.0;
  for (Index c = 0; c < mesh.cell_count(); ++c)
    for (int k = 0; k < variable_count; ++k)
      deviation = std::max(deviation, std::abs(solver.primitive(c)[k] - expected[k]));
  return deviation;
}

}  // namespace cfd::test
