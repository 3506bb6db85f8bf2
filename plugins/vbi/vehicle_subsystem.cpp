#include "plugins/vbi/vehicle_subsystem.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cstring>

#include "core/model.hpp"
#include "plugins/vbi/contact_set.hpp"
#include "solvers/dense_system.hpp"
#include "solvers/response_guard.hpp"

namespace trestle::vbi {

namespace {

// A vehicle with DOFs: its integrator, and the inverse of its effective matrix without tyres
// (the tyres enter through the contact forces). Without DOFs: no integrator.
class LinearVehicle final : public VehicleSubsystem {
 public:
  LinearVehicle(const VehicleModel& vm, const Model& model, const TransientSettings& s, const StepWeights& q) : w_(q.w) {
    if (vm.n_dofs() == 0) return;
    system_ = std::make_unique<DenseSystem>(vm.M(), vm.C(), vm.K());
    integrator_ = make_integrator(*system_, s.dt, s.integrator);
    A_inv_ = (q.cm * vm.M() + q.cc * vm.C() + q.ck * vm.K()).inverse();
    guard_ = std::make_unique<ResponseGuard>(
        "vehicle '" + vm.id() + "'", divergence_bound(model),
        [&vm](Eigen::Index i) { return "DOF " + vm.dof_names()[static_cast<std::size_t>(i)]; });
    const Eigen::Index n = A_inv_.rows();
    zero_ = Eigen::VectorXd::Zero(n);
    load_.resize(n);
    wheel_load_.resize(n);
  }

  bool has_dofs() const override { return integrator_ != nullptr; }
  const DynamicState& state() const override { return integrator_ ? integrator_->state() : empty_; }
  double predicted_u(int dof) const override { return integrator_->predicted_u()[dof]; }
  double predicted_v(int dof) const override { return integrator_->predicted_v()[dof]; }

  void initialize(double t0, const Eigen::VectorXd& u0, const std::vector<Contact>& contacts) override {
    if (!integrator_) return;
    Eigen::VectorXd fv = Eigen::VectorXd::Zero(u0.size());
    for (std::size_t k : this->contacts()) fv[contacts[k].dof] += contacts[k].force - contacts[k].W;
    integrator_->initialize(t0, u0, Eigen::VectorXd::Zero(u0.size()), fv);
  }

  void begin_step(const std::vector<Contact>& contacts) override {
    if (!integrator_) return;
    rhs_ = integrator_->step_rhs(zero_);
    wheel_load_.setZero();
    for (std::size_t k : this->contacts()) wheel_load_[contacts[k].dof] += contacts[k].W;
    b_.noalias() = A_inv_ * (rhs_ - w_ * wheel_load_);
  }

  bool forces(const std::vector<Contact>& contacts, const std::vector<double>& P_hat, const std::vector<double>& s,
              const std::vector<double>& y, std::vector<double>& P) override;

  Linearization linearization() const override { return {&b_, &A_inv_, w_}; }

  void commit(const std::vector<Contact>& contacts, long step) override {
    if (!integrator_) return;
    load_.setZero();
    wheel_load_.setZero();
    for (std::size_t k : this->contacts()) load_[contacts[k].dof] += contacts[k].force - contacts[k].W;
    // a_v = A_inv (rhs + w E (P - W)) = b + w A_inv E P, with b = A_inv (rhs - w E W).
    for (std::size_t k : this->contacts()) wheel_load_[contacts[k].dof] += contacts[k].force;
    a_.noalias() = w_ * A_inv_ * wheel_load_;
    a_ += b_;
    guard_->check(integrator_->finish_step(a_, load_), step);
    integrator_->commit();
  }

 private:
  double w_;
  std::unique_ptr<DenseSystem> system_;
  std::unique_ptr<TimeIntegrator> integrator_;
  std::unique_ptr<ResponseGuard> guard_;
  Eigen::MatrixXd A_inv_;          // (cm M + cc C + ck K)^-1
  Eigen::VectorXd rhs_, b_;        // step right-hand side; A_inv (rhs - w E W)
  Eigen::VectorXd zero_, load_, wheel_load_;
  DynamicState empty_;
  // forces()'s workspaces, kept to reuse their storage
  Eigen::MatrixXd A_;
  Eigen::PartialPivLU<Eigen::MatrixXd> lu_;
  // The matrix lu_ factors: within a step A_ is the same at every iteration (s is the step's
  // and the set of wheels in contact rarely changes), so it is factored again only when it
  // differs, bit for bit.
  Eigen::MatrixXd A_factored_;
  Eigen::VectorXd r_, Pv_, a_;
  ContactSet set_;
};

bool LinearVehicle::forces(const std::vector<Contact>& contacts, const std::vector<double>& P_hat,
                           const std::vector<double>& s, const std::vector<double>& y, std::vector<double>& P) {
  const auto& own = this->contacts();
  if (!integrator_) {  // forces and rigid masses: explicit in y
    for (std::size_t k : own) P[k] = P_hat[k] + s[k] * y[k];
    return true;
  }
  // P_k = P_hat_k + s_k (y_k - a_w,k), a_w = b + w A_inv E P: a small system, re-solved
  // without the wheels that would pull on the deck, and with those that would press on it
  // again (a wheel in the air whose tyre the others' forces push down).
  const auto nw = static_cast<Eigen::Index>(own.size());
  set_.reset(own.size());
  const Linearization lin = linearization();
  for (int pass = 0; pass <= nw; ++pass) {
    A_.setIdentity(nw, nw);
    r_.setZero(nw);
    for (Eigen::Index i = 0; i < nw; ++i) {
      if (!set_.active(static_cast<std::size_t>(i))) continue;
      const std::size_t k = own[static_cast<std::size_t>(i)];
      const Contact& c = contacts[k];
      r_[i] = P_hat[k] + s[k] * (y[k] - b_[c.dof]);
      for (Eigen::Index j = 0; j < nw; ++j)
        if (set_.active(static_cast<std::size_t>(j)))
          A_(i, j) += s[k] * w_ * A_inv_(c.dof, contacts[own[static_cast<std::size_t>(j)]].dof);
    }
    if (A_factored_.rows() != nw || A_factored_.cols() != nw ||
        std::memcmp(A_.data(), A_factored_.data(), sizeof(double) * static_cast<std::size_t>(A_.size())) != 0) {
      lu_.compute(A_);
      A_factored_ = A_;
    }
    Pv_ = lu_.solve(r_);
    for (Eigen::Index i = 0; i < nw; ++i) P[own[static_cast<std::size_t>(i)]] = std::max(0.0, Pv_[i]);
    bool changed = false;
    for (Eigen::Index i = 0; i < nw; ++i) {
      const auto iu = static_cast<std::size_t>(i);
      const std::size_t k = own[iu];
      double trial = Pv_[i];
      if (!set_.active(iu))  // the force its tyre would take at the wheel's acceleration under the others
        trial = P_hat[k] + s[k] * (y[k] - lin.wheel_acceleration(contacts[k].dof, contacts, own, P));
      changed |= set_.revise(iu, trial);
    }
    if (!changed) return true;
  }
  return false;  // the set of wheels in contact kept changing
}

}  // namespace

std::unique_ptr<VehicleSubsystem> make_linear_vehicle(const VehicleModel& vm, const Model& model,
                                                      const TransientSettings& settings, const StepWeights& weights) {
  return std::make_unique<LinearVehicle>(vm, model, settings, weights);
}

}  // namespace trestle::vbi
