#include "elements/point_mass.hpp"

namespace trestle {

PointMass::PointMass(std::string id, std::size_t node, int dimension, double mass, const Vec3& J)
    : Element(std::move(id)) {
  std::vector<double> diag;
  if (dimension == 2) {
    dofs_ = {{node, Dof::ux}, {node, Dof::uz}, {node, Dof::ry}};
    diag = {mass, mass, J[1]};
  } else {
    for (Dof d : all_dofs_3d) dofs_.push_back({node, d});
    diag = {mass, mass, mass, J[0], J[1], J[2]};
  }
  diagonal_ = Eigen::Map<Eigen::VectorXd>(diag.data(), static_cast<Eigen::Index>(diag.size()));
}

}  // namespace trestle
