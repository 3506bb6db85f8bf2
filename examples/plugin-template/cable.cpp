#include "cable.hpp"

namespace example {

using trestle::Dof;

Cable::Cable(std::string id, std::size_t n1, std::size_t n2, const trestle::Vec3& x1, const trestle::Vec3& x2,
             int dimension, const CableProperties& props)
    : Element(std::move(id)), props_(props) {
  const std::vector<Dof> translations = dimension == 2 ? std::vector<Dof>{Dof::ux, Dof::uz}
                                                       : std::vector<Dof>{Dof::ux, Dof::uy, Dof::uz};
  for (std::size_t node : {n1, n2})
    for (Dof d : translations) dofs_.push_back({node, d});
  const Eigen::Vector3d chord(x2[0] - x1[0], x2[1] - x1[1], x2[2] - x1[2]);
  length_ = chord.norm();
  if (!(length_ > 0)) throw trestle::ModelError("cable '" + this->id() + "': its two nodes coincide");
  if (dimension == 2 && chord[1] != 0)
    throw trestle::ModelError("cable '" + this->id() + "': a 2D model's nodes must lie in the x-z plane");
  direction_.resize(static_cast<Eigen::Index>(translations.size()));
  for (std::size_t i = 0; i < translations.size(); ++i)
    direction_[static_cast<Eigen::Index>(i)] = chord[static_cast<int>(translations[i])] / length_;
}

Eigen::MatrixXd Cable::stiffness() const {
  const Eigen::Index n = direction_.size();
  const Eigen::MatrixXd along = direction_ * direction_.transpose();
  const Eigen::MatrixXd k = props_.E * props_.A / length_ * along +
                            props_.pretension / length_ * (Eigen::MatrixXd::Identity(n, n) - along);
  Eigen::MatrixXd K(2 * n, 2 * n);
  K << k, -k, -k, k;
  return K;
}

Eigen::MatrixXd Cable::mass() const {
  const double half = 0.5 * props_.density * props_.A * length_;
  return Eigen::MatrixXd::Identity(2 * direction_.size(), 2 * direction_.size()) * half;
}

double Cable::axial_force(const Eigen::VectorXd& u) const {
  const Eigen::Index n = direction_.size();
  const double elongation = direction_.dot(u.tail(n) - u.head(n));
  return props_.pretension + props_.E * props_.A / length_ * elongation;
}

}  // namespace example
