#pragma once
// Nodal degrees of freedom. 3D nodes carry all six in the order ux, uy, uz, rx, ry, rz;
// 2D models live in the x-z plane and carry ux, uz, ry.

#include <array>
#include <optional>
#include <string_view>

namespace trestle {

enum class Dof { ux = 0, uy = 1, uz = 2, rx = 3, ry = 4, rz = 5 };

inline constexpr std::array<Dof, 6> all_dofs_3d{Dof::ux, Dof::uy, Dof::uz,
                                                 Dof::rx, Dof::ry, Dof::rz};
inline constexpr std::array<Dof, 3> all_dofs_2d{Dof::ux, Dof::uz, Dof::ry};

std::string_view dof_name(Dof d);
std::optional<Dof> parse_dof(std::string_view name);
inline bool is_rotation(Dof d) { return static_cast<int>(d) >= 3; }
// The SI unit of the generalised displacement ("m" or "rad") and of its force ("N", "N*m").
std::string_view dof_unit(Dof d);
std::string_view dof_force_unit(Dof d);

}  // namespace trestle
