#include "plugins/vbi/coupled_solver.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "core/assembly.hpp"
#include "plugins/vbi/direct_bridge.hpp"
#include "plugins/vbi/modal_bridge.hpp"
#include "plugins/vbi/nonlinear_vehicle.hpp"
#include "solvers/cholmod_factor.hpp"
#include "solvers/excited_equations.hpp"
#include "plugins/vbi/shared_bridge.hpp"
#include "solvers/static_solver.hpp"

namespace trestle::vbi {

namespace {

double dot(const Contact& c, const Eigen::VectorXd& x) {
  double s = 0;
  for (std::size_t i = 0; i < c.eq.size(); ++i) s += c.shape[i] * x[c.eq[i]];
  return s;
}


// -sum N' P over the bridge's equations (a static start works on them, whatever the bridge).
void physical_contact_load(const std::vector<Contact>& contacts, const std::vector<double>& P, Eigen::VectorXd& f) {
  for (std::size_t k = 0; k < contacts.size(); ++k)
    for (std::size_t i = 0; i < contacts[k].eq.size(); ++i) f[contacts[k].eq[i]] -= contacts[k].shape[i] * P[k];
}

// The scheme <vbi coupling> chose, or for settings not read from a deck the built-in one of
// that name.
std::unique_ptr<CouplingScheme> make_scheme(const CouplingSettings& c) {
  if (c.create_scheme) return c.create_scheme(c);
  CouplingSchemes builtin;
  builtin.add("iterative", iterative_coupling());
  builtin.add("monolithic", monolithic_coupling());
  return builtin.get(c.method, {}).create(c);
}

}  // namespace

CoupledRun::CoupledRun(const Model& model, const DofMap& map, const VbiProblem& problem, const TransientSettings& s,
                       SharedBridges* shared, AssembledMatrices* matrices)
    : map_(map), problem_(problem), settings_(s), coupling_(problem.coupling), weights_(StepWeights::from(s)),
      other_loads_(model, map, CouplingSettings::gravity) {
  const auto start = std::chrono::steady_clock::now();
  if (other_loads_.has_moving_masses())
    throw ModelError("moving masses of <moving_load> cannot be combined with vehicles; use a moving_mass vehicle type");
  // Only the deck motion the wheels and loads can excite is integrated, as one block of
  // equations (equation_subset.hpp); the full matrices live only until it is cut out.
  std::vector<int> seeds;
  other_loads_.add_loaded_equations(seeds);
  for (const VehiclePlacement& v : problem.vehicles)
    for (const auto& lane : v.wheel_lanes) add_lane_equations(map, *lane, seeds);
  // A run and a study's case of the same deck cut the block from full K and M alike (the
  // case's `matrices` keep theirs for its other uses; a run's own go when it is cut out).
  ExcitedBlock block = [&] {
    if (matrices) return assemble_excited_block(*matrices, seeds);
    AssembledMatrices own(model, map);
    return assemble_excited_block(own, seeds);
  }();
  if (s.method == TransientMethod::modal) {
    auto modal = shared ? std::make_unique<ModalBridge>(model, shared->modal(model, map, std::move(block), s, seeds), s)
                        : std::make_unique<ModalBridge>(model, map, std::move(block), s, seeds);
    stats_.bridge_modes = static_cast<int>(modal->n_modes());
    stats_.bridge_top_hz = modal->frequency_hz(modal->n_modes() - 1);
    bridge_ = std::move(modal);
  } else if (shared) {
    bridge_ = std::make_unique<DirectBridge>(model, map, shared->direct(map, std::move(block), s), s);
  } else {
    bridge_ = std::make_unique<DirectBridge>(model, map, std::move(block), s);
  }

  for (std::size_t v = 0; v < problem.vehicles.size(); ++v) {
    const VehicleModel& vm = *problem.vehicles[v].model;
    auto run = vm.nonlinear() ? make_nonlinear_vehicle(vm, model, s, weights_) : make_linear_vehicle(vm, model, s, weights_);
    for (std::size_t k = 0; k < vm.n_wheels(); ++k) {
      Contact c;
      c.vehicle = v;
      c.wheel = k;
      c.kind = vm.contact();
      c.W = vm.static_load(k);
      c.kt = vm.wheel(k).tyre_k;
      c.ct = vm.wheel(k).tyre_c;
      c.mass = vm.wheel(k).mass;
      c.dof = vm.wheel_dof(k);
      run->add_contact(contacts_.size());
      contacts_.push_back(std::move(c));
    }
    vehicles_.push_back(std::move(run));
  }
  scheme_ = make_scheme(coupling_);
  stats_.setup_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

CoupledRun::~CoupledRun() = default;

const DynamicState& CoupledRun::vehicle_state(std::size_t v) const {
  return vehicles_[v]->state();
}

double CoupledRun::deck_displacement(std::size_t k) const {
  const Contact& c = contacts_[k];
  const double z = bridge_->contact_value(c, ContactRow::shape, bridge_->integrator().state().u);
  return k < static_now_.size() ? z + static_now_[k] : z;
}

void CoupledRun::update_kinematics(double t) {
  for (Contact& c : contacts_) {
    const VehiclePlacement& v = problem_.vehicles[c.vehicle];
    c.position = v.wheel_position(c.wheel, t);
    const RoadProfile& road = v.track[c.wheel] == 0 ? *v.road->left : *v.road->right;
    c.road = road.elevation(c.position);
    c.rate = v.wheel_rate(t);
    c.rate_change = v.wheel_rate_change(t);
    c.road_rate = road.slope(c.position) * c.rate;
    v.wheel_lanes[c.wheel]->locate(c.position, c.point);
    c.on_deck = c.point.on_deck();
    deck_point_rows(map_, c.point, c);
    bridge_->equations().to_local(c);
    c.obs = c.shape;
    bridge_->prepare_rows(c);
  }
}

// P = P_hat + s (y - a_w) is each contact force as a function of the step-end accelerations of
// the deck point (y) and of the wheel mass (a_w), from the integrators' predictors.
void CoupledRun::contact_predictions(std::vector<double>& P_hat, std::vector<double>& s) {
  const double b = weights_.beta_dt2, g = weights_.gamma_dt;
  const Eigen::VectorXd& ub = bridge_->integrator().predicted_u();
  const Eigen::VectorXd& vb = bridge_->integrator().predicted_v();
  P_hat.resize(contacts_.size());
  s.resize(contacts_.size());
  for (std::size_t k = 0; k < contacts_.size(); ++k) {
    Contact& c = contacts_[k];
    switch (c.kind) {
      case ContactKind::force:
        P_hat[k] = c.W, s[k] = 0;
        break;
      case ContactKind::rigid: {
        // P = m g + m d2z_c/dt2, d2z_c/dt2 = N a + 2 s' N' v + (s'^2 N'' + s'' N') u at the step's end.
        if (!c.on_deck) {
          P_hat[k] = c.W, s[k] = 0;
          break;
        }
        const double s2 = c.rate * c.rate;
        P_hat[k] = c.W + c.mass * (2 * c.rate * bridge_->contact_value(c, ContactRow::slope, vb) +
                                   s2 * bridge_->contact_value(c, ContactRow::curvature, ub) +
                                   c.rate_change * bridge_->contact_value(c, ContactRow::slope, ub));
        s[k] = c.mass;
        for (std::size_t i = 0; i < c.eq.size(); ++i)
          c.obs[i] = c.shape[i] + 2 * c.rate * g * c.slope[i] + b * (s2 * c.curvature[i] + c.rate_change * c.slope[i]);
        bridge_->prepare_obs(c, 2 * c.rate * g + b * c.rate_change, b * s2);
        break;
      }
      case ContactKind::tyre: {
        // The contact point moves along the deflected deck: dz_c/dt = N v + (ds/dt) N' u + dr/dt.
        const VehicleSubsystem& vi = *vehicles_[c.vehicle];
        const double zc = bridge_->contact_value(c, ContactRow::shape, ub) + c.road;
        const double vc = bridge_->contact_value(c, ContactRow::shape, vb) +
                          c.rate * bridge_->contact_value(c, ContactRow::slope, ub) + c.road_rate;
        P_hat[k] = c.W + c.kt * (zc - vi.predicted_u(c.dof)) + c.ct * (vc - vi.predicted_v(c.dof));
        s[k] = c.kt * b + c.ct * g;
        // P = P_hat + s (obs . a_b - a_w): the convective term adds ct ds/dt beta dt^2 N' a_b.
        const double a_slope = s[k] > 0 ? c.ct * c.rate * b / s[k] : 0.0;
        for (std::size_t i = 0; i < c.eq.size(); ++i) c.obs[i] = c.shape[i] + a_slope * c.slope[i];
        bridge_->prepare_obs(c, a_slope, 0.0);
        break;
      }
    }
  }
}

void CoupledRun::contact_load(const std::vector<double>& P, Eigen::VectorXd& f) const {
  for (std::size_t k = 0; k < contacts_.size(); ++k) bridge_->subtract_contact_load(contacts_[k], 1.0, P[k], f);
}


void CoupledRun::initialize() {
  // The start is found on the bridge's equations (physical), whatever its unknowns.
  const EquationSubset& eqs = bridge_->equations();
  const auto n = eqs.size();
  update_kinematics(settings_.t0);
  for (Contact& c : contacts_) c.force = c.W;
  Eigen::VectorXd u_b = Eigen::VectorXd::Zero(n);
  other_loads_.evaluate(settings_.t0, load_now_);
  Eigen::VectorXd f_phys = Eigen::VectorXd::Zero(n);
  eqs.scatter(load_now_, f_phys);
  std::vector<Eigen::VectorXd> u_v(vehicles_.size());
  CholmodFactor K;
  if (coupling_.initial_static) factor_stiffness(bridge_->stiffness(), map_, K, &eqs);
  // Vehicles settle on the deck (and, for a static start, the deck deflects under them, which
  // moves the wheels: a fixed point of a few rounds).
  for (int round = 0; round < 200; ++round) {
    double change = 0;
    for (std::size_t v = 0; v < vehicles_.size(); ++v) {
      const VehicleModel& vm = *problem_.vehicles[v].model;
      if (vm.n_dofs() == 0) continue;
      Eigen::VectorXd z(static_cast<Eigen::Index>(vm.n_wheels()));
      for (std::size_t i = 0; i < vehicles_[v]->contacts().size(); ++i) {
        const Contact& c = contacts_[vehicles_[v]->contacts()[i]];
        z[static_cast<Eigen::Index>(i)] = dot(c, u_b) + c.road;
      }
      u_v[v] = vm.settle(z);
      for (std::size_t i = 0; i < vehicles_[v]->contacts().size(); ++i) {
        Contact& c = contacts_[vehicles_[v]->contacts()[i]];
        c.force = c.W + c.kt * (z[static_cast<Eigen::Index>(i)] - u_v[v][c.dof]);
      }
    }
    if (!coupling_.initial_static) break;
    Eigen::VectorXd f = f_phys;
    std::vector<double> P(contacts_.size());
    for (std::size_t k = 0; k < contacts_.size(); ++k) P[k] = contacts_[k].force;
    physical_contact_load(contacts_, P, f);
    const Eigen::VectorXd u_new = K.solve(f);
    change = (u_new - u_b).lpNorm<Eigen::Infinity>() / std::max(u_new.lpNorm<Eigen::Infinity>(), 1e-300);
    u_b = u_new;
    if (change < 1e-13) break;
  }
  std::vector<double> P(contacts_.size());
  for (std::size_t k = 0; k < contacts_.size(); ++k) P[k] = contacts_[k].force;
  Eigen::VectorXd f0 = f_phys;
  physical_contact_load(contacts_, P, f0);
  bridge_->initialize(settings_.t0, u_b, f0, coupling_.initial_static);
  bridge_->other_load(load_now_, f_other_);
  // The deck under the wheels beyond the kept modes (modal bridge): what the start has there.
  static_now_.assign(contacts_.size(), 0.0);
  if (bridge_->corrects_statically())
    for (std::size_t k = 0; k < contacts_.size(); ++k)
      static_now_[k] = dot(contacts_[k], u_b) -
                       bridge_->contact_value(contacts_[k], ContactRow::shape, bridge_->integrator().state().u);
  for (std::size_t v = 0; v < vehicles_.size(); ++v) vehicles_[v]->initialize(settings_.t0, u_v[v], contacts_);
  for (Contact& c : contacts_) c.in_contact = c.force > 0 || c.kind != ContactKind::tyre;
}

void CoupledRun::add_contact_loads_now() {
  for (const Contact& c : contacts_) {
    for (std::size_t i = 0; i < c.eq.size(); ++i)
      if (c.shape[i] != 0)
        load_now_.free_eq.push_back(bridge_->equations().full(c.eq[i])), load_now_.free_value.push_back(-c.shape[i] * c.force);
    for (std::size_t i = 0; i < c.fixed_index.size(); ++i)
      load_now_.fixed_index.push_back(c.fixed_index[i]), load_now_.fixed_value.push_back(-c.fixed_shape[i] * c.force);
    add_deck_point_forces(c.point, c.force, load_now_.point_forces);
  }
}

void CoupledRun::commit(long step, double t) {
  // Bridge: the load that acted, for the next step's alpha_f term and for the observers'
  // reactions (load_now_ holds the other loads at t; the contact forces join it, those over a
  // support going straight into it).
  Eigen::VectorXd& f = f_commit_;
  f = f_other_;
  const std::vector<double>& P = result_.forces;  // = the contacts' forces
  contact_load(P, f);
  add_contact_loads_now();
  bridge_->finish_step(result_.deck_acceleration, f, step);
  if (correction_.on) {
    static_now_.assign(contacts_.size(), 0.0);
    for (std::size_t k = 0; k < contacts_.size(); ++k) {
      double u = correction_.other[static_cast<Eigen::Index>(k)];
      for (std::size_t l = 0; l < contacts_.size(); ++l)
        u -= correction_.flex(static_cast<Eigen::Index>(k), static_cast<Eigen::Index>(l)) * P[l];
      static_now_[k] = u;
    }
  }
  stats_.bridge_solves = bridge_->solves();
  for (auto& v : vehicles_) v->commit(contacts_, step);
  record_contact_changes(contacts_, t, events_);
}

void VbiObserver::observe(const ResponseView& step) {
  if (const CoupledRun* run = step.context_as<CoupledRun>()) observe(*run);
}

CoupledStats CoupledRun::run(std::span<StepObserver* const> bridge_observers, std::span<VbiObserver* const> run_observers,
                             StopToken stop) {
  std::vector<StepObserver*> observers(bridge_observers.begin(), bridge_observers.end());
  observers.insert(observers.end(), run_observers.begin(), run_observers.end());
  constexpr long max_warnings = 10;  // of steps that did not converge, printed
  const auto start = std::chrono::steady_clock::now();
  initialize();
  add_contact_loads_now();  // the initial state's observers see the wheel loads too (reactions)
  ResponseView& view = bridge_->view();
  auto notify = [&](long step, double t) {
    view.step = step;
    view.t = t;
    view.load = &load_now_;
    view.context = this;
    for (StepObserver* o : observers) o->observe(view);
  };
  report_ = {0, settings_.t0, 0, 0, true};
  notify(0, settings_.t0);
  std::vector<double> P_hat, s;
  Eigen::VectorXd rhs_b;
  correction_.on = bridge_->corrects_statically();
  for (long step = 1; step <= settings_.n_steps; ++step) {
    const double t = settings_.t0 + static_cast<double>(step) * settings_.dt;
    report_.step = step;
    report_.t = t;
    update_kinematics(t);
    other_loads_.evaluate(t, load_now_);
    bridge_->other_load(load_now_, f_other_);
    rhs_b = bridge_->integrator().step_rhs(f_other_);
    for (auto& v : vehicles_) v->begin_step(contacts_);
    contact_predictions(P_hat, s);
    if (correction_.on) {
      bridge_->static_flexibility(contacts_, load_now_, step, correction_.flex, correction_.other);
      correction_.weight.assign(contacts_.size(), 0.0);
      for (std::size_t k = 0; k < contacts_.size(); ++k)
        if (contacts_[k].kind == ContactKind::tyre && s[k] > 0) correction_.weight[k] = contacts_[k].kt / s[k];
    }
    scheme_->step({*bridge_, vehicles_, contacts_, P_hat, s, rhs_b, correction_, weights_, step, t}, result_);
    for (std::size_t k = 0; k < contacts_.size(); ++k) contacts_[k].force = result_.forces[k];
    report_.iterations = result_.iterations;
    report_.residual = result_.residual;
    report_.converged = result_.converged;
    stats_.total_iterations += report_.iterations;
    stats_.max_iterations = std::max(stats_.max_iterations, report_.iterations);
    if (!report_.converged) {
      ++stats_.unconverged_steps;
      char at[96];
      std::snprintf(at, sizeof at, "coupling did not converge at step %ld, t = %.6g s: ", step, t);
      const std::string msg = at + scheme_->failure(result_);
      if (coupling_.stop_on_failure) throw SolverError(msg);
      if (stats_.unconverged_steps <= max_warnings)
        std::fprintf(stderr, "trestle: warning: %s%s\n", msg.c_str(),
                     stats_.unconverged_steps == max_warnings ? "; further steps that do not converge are only counted "
                                                                 "(unconverged_steps in the summary)"
                                                               : "");
    }
    commit(step, t);
    // load_now_ now holds the loads that acted, contact forces included.
    notify(step, t);
    stats_.steps = step;
    stats_.t_end = t;
    if ((stats_.interrupted_by = stop.reason()) != 0) break;
  }
  stats_.factorizations = bridge_->factorizations();
  stats_.bridge_solves = bridge_->solves();
  stats_.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return stats_;
}

}  // namespace trestle::vbi
