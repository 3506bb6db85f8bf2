#pragma once
// The bridge by modal superposition (bridge_subsystem.hpp), as trestle transient's modal method:
// the lowest n_modes modes of the excited block, each integrated with the coupling's scheme
// (the effective "matrix" is diagonal), with Rayleigh, per-mode and dashpot damping as there.
// The truncated modes answer quasi-statically (mode-acceleration method): at the wheels, the
// static correction R P with R = K^-1 - Phi Omega^-2 Phi' enters the tyre forces within the
// step (the coupling solves for it); the observers' displacements get it too. Velocities and
// accelerations are the kept modes'. Residual flexibilities R e_j come from one factor of K,
// one solve per equation: the lanes' made with the operator, others (observed DOFs) in the run,
// kept while used. The modes and that factor are a
// ModalOperator (modal_operator.hpp), which runs of equal bridges may share.

#include <memory>

#include "plugins/vbi/bridge_subsystem.hpp"
#include "plugins/vbi/modal_operator.hpp"
#include "solvers/cholmod_factor.hpp"
#include "solvers/dense_system.hpp"
#include "solvers/excited_equations.hpp"
#include "solvers/response_guard.hpp"

namespace trestle::vbi {

class ModalBridge final : public BridgeSubsystem {
 public:
  // `reached`: the equations whose residual flexibilities the operator makes at set-up (the
  // lanes' and loads', make_modal_operator); others are made in the run when first needed.
  ModalBridge(const Model& model, const DofMap& map, ExcitedBlock block, const TransientSettings& s,
              const std::vector<int>& reached = {});
  // On an operator made before (shared read-only with other runs and threads).
  ModalBridge(const Model& model, std::shared_ptr<const ModalOperator> op, const TransientSettings& s);
  ~ModalBridge() override;

  const EquationSubset& equations() const override { return op_->eqs; }
  Eigen::Index size() const override { return op_->phi.cols(); }
  TimeIntegrator& integrator() override { return *integrator_; }
  const TimeIntegrator& integrator() const override { return *integrator_; }
  const SparseMatrix& stiffness() const override { return op_->K; }

  double row_value(const std::vector<int>& eq, const std::vector<double>& w, const Eigen::VectorXd& x) const override;
  // The contacts' rows in modal coordinates, once a step: each later use is a dot of n_modes.
  void prepare_rows(Contact& c) const override;
  void prepare_obs(Contact& c, double a_slope, double a_curvature) const override;
  double contact_value(const Contact& c, ContactRow row, const Eigen::VectorXd& x) const override;
  void subtract_contact_load(const Contact& c, double scale, double P, Eigen::VectorXd& f) const override;
  void other_load(const SparseLoad& load, Eigen::VectorXd& f) const override;
  void solve_effective(const Eigen::VectorXd& b, Eigen::VectorXd& x) override;

  void contact_flexibility(const std::vector<Contact>& contacts, long step, Eigen::MatrixXd& G) override;
  void subtract_contact_responses(const std::vector<Contact>& contacts, const Eigen::VectorXd& P, double scale,
                                  long step, Eigen::VectorXd& x) override;
  bool superposes(const std::vector<Contact>&) const override { return false; }  // a solve costs as much
  void contact_responses(const std::vector<Contact>& contacts, long step, std::vector<Eigen::VectorXd>& r) override;

  bool corrects_statically() const override { return op_->correct; }
  void static_flexibility(const std::vector<Contact>& contacts, const SparseLoad& other, long step,
                          Eigen::MatrixXd& GR, Eigen::VectorXd& u_other) override;

  void initialize(double t0, const Eigen::VectorXd& u, const Eigen::VectorXd& f, bool static_start) override;
  void finish_step(const Eigen::VectorXd& a, const Eigen::VectorXd& f, long step) override;
  ResponseView& view() override;
  const DynamicState& physical_state() const override;
  int factorizations() const override { return 0; }
  long solves() const override { return solves_; }

  Eigen::Index n_modes() const { return op_->phi.cols(); }
  double frequency_hz(Eigen::Index mode) const;
  // R e_eq over equations() (eq local), cached; `step` marks its use.
  const Eigen::VectorXd& residual(int eq, long step) const;

 private:
  class View;
  // The modal row sum_i w_i phi(eq_i, :)'.
  void modal_row(const std::vector<int>& eq, const std::vector<double>& w, Eigen::VectorXd& row) const;
  // A contact's modal row (prepare_rows'), or, for a contact not prepared, `row` made here.
  const Eigen::VectorXd& contact_row(const Contact& c, ContactRow which, Eigen::VectorXd& row) const;

  std::shared_ptr<const ModalOperator> op_;
  const Eigen::MatrixXd& phi_;   // op_->phi
  const Eigen::MatrixXd& rows_;  // op_->rows
  const Eigen::VectorXd& omega2_;
  std::unique_ptr<DiagonalSystem> system_;
  std::unique_ptr<TimeIntegrator> integrator_;
  std::unique_ptr<ResponseGuard> guard_;
  struct Residual {
    int eq;
    Eigen::VectorXd r;
    long step;
  };
  // R e_eq by equation: slot_[eq] indexes residual_ (-1: not kept). Entries are heap-held, so a
  // reference stays valid while others are added.
  mutable std::vector<int> slot_;
  mutable std::vector<std::unique_ptr<Residual>> residual_;
  std::size_t residual_limit_;
  mutable CholmodFactor::Workspace workspace_;  // this run's, for the shared factor of K
  mutable Eigen::VectorXd unit_;
  std::unique_ptr<View> view_;
  mutable DynamicState physical_;
  mutable double physical_t_ = -1e300;
  mutable Eigen::VectorXd row_, z_, load_;
  // static_flexibility's blocks R(eq_k, eq_l) of contacts k <= l (blocks_[k n + l], row i of
  // k's equations after row i - 1), and the equations each contact had when its blocks were
  // gathered: a wheel stays on one element for tens of steps, and only the blocks of a contact
  // that moved onto other equations are gathered again.
  std::vector<std::vector<double>> blocks_;
  std::vector<std::vector<int>> block_eqs_;
  std::vector<char> moved_;
  long solves_ = 0;
};

}  // namespace trestle::vbi
