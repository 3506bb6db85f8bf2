#pragma once
// A rectangular surface of values for ParaView: points at (x_i, y_j, z), quads between them,
// one point array per named quantity (an influence surface: the response to a unit load there).

#include <string>
#include <vector>

namespace trestle {

// values[j][i][k]: quantity k at (x_i, y_j). Writes PATH (.vtp); throws std::runtime_error naming it on failure.
void write_surface_file(const std::string& path, const std::vector<double>& x, const std::vector<double>& y, double z,
                        const std::vector<std::string>& names, const std::vector<std::vector<std::vector<double>>>& values);

}  // namespace trestle
