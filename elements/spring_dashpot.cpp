#include "elements/spring_dashpot.hpp"

namespace trestle {

SpringDashpot::SpringDashpot(std::string id, std::size_t n1, std::optional<std::size_t> n2, Dof dof,
                             double k, double c)
    : Element(std::move(id)), k_(k), c_(c) {
  dofs_.push_back({n1, dof});
  if (n2) {
    if (*n2 == n1) throw ModelError("spring '" + this->id() + "': n1 and n2 are the same node");
    dofs_.push_back({*n2, dof});
  }
}

Eigen::MatrixXd SpringDashpot::pattern() const {
  if (dofs_.size() == 1) return Eigen::MatrixXd::Ones(1, 1);
  Eigen::MatrixXd p(2, 2);
  p << 1, -1, -1, 1;
  return p;
}

}  // namespace trestle
