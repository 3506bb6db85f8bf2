#pragma once
// Time stepping of vehicles and bridge together. Both subsystems use the same
// generalized-alpha (Newmark) scheme; they meet at the wheel contacts, where the contact
// force (compression positive) is
//   tyre:  P = W + kt (z_c - z_w) + ct (dz_c/dt - dz_w/dt),   z_c = z_bridge + r (seed eqs 3, 4)
//   rigid: P = m g + m d2z_c/dt2   (a moving mass following the deck, convective terms included;
//          the road's own curvature is neglected)
//   force: P = W
// and, for a tyre, P = 0 when the formula gives tension: the wheel has left the deck (the
// seed's step 3). A moving mass is held to the deck (bilateral), as in the kernel's model.
// The bridge carries -P at the contact point through its elements' shape functions; a wheel
// mass carries P - W (its weight is balanced in the static equilibrium the DOFs start from).
//
// The step itself is taken by a CouplingScheme (coupling_scheme.hpp) chosen by name with <vbi
// coupling="...">: "iterative" (iterative_coupling.cpp, the seed's section 2.4, with a
// relaxation strategy, relaxation.hpp) or "monolithic" (monolithic_coupling.cpp), or one a
// plugin registers. At convergence the two built-in ones give the same result. The vehicles
// are VehicleSubsystems (vehicle_subsystem.hpp); which wheels press on the deck is decided in
// one place (contact_set.hpp). This class does the rest of a step: kinematics, the contact
// predictions, and the commit of both subsystems with what the scheme returned.
//
// The bridge is a BridgeSubsystem (bridge_subsystem.hpp): integrated directly (<transient
// method="direct">) or by modal superposition with a static correction at the contacts
// (method="modal"); the coupling schemes above work with either. With the correction, a tyre's
// deck displacement at the step's end is N Phi q + N R (f_other - sum_l N_l' P_l): the tyre
// force depends on it through kt, so the residual flexibility joins the deck's response to the
// contact forces, as the equivalent acceleration (kt / s) N R f (P = P_hat + s (y - a_w)).

#include <map>
#include <memory>
#include <span>
#include <vector>

#include "core/assembled_matrices.hpp"
#include "core/dof_map.hpp"
#include "core/model.hpp"
#include "core/transient_loads.hpp"
#include "plugins/vbi/bridge_subsystem.hpp"
#include "plugins/vbi/contact.hpp"
#include "plugins/vbi/contact_set.hpp"
#include "plugins/vbi/coupling_scheme.hpp"
#include "plugins/vbi/step_weights.hpp"
#include "plugins/vbi/vehicle_subsystem.hpp"
#include "plugins/vbi/vbi_problem.hpp"
#include "solvers/dense_system.hpp"
#include "solvers/time_integrator.hpp"
#include "solvers/response_guard.hpp"
#include "solvers/sparse_system.hpp"
#include "solvers/transient.hpp"

