#pragma once
#include <array>

namespace trestle {
// A point or vector in global axes, m (or a dimensionless direction).
using Vec3 = std::array<double, 3>;
}  // namespace trestle
