#include "solvers/sparse_system.hpp"

#include <Eigen/Dense>

namespace trestle {

SparseSystem::SparseSystem(SparseMatrix K, SparseMatrix M, SparseMatrix C, RayleighDamping rayleigh)
    : K_(std::move(K)), M_(std::move(M)), C_(std::move(C)), rayleigh_(rayleigh), has_damping_(C_.nonZeros() > 0) {}

void SparseSystem::add_mass_times(const Eigen::VectorXd& x, double s, Eigen::VectorXd& y) const {
  y.noalias() += s * (M_ * x);
  for (const auto& m : attached_) {
    double w = 0;
    for (std::size_t k = 0; k < m.eq.size(); ++k) w += m.shape[k] * x[m.eq[k]];
    for (std::size_t k = 0; k < m.eq.size(); ++k) y[m.eq[k]] += s * m.mass * m.shape[k] * w;
  }
}

void SparseSystem::add_damping_times(const Eigen::VectorXd& x, double s, Eigen::VectorXd& y) const {
  if (has_damping_) y.noalias() += s * (C_ * x);
  if (rayleigh_.alpha != 0) y.noalias() += (s * rayleigh_.alpha) * (M_ * x);
  if (rayleigh_.beta != 0) y.noalias() += (s * rayleigh_.beta) * (K_ * x);
}

void SparseSystem::add_damping_stiffness_times(const Eigen::VectorXd& v, const Eigen::VectorXd& u, double s,
                                               Eigen::VectorXd& y) const {
  if (has_damping_) y.noalias() += s * (C_ * v);
  if (rayleigh_.alpha != 0) y.noalias() += (s * rayleigh_.alpha) * (M_ * v);
  work_ = u + rayleigh_.beta * v;
  y.noalias() += s * (K_ * work_);
}

void SparseSystem::add_stiffness_times(const Eigen::VectorXd& x, double s, Eigen::VectorXd& y) const {
  y.noalias() += s * (K_ * x);
}

void SparseSystem::factor_effective(double cm, double cc, double ck) {
  cm_ = cm, cc_ = cc, ck_ = ck;
  // cm M + cc (C + alpha M + beta K) + ck K
  SparseMatrix A = (ck + cc * rayleigh_.beta) * K_;
  if (cm != 0 || cc * rayleigh_.alpha != 0) A += (cm + cc * rayleigh_.alpha) * M_;
  if (cc != 0 && has_damping_) A += cc * C_;
  A.makeCompressed();
  factor_.factor(A);
  ++factorizations_;
  update_woodbury();
}

void SparseSystem::attach_masses(const std::vector<AttachedMass>& masses) {
  attached_ = masses;
  if (factor_.factored()) update_woodbury();
}

void SparseSystem::update_woodbury() {
  const auto r = static_cast<Eigen::Index>(attached_.size());
  if (r == 0 || cm_ == 0) {
    woodbury_Z_.resize(0, 0);
    return;
  }
  Eigen::MatrixXd U = Eigen::MatrixXd::Zero(size(), r);
  for (Eigen::Index j = 0; j < r; ++j) {
    const auto& m = attached_[static_cast<std::size_t>(j)];
    for (std::size_t k = 0; k < m.eq.size(); ++k) U(m.eq[k], j) += m.shape[k];
  }
  woodbury_Z_ = factor_.solve(U);
  Eigen::MatrixXd S = U.transpose() * woodbury_Z_;
  for (Eigen::Index j = 0; j < r; ++j) S(j, j) += 1.0 / (cm_ * attached_[static_cast<std::size_t>(j)].mass);
  woodbury_S_ = S.inverse();
  // Keep U implicitly: U' y is evaluated from the attached shapes.
}

void SparseSystem::solve_effective(const Eigen::VectorXd& b, Eigen::VectorXd& x) const {
  factor_.solve(b, x);
  if (woodbury_Z_.size() == 0) return;
  // (A + U D U')^-1 b = A^-1 b - Z (D^-1 + U' Z)^-1 U' A^-1 b
  Eigen::VectorXd Utx(static_cast<Eigen::Index>(attached_.size()));
  for (std::size_t j = 0; j < attached_.size(); ++j) {
    double w = 0;
    for (std::size_t k = 0; k < attached_[j].eq.size(); ++k) w += attached_[j].shape[k] * x[attached_[j].eq[k]];
    Utx[static_cast<Eigen::Index>(j)] = w;
  }
  x.noalias() -= woodbury_Z_ * (woodbury_S_ * Utx);
}

}  // namespace trestle
