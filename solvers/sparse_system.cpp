#include "solvers/sparse_system.hpp"

#include <Eigen/Dense>
#include <stdexcept>
#include <string>

namespace trestle {

SparseSystem::SparseSystem(SparseMatrix K, SparseMatrix M, SparseMatrix C, RayleighDamping rayleigh)
    : K_(std::move(K)), M_(std::move(M)), C_(std::move(C)), rayleigh_(rayleigh), has_damping_(C_.nonZeros() > 0) {}

namespace {
double row_dot(const std::vector<int>& eq, const std::vector<double>& w, const Eigen::VectorXd& x) {
  double s = 0;
  for (std::size_t k = 0; k < eq.size(); ++k) s += w[k] * x[eq[k]];
  return s;
}
// y += f N for an attached mass's shape N.
void add_shape(const AttachedMass& m, double f, Eigen::VectorXd& y) {
  for (std::size_t k = 0; k < m.eq.size(); ++k) y[m.eq[k]] += f * m.shape[k];
}
// The stiffness-like convective row s'^2 N'' + s'' N' applied to x.
double convective_u(const AttachedMass& m, const Eigen::VectorXd& x) {
  return m.speed * m.speed * row_dot(m.eq, m.curvature, x) + m.acceleration * row_dot(m.eq, m.slope, x);
}
}  // namespace

void SparseSystem::add_mass_times(const Eigen::VectorXd& x, double s, Eigen::VectorXd& y) const {
  y.noalias() += s * (M_ * x);
  for (const auto& m : attached_) add_shape(m, s * m.mass * row_dot(m.eq, m.shape, x), y);
}

void SparseSystem::add_damping_times(const Eigen::VectorXd& x, double s, Eigen::VectorXd& y) const {
  if (has_damping_) y.noalias() += s * (C_ * x);
  if (rayleigh_.alpha != 0) y.noalias() += (s * rayleigh_.alpha) * (M_ * x);
  if (rayleigh_.beta != 0) y.noalias() += (s * rayleigh_.beta) * (K_ * x);
  for (const auto& m : attached_) add_shape(m, s * m.mass * 2 * m.speed * row_dot(m.eq, m.slope, x), y);
}

void SparseSystem::add_damping_stiffness_times(const Eigen::VectorXd& v, const Eigen::VectorXd& u, double s,
                                               Eigen::VectorXd& y) const {
  if (has_damping_) y.noalias() += s * (C_ * v);
  if (rayleigh_.alpha != 0) y.noalias() += (s * rayleigh_.alpha) * (M_ * v);
  work_ = u + rayleigh_.beta * v;
  y.noalias() += s * (K_ * work_);
  for (const auto& m : attached_)
    add_shape(m, s * m.mass * (2 * m.speed * row_dot(m.eq, m.slope, v) + convective_u(m, u)), y);
}

void SparseSystem::add_stiffness_times(const Eigen::VectorXd& x, double s, Eigen::VectorXd& y) const {
  y.noalias() += s * (K_ * x);
  for (const auto& m : attached_) add_shape(m, s * m.mass * convective_u(m, x), y);
}

void SparseSystem::keep_only(const std::vector<bool>& active) {
  at_rest_.clear();
  for (std::size_t i = 0; i < active.size(); ++i)
    if (!active[i]) at_rest_.push_back(static_cast<int>(i));
  if (at_rest_.empty()) return;
  const auto keep = [&](Eigen::Index i, Eigen::Index j, double v) {
    if (v != 0 && active[static_cast<std::size_t>(i)] != active[static_cast<std::size_t>(j)])
      throw std::logic_error("SparseSystem::keep_only: the dropped equations are coupled to the kept ones");
    return active[static_cast<std::size_t>(i)] && active[static_cast<std::size_t>(j)];
  };
  K_.prune(keep), M_.prune(keep), C_.prune(keep);
  has_damping_ = C_.nonZeros() > 0;
}

void SparseSystem::check_at_rest(const Eigen::VectorXd& b) const {
  for (const int eq : at_rest_)
    if (b[eq] != 0)
      throw std::logic_error("SparseSystem: equation " + std::to_string(eq) +
                             " was dropped as never loaded, but a right-hand side loads it");
}

void SparseSystem::add_unit_rest(SparseMatrix& A) const {
  if (at_rest_.empty()) return;
  std::vector<Eigen::Triplet<double, int>> ones;
  for (const int eq : at_rest_) ones.emplace_back(eq, eq, 1.0);
  SparseMatrix I(A.rows(), A.cols());
  I.setFromTriplets(ones.begin(), ones.end());
  A += I;
}

SparseMatrix SparseSystem::stiffness_with_unit_rest() const {
  SparseMatrix A = K_;
  add_unit_rest(A);
  return A;
}

void SparseSystem::factor_effective(double cm, double cc, double ck) {
  cm_ = cm, cc_ = cc, ck_ = ck;
  // cm M + cc (C + alpha M + beta K) + ck K
  SparseMatrix A = (ck + cc * rayleigh_.beta) * K_;
  if (cm != 0 || cc * rayleigh_.alpha != 0) A += (cm + cc * rayleigh_.alpha) * M_;
  if (cc != 0 && has_damping_) A += cc * C_;
  add_unit_rest(A);  // keeps the dropped equations' solution at zero
  A.makeCompressed();
  factor_.factor(A);
  ++factorizations_;
  update_woodbury();
}

void SparseSystem::attach_masses(const std::vector<AttachedMass>& masses) {
  attached_ = masses;
  if (factor_.factored()) update_woodbury();
}

// The attached masses add sum_j N_j v_j' to the effective matrix, with
// v_j = m_j (cm N_j + cc 2 s' N'_j + ck (s'^2 N''_j + s'' N'_j)): a low-rank, unsymmetric update,
// solved by Woodbury's identity with the one factor.
void SparseSystem::update_woodbury() {
  const auto r = static_cast<Eigen::Index>(attached_.size());
  if (r == 0) {
    woodbury_Z_.resize(0, 0);
    return;
  }
  Eigen::MatrixXd U = Eigen::MatrixXd::Zero(size(), r);
  woodbury_V_.assign(attached_.size(), {});
  for (Eigen::Index j = 0; j < r; ++j) {
    const auto& m = attached_[static_cast<std::size_t>(j)];
    auto& v = woodbury_V_[static_cast<std::size_t>(j)];
    v.resize(m.eq.size());
    for (std::size_t k = 0; k < m.eq.size(); ++k) {
      U(m.eq[k], j) += m.shape[k];
      v[k] = m.mass * (cm_ * m.shape[k] + cc_ * 2 * m.speed * m.slope[k] +
                       ck_ * (m.speed * m.speed * m.curvature[k] + m.acceleration * m.slope[k]));
    }
  }
  for (Eigen::Index j = 0; j < r; ++j) check_at_rest(U.col(j));
  woodbury_Z_ = factor_.solve(U);
  Eigen::MatrixXd S = Eigen::MatrixXd::Identity(r, r);
  for (Eigen::Index i = 0; i < r; ++i)
    for (Eigen::Index j = 0; j < r; ++j)
      S(i, j) += row_dot(attached_[static_cast<std::size_t>(i)].eq, woodbury_V_[static_cast<std::size_t>(i)],
                         woodbury_Z_.col(j));
  woodbury_S_ = S.inverse();
}

void SparseSystem::solve_effective(const Eigen::VectorXd& b, Eigen::VectorXd& x) const {
  check_at_rest(b);
  factor_.solve(b, x);
  if (woodbury_Z_.size() == 0) return;
  // (A + U V')^-1 b = A^-1 b - Z (I + V' Z)^-1 V' A^-1 b, Z = A^-1 U
  Eigen::VectorXd Vtx(static_cast<Eigen::Index>(attached_.size()));
  for (std::size_t j = 0; j < attached_.size(); ++j)
    Vtx[static_cast<Eigen::Index>(j)] = row_dot(attached_[j].eq, woodbury_V_[j], x);
  x.noalias() -= woodbury_Z_ * (woodbury_S_ * Vtx);
}

}  // namespace trestle
