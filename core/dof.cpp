#include "core/dof.hpp"

namespace trestle {

namespace {
constexpr std::array<std::string_view, 6> names{"ux", "uy", "uz", "rx", "ry", "rz"};
}

std::string_view dof_name(Dof d) { return names[static_cast<int>(d)]; }

std::optional<Dof> parse_dof(std::string_view name) {
  for (int i = 0; i < 6; ++i)
    if (names[i] == name) return static_cast<Dof>(i);
  return std::nullopt;
}

std::string_view dof_unit(Dof d) { return is_rotation(d) ? "rad" : "m"; }
std::string_view dof_force_unit(Dof d) { return is_rotation(d) ? "N*m" : "N"; }

}  // namespace trestle