namespace trestle::vbi {

struct StepReport {
  long step = 0;
  double t = 0;
  int iterations = 0;
  double residual = 0;
  bool converged = true;
};

class CoupledRun;
class SharedBridges;

// A step observer that looks at the coupled run only: it asks each step's context for the
// run (and sees nothing of a plain run). There is one observer interface, StepObserver.
class VbiObserver : public StepObserver {
 public:
  void observe(const ResponseView& step) final;
  // After the initial state (step 0) and every committed step.
  virtual void observe(const CoupledRun& run) = 0;
};

struct CoupledStats {
  long steps = 0;          // committed steps: fewer than asked when the run was interrupted
  double t_end = 0;        // the time of the last committed step, s
  int interrupted_by = 0;  // the stop token's reason (the signal) that stopped the run early, or 0
  long total_iterations = 0;
  int max_iterations = 0;
  long unconverged_steps = 0;
  double wall_seconds = 0;
  int factorizations = 0;  // of the bridge's effective matrix
  long bridge_solves = 0;
  int bridge_modes = 0;        // modal bridge: the modes kept (0: direct)
  double bridge_top_hz = 0;    // and the highest one's frequency
  double setup_seconds = 0;    // the constructor's wall time: assembly and factor, or the modes
};

class CoupledRun final : public RunContext {
 public:
  // `bridge` gives dt, steps, integrator and damping, and the bridge's method (direct, or modal
  // with n_modes, static_correction and modal damping).
  // With `shared`, the bridge's operator (direct, or modal: its modes) comes from it (built once
  // for equal bridges and shared read-only with other runs and threads, shared_bridge.hpp);
  // results are the same. With `matrices` (a study case's, core/assembled_matrices.hpp) K and
  // M come from it; without, the run assembles them itself, the same way.
  CoupledRun(const Model& model, const DofMap& map, const VbiProblem& problem, const TransientSettings& bridge,
             SharedBridges* shared = nullptr, AssembledMatrices* matrices = nullptr);
  ~CoupledRun();

  // Throws SolverError naming step, time and quantity when the coupling does not converge
  // (on_failure="stop"), or a response becomes non-finite or diverges. Stops after the step
  // during which `stop` was requested (core/stop_token.hpp; the program's is
  // interrupt_token()), with interrupted_by set to its reason; the default token never stops.
  // Every observer sees the bridge's response, whose context is this run: each step the
  // `observers` first, then the `run_observers`.
  CoupledStats run(std::span<StepObserver* const> observers, std::span<VbiObserver* const> run_observers = {},
                   StopToken stop = {});
  // The statistics so far (for the results of a run stopped by an error).
  const CoupledStats& stats() const { return stats_; }

  const std::vector<Contact>& contacts() const { return contacts_; }
  const VbiProblem& problem() const { return problem_; }
  // The bridge's physical state over the block of equations it integrates (bridge_equations());
  // for a modal bridge the kept modes' part (no static correction).
  const DynamicState& bridge_state() const { return bridge_->physical_state(); }
  const EquationSubset& bridge_equations() const { return bridge_->equations(); }
  // The deck's deflection under contact k, static correction included (0 off the deck).
  double deck_displacement(std::size_t k) const;
  // Vehicle v's state over its DOFs (empty for vehicles without DOFs).
  const DynamicState& vehicle_state(std::size_t v) const;
  const StepReport& report() const { return report_; }
  const std::vector<ContactEvent>& events() const { return events_; }
  double time() const { return report_.t; }

 private:
  void update_kinematics(double t);
  // Also sets each tyre contact's obs row for this step.
  void contact_predictions(std::vector<double>& P_hat, std::vector<double>& s);
  void contact_load(const std::vector<double>& P, Eigen::VectorXd& f) const;  // -sum N' P, in the bridge's unknowns
  void initialize();
  void commit(long step, double t);
  // Adds the contact forces that act now to load_now_ (the loads the observers see).
  void add_contact_loads_now();

  const DofMap& map_;
  const VbiProblem& problem_;
  TransientSettings settings_;
  CouplingSettings coupling_;
  StepWeights weights_;
  std::unique_ptr<BridgeSubsystem> bridge_;
  std::unique_ptr<CouplingScheme> scheme_;
  CouplingResult result_;  // the scheme's last step
  std::vector<std::unique_ptr<VehicleSubsystem>> vehicles_;
  std::vector<Contact> contacts_;
  TransientLoads other_loads_;
  SparseLoad load_now_;
  std::vector<ContactEvent> events_;
  StepReport report_;
  CoupledStats stats_;
  // Static correction (modal bridge): this step's N R N' and N R f_other at the contacts with
  // the weight kt / s of each contact's displacement in its force, and the committed corrections.
  StaticCorrection correction_;
  std::vector<double> static_now_;
  Eigen::VectorXd f_other_, f_commit_;
};

}  // namespace trestle::vbi
