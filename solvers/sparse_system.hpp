#pragma once
// The second-order system of an assembled FE model: sparse symmetric K, M, C stored by their
// lower triangles, with the effective matrix factored by CHOLMOD. The equations are whichever
// the caller assembled: all free DOFs, or the block a load can set in motion
// (equation_subset.hpp). Moving masses can be attached for a step: their rank-one inertia
// terms (with the convective ones of a moving point) enter through a Woodbury update of the
// same factor, so the factor is never redone.

#include <array>
#include <vector>

#include "core/assembly.hpp"
#include "core/transient_loads.hpp"
#include "solvers/cholmod_factor.hpp"
#include "solvers/rayleigh.hpp"
#include "solvers/second_order_system.hpp"

namespace trestle {

class SparseSystem final : public SecondOrderSystem {
 public:
  // K, M, C: lower triangles (assemble(..., Triangle::lower)), taken over (the arguments are
  // left empty). C holds the elements' dashpots; Rayleigh damping alpha M + beta K is kept
  // apart so that C v + K u costs one product with K: K (u + beta v) + alpha M v + C v.
  SparseSystem(SparseMatrix&& K, SparseMatrix&& M, SparseMatrix&& C, RayleighDamping rayleigh = {});

  Eigen::Index size() const override { return K_.rows(); }
  void add_mass_times(const Eigen::VectorXd& x, double s, Eigen::VectorXd& y) const override;
  void add_damping_times(const Eigen::VectorXd& x, double s, Eigen::VectorXd& y) const override;
  void add_stiffness_times(const Eigen::VectorXd& x, double s, Eigen::VectorXd& y) const override;
  void add_damping_stiffness_times(const Eigen::VectorXd& v, const Eigen::VectorXd& u, double s,
                                   Eigen::VectorXd& y) const override;
  void factor_effective(double cm, double cc, double ck) override;
  void solve_effective(const Eigen::VectorXd& b, Eigen::VectorXd& x) const override;

  // The same products and solves with the caller's scratch, for runs on other threads that
  // share this system read-only (plugins/vbi/shared_bridge.hpp); bit for bit the same results.
  void add_damping_stiffness_times(const Eigen::VectorXd& v, const Eigen::VectorXd& u, double s, Eigen::VectorXd& y,
                                   Eigen::VectorXd& work) const;
  void solve_effective(const Eigen::VectorXd& b, Eigen::VectorXd& x, CholmodFactor::Workspace& w) const;
  // cm M + cc C + ck K (lower triangle), as factor_effective() factors it.
  SparseMatrix effective_matrix(double cm, double cc, double ck) const;
  // The coefficients (cm, cc, ck) of the effective matrix last factored.
  std::array<double, 3> effective_coefficients() const { return {cm_, cc_, ck_}; }
  const SparseMatrix& M() const { return M_; }
  const SparseMatrix& C() const { return C_; }
  const RayleighDamping& rayleigh() const { return rayleigh_; }

  // Point masses that move with the deck for the coming step (replaces the previous set); their
  // rows are in this system's numbering.
  void attach_masses(const std::vector<AttachedMass>& masses);
  // How many times the effective matrix was factored (the benchmark reports it).
  int factorizations() const { return factorizations_; }
  // Memory of the effective matrix's factor (values and pattern), MiB.
  double factor_mib() const { return factor_.factor_bytes() / 1048576.0; }
  // Stored entries of that factor: a solve costs about two multiply-adds for each.
  double factor_nonzeros() const { return factor_.factor_nonzeros(); }
  // K's lower triangle (for a static solution over the same equations).
  const SparseMatrix& K() const { return K_; }

 private:
  SparseMatrix K_, M_, C_;
  RayleighDamping rayleigh_;
  bool has_damping_;  // element dashpots
  // M's values on K's pattern, when Rayleigh damping has a mass term and K stores every entry M
  // does: alpha M v + K w is then one pass over K's pattern (else empty).
  std::vector<double> m_on_k_;
  mutable Eigen::VectorXd work_;
  CholmodFactor factor_;
  double cm_ = 0, cc_ = 0, ck_ = 0;
  std::vector<AttachedMass> attached_;
  Eigen::MatrixXd woodbury_Z_;  // A^-1 U for the attached masses
  std::vector<std::vector<double>> woodbury_V_;  // their rows v_j, aligned with each mass's eq
  Eigen::MatrixXd woodbury_S_;  // (I + V' A^-1 U)^-1
  int factorizations_ = 0;
  void update_woodbury();
};

}  // namespace trestle
