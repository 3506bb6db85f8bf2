#include "solvers/sparse_system.hpp"

#include <Eigen/Dense>
#include <stdexcept>

namespace trestle {

namespace {
// y += s A x for a symmetric A stored by its lower triangle: each stored entry below the
// diagonal acts twice, as A_ij and A_ji. The diagonal is each column's first entry (rows are
// sorted), so the inner loop has no branch.
void add_symmetric_times(const SparseMatrix& A, const Eigen::VectorXd& x, double s, Eigen::VectorXd& y) {
  const int* outer = A.outerIndexPtr();
  const int* row = A.innerIndexPtr();
  const double* value = A.valuePtr();
  const double* xp = x.data();
  double* yp = y.data();
  for (Eigen::Index j = 0; j < A.outerSize(); ++j) {
    int p = outer[j];
    const int end = outer[j + 1];
    const double sxj = s * xp[j];
    double yj = 0;
    if (p < end && row[p] == j) yj = value[p++] * xp[j];
    for (; p < end; ++p) {
      yp[row[p]] += value[p] * sxj;
      yj += value[p] * xp[row[p]];
    }
    yp[j] += s * yj;
  }
}
// y += sa A xa + sb B xb for two symmetric matrices stored by their lower triangles, B by its
// values b on A's pattern (values_on_pattern): one pass over the pattern and its row indices
// instead of two, which is most of the cost of a step's right-hand side on a small bridge.
void add_symmetric_pair_times(const SparseMatrix& A, const Eigen::VectorXd& xa, double sa, const double* b,
                              const Eigen::VectorXd& xb, double sb, Eigen::VectorXd& y) {
  const int* outer = A.outerIndexPtr();
  const int* row = A.innerIndexPtr();
  const double* a = A.valuePtr();
  const double* xap = xa.data();
  const double* xbp = xb.data();
  double* yp = y.data();
  for (Eigen::Index j = 0; j < A.outerSize(); ++j) {
    int p = outer[j];
    const int end = outer[j + 1];
    const double saj = sa * xap[j], sbj = sb * xbp[j];
    double ya = 0, yb = 0;
    if (p < end && row[p] == j) ya = a[p] * xap[j], yb = b[p] * xbp[j], ++p;
    for (; p < end; ++p) {
      const int i = row[p];
      yp[i] += a[p] * saj + b[p] * sbj;
      ya += a[p] * xap[i];
      yb += b[p] * xbp[i];
    }
    yp[j] += sa * ya + sb * yb;
  }
}
// B's values on A's pattern (zeros where B stores nothing), or empty when B stores an entry that
// A does not. Both lower triangles, compressed, rows sorted within a column.
std::vector<double> values_on_pattern(const SparseMatrix& A, const SparseMatrix& B) {
  if (!A.isCompressed() || !B.isCompressed() || A.rows() != B.rows() || A.cols() != B.cols()) return {};
  std::vector<double> out(static_cast<std::size_t>(A.nonZeros()), 0.0);
  const int* ao = A.outerIndexPtr();
  const int* ar = A.innerIndexPtr();
  const int* bo = B.outerIndexPtr();
  const int* br = B.innerIndexPtr();
  const double* bv = B.valuePtr();
  for (Eigen::Index j = 0; j < A.outerSize(); ++j) {
    int p = ao[j];
    for (int q = bo[j]; q < bo[j + 1]; ++q) {
      while (p < ao[j + 1] && ar[p] < br[q]) ++p;
      if (p == ao[j + 1] || ar[p] != br[q]) return {};
      out[static_cast<std::size_t>(p)] = bv[q];
    }
  }
  return out;
}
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

// Eigen 3.4's SparseMatrix has no move constructor (std::move copies it): swap instead, so
// that a large model's matrices are never held twice.
SparseSystem::SparseSystem(SparseMatrix&& K, SparseMatrix&& M, SparseMatrix&& C, RayleighDamping rayleigh)
    : rayleigh_(rayleigh), has_damping_(C.nonZeros() > 0) {
  // The products read each stored entry below the diagonal twice: an upper one would be wrong.
  for (const SparseMatrix* A : {&K, &M, &C})
    for (Eigen::Index j = 0; j < A->outerSize(); ++j)
      for (SparseMatrix::InnerIterator it(*A, j); it; ++it)
        if (it.row() < j) throw std::invalid_argument("SparseSystem takes lower triangles (Triangle::lower)");
  K_.swap(K), M_.swap(M), C_.swap(C);
  if (rayleigh_.alpha != 0) m_on_k_ = values_on_pattern(K_, M_);
}

void SparseSystem::add_mass_times(const Eigen::VectorXd& x, double s, Eigen::VectorXd& y) const {
  add_symmetric_times(M_, x, s, y);
  for (const auto& m : attached_) add_shape(m, s * m.mass * row_dot(m.eq, m.shape, x), y);
}

void SparseSystem::add_damping_times(const Eigen::VectorXd& x, double s, Eigen::VectorXd& y) const {
  if (has_damping_) add_symmetric_times(C_, x, s, y);
  if (rayleigh_.alpha != 0) add_symmetric_times(M_, x, s * rayleigh_.alpha, y);
  if (rayleigh_.beta != 0) add_symmetric_times(K_, x, s * rayleigh_.beta, y);
  for (const auto& m : attached_) add_shape(m, s * m.mass * 2 * m.speed * row_dot(m.eq, m.slope, x), y);
}

void SparseSystem::add_damping_stiffness_times(const Eigen::VectorXd& v, const Eigen::VectorXd& u, double s,
                                               Eigen::VectorXd& y) const {
  add_damping_stiffness_times(v, u, s, y, work_);
}

void SparseSystem::add_damping_stiffness_times(const Eigen::VectorXd& v, const Eigen::VectorXd& u, double s,
                                               Eigen::VectorXd& y, Eigen::VectorXd& work) const {
  if (has_damping_) add_symmetric_times(C_, v, s, y);
  work = u + rayleigh_.beta * v;
  if (!m_on_k_.empty()) {
    add_symmetric_pair_times(K_, work, s, m_on_k_.data(), v, s * rayleigh_.alpha, y);
  } else {
    if (rayleigh_.alpha != 0) add_symmetric_times(M_, v, s * rayleigh_.alpha, y);
    add_symmetric_times(K_, work, s, y);
  }
  for (const auto& m : attached_)
    add_shape(m, s * m.mass * (2 * m.speed * row_dot(m.eq, m.slope, v) + convective_u(m, u)), y);
}

void SparseSystem::add_stiffness_times(const Eigen::VectorXd& x, double s, Eigen::VectorXd& y) const {
  add_symmetric_times(K_, x, s, y);
  for (const auto& m : attached_) add_shape(m, s * m.mass * convective_u(m, x), y);
}

SparseMatrix SparseSystem::effective_matrix(double cm, double cc, double ck) const {
  // cm M + cc (C + alpha M + beta K) + ck K
  SparseMatrix A = (ck + cc * rayleigh_.beta) * K_;
  if (cm != 0 || cc * rayleigh_.alpha != 0) A += (cm + cc * rayleigh_.alpha) * M_;
  if (cc != 0 && has_damping_) A += cc * C_;
  A.makeCompressed();
  return A;
}

void SparseSystem::factor_effective(double cm, double cc, double ck) {
  cm_ = cm, cc_ = cc, ck_ = ck;
  factor_.factor(effective_matrix(cm, cc, ck));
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
  woodbury_Z_ = factor_.solve(U);
  Eigen::MatrixXd S = Eigen::MatrixXd::Identity(r, r);
  for (Eigen::Index i = 0; i < r; ++i)
    for (Eigen::Index j = 0; j < r; ++j)
      S(i, j) += row_dot(attached_[static_cast<std::size_t>(i)].eq, woodbury_V_[static_cast<std::size_t>(i)],
                         woodbury_Z_.col(j));
  woodbury_S_ = S.inverse();
}

void SparseSystem::solve_effective(const Eigen::VectorXd& b, Eigen::VectorXd& x, CholmodFactor::Workspace& w) const {
  if (!attached_.empty()) throw std::logic_error("a system with attached masses cannot be shared between runs");
  factor_.solve(b, x, w);
}

void SparseSystem::solve_effective(const Eigen::VectorXd& b, Eigen::VectorXd& x) const {
  factor_.solve(b, x);
  if (woodbury_Z_.size() == 0) return;
  // (A + U V')^-1 b = A^-1 b - Z (I + V' Z)^-1 V' A^-1 b, Z = A^-1 U
  Eigen::VectorXd Vtx(static_cast<Eigen::Index>(attached_.size()));
  for (std::size_t j = 0; j < attached_.size(); ++j)
    Vtx[static_cast<Eigen::Index>(j)] = row_dot(attached_[j].eq, woodbury_V_[j], x);
  x.noalias() -= woodbury_Z_ * (woodbury_S_ * Vtx);
}

}  // namespace trestle
