#pragma once
// The bridge as the coupling schemes see it (coupled_solver.hpp): a linear second-order
// subsystem in some unknowns, loaded and observed through the deck rows under the wheels.
// Direct (direct_bridge.hpp): the unknowns are the excited equations themselves, with the
// effective matrix factored once. Modal (modal_bridge.hpp): the unknowns are the coordinates of
// the lowest modes, and the truncated modes answer quasi-statically at the contacts (static
// correction), so that the tyre forces see the full static flexibility of the deck.
// Rows (`eq`, weights) are in the numbering of equations(); vectors of unknowns have size().

#include <Eigen/Core>
#include <vector>

#include "core/transient_loads.hpp"
#include "solvers/equation_subset.hpp"
#include "solvers/time_integrator.hpp"
#include "solvers/transient.hpp"

namespace trestle::vbi {

struct Contact;

enum class ContactRow { shape, slope, curvature, obs };

class BridgeSubsystem {
 public:
  virtual ~BridgeSubsystem() = default;

  virtual const EquationSubset& equations() const = 0;
  virtual Eigen::Index size() const = 0;  // unknowns
  virtual TimeIntegrator& integrator() = 0;
  virtual const TimeIntegrator& integrator() const = 0;
  // K's lower triangle over equations() (a static start solves with it).
  virtual const SparseMatrix& stiffness() const = 0;

  // sum_i w_i x(eq_i): the physical value along a row of a vector of unknowns.
  virtual double row_value(const std::vector<int>& eq, const std::vector<double>& w, const Eigen::VectorXd& x) const = 0;
  // Called once a contact's rows are set for the step (shape, slope and curvature, with obs =
  // shape), and again by prepare_obs when obs = shape + a_slope slope + a_curvature curvature:
  // a bridge may keep them in its unknowns in the contact's bridge_* rows, which contact_value
  // and the contact methods below then read. Default: none.
  virtual void prepare_rows(Contact& /*c*/) const {}
  virtual void prepare_obs(Contact& /*c*/, double /*a_slope*/, double /*a_curvature*/) const {}
  // One of a contact's rows along x (unknowns): row_value of that row by default.
  virtual double contact_value(const Contact& c, ContactRow row, const Eigen::VectorXd& x) const;
  // f -= scale N' P for the contact's shape row N, in unknowns.
  virtual void subtract_contact_load(const Contact& c, double scale, double P, Eigen::VectorXd& f) const = 0;
  // The free-DOF loads of `load` (full numbering) in unknowns; f is resized.
  virtual void other_load(const SparseLoad& load, Eigen::VectorXd& f) const = 0;
  // x = A^-1 b with the effective matrix A of the integrator.
  virtual void solve_effective(const Eigen::VectorXd& b, Eigen::VectorXd& x) = 0;

  // G(k, l) = obs_k . A^-1 N_l': the deck acceleration seen by contact k under a unit force at l.
  virtual void contact_flexibility(const std::vector<Contact>& contacts, long step, Eigen::MatrixXd& G) = 0;
  // x -= sum_l scale P_l A^-1 N_l'.
  virtual void subtract_contact_responses(const std::vector<Contact>& contacts, const Eigen::VectorXd& P, double scale,
                                          long step, Eigen::VectorXd& x) = 0;
  // Whether the iterative coupling should superpose unit responses (A^-1 N_k') after a step's
  // first solve rather than solve again, and those responses.
  virtual bool superposes(const std::vector<Contact>& contacts) const = 0;
  virtual void contact_responses(const std::vector<Contact>& contacts, long step, std::vector<Eigen::VectorXd>& r) = 0;

  // Static correction (modal): the contacts' displacement beyond the kept modes at the step's
  // end is u_other - GR P, with GR(k, l) = N_k R N_l' and u_other_k = N_k R f_other for the
  // residual flexibility R = K^-1 - Phi Omega^-2 Phi'. None for the direct bridge.
  virtual bool corrects_statically() const { return false; }
  virtual void static_flexibility(const std::vector<Contact>& /*contacts*/, const SparseLoad& /*other*/,
                                  long /*step*/, Eigen::MatrixXd& GR, Eigen::VectorXd& u_other) {
    GR.resize(0, 0);
    u_other.resize(0);
  }

  // The start: displacement u and load f over equations(); a static start (u = K^-1 f) is
  // started without a transient.
  virtual void initialize(double t0, const Eigen::VectorXd& u, const Eigen::VectorXd& f, bool static_start) = 0;
  // Accepts the step with acceleration a under load f (unknowns); throws SolverError naming the
  // step when the response diverges.
  virtual void finish_step(const Eigen::VectorXd& a, const Eigen::VectorXd& f, long step) = 0;

  // The physical response for StepObservers (its `load` is set by the caller each step).
  virtual ResponseView& view() = 0;
  // The physical state over equations() (modal: the kept modes' part).
  virtual const DynamicState& physical_state() const = 0;

  virtual int factorizations() const = 0;  // of an effective matrix
  virtual long solves() const = 0;         // with it (or, modal, with the diagonal one)
};

}  // namespace trestle::vbi
