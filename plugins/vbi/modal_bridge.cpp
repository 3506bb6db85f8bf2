#include "plugins/vbi/modal_bridge.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "plugins/vbi/coupled_solver.hpp"
#include "solvers/modal_solver.hpp"
#include "solvers/static_solver.hpp"

namespace trestle::vbi {

// Displacements with the static correction of the loads that acted (contact forces included),
// as the transient's modal response does; the rows are the model's free equations.
class ModalBridge::View final : public ResponseView {
 public:
  explicit View(const ModalBridge& b) : b_(b) {}
  double displacement(int eq) const override {
    const int k = b_.op_->eqs.local(eq);
    if (k < 0) return 0.0;
    double u = b_.rows_.col(k).dot(b_.integrator_->state().u);
    if (b_.op_->correct && load) {
      const Eigen::VectorXd& r = b_.residual(k, step);
      for (std::size_t i = 0; i < load->free_eq.size(); ++i)
        if (const int j = b_.op_->eqs.local(load->free_eq[i]); j >= 0) u += r[j] * load->free_value[i];
    }
    return u;
  }
  double velocity(int eq) const override { return modal(eq, b_.integrator_->state().v); }
  double acceleration(int eq) const override { return modal(eq, b_.integrator_->state().a); }

 private:
  double modal(int eq, const Eigen::VectorXd& q) const {
    const int k = b_.op_->eqs.local(eq);
    return k < 0 ? 0.0 : b_.rows_.col(k).dot(q);
  }
  const ModalBridge& b_;
};

ModalBridge::ModalBridge(const Model& model, const DofMap& map, ExcitedBlock block, const TransientSettings& s,
                         const std::vector<int>& reached)
    : ModalBridge(model, make_modal_operator(model, map, std::move(block), s, reached), s) {}

ModalBridge::ModalBridge(const Model& model, std::shared_ptr<const ModalOperator> op, const TransientSettings& s)
    : op_(std::move(op)), phi_(op_->phi), rows_(op_->rows), omega2_(op_->omega2) {
  system_ = std::make_unique<DiagonalSystem>(op_->damping, omega2_);
  integrator_ = make_integrator(*system_, s.dt, s.integrator);
  guard_ = std::make_unique<ResponseGuard>("bridge", divergence_bound(model) * op_->mass_scale, [this](Eigen::Index k) {
    return "the coordinate of mode " + std::to_string(k + 1) + " (" + std::to_string(frequency_hz(k)) + " Hz)";
  });
  const auto n = static_cast<std::size_t>(op_->eqs.size());
  slot_.assign(n, -1);
  residual_limit_ = std::max<std::size_t>(64, (std::size_t{64} << 20) / sizeof(double) / std::max<std::size_t>(1, n));
  view_ = std::make_unique<View>(*this);
}

ModalBridge::~ModalBridge() = default;

double ModalBridge::frequency_hz(Eigen::Index mode) const {
  return std::sqrt(std::max(0.0, omega2_[mode])) / (2 * std::numbers::pi);
}

void ModalBridge::modal_row(const std::vector<int>& eq, const std::vector<double>& w, Eigen::VectorXd& row) const {
  row.setZero(phi_.cols());
  for (std::size_t i = 0; i < eq.size(); ++i) row += w[i] * rows_.col(eq[i]);
}

double ModalBridge::row_value(const std::vector<int>& eq, const std::vector<double>& w, const Eigen::VectorXd& x) const {
  double s = 0;
  for (std::size_t i = 0; i < eq.size(); ++i) s += w[i] * rows_.col(eq[i]).dot(x);
  return s;
}

namespace {
// a += wa x and b += wb x over n entries; the three do not overlap, which lets the compiler
// vectorize the loop without checking.
void add_two_rows(Eigen::Index n, const double* __restrict x, double wa, double* __restrict a, double wb,
                  double* __restrict b) {
  for (Eigen::Index p = 0; p < n; ++p) a[p] += wa * x[p], b[p] += wb * x[p];
}
}  // namespace

void ModalBridge::prepare_rows(Contact& c) const {
  // modal_row for each of the rows, in one pass over the contact's equations (the same sums).
  const bool curvature = c.kind == ContactKind::rigid;  // only a moving mass reads its curvature
  c.bridge_shape.setZero(phi_.cols());
  c.bridge_slope.setZero(phi_.cols());
  if (curvature)
    c.bridge_curvature.setZero(phi_.cols());
  else
    c.bridge_curvature.resize(0);
  // Entry by entry as Eigen's `row += w * column` (so the same values), the two rows in one
  // loop: fewer instructions than an expression a row.
  const Eigen::Index m = phi_.cols();
  double* shape = c.bridge_shape.data();
  double* slope = c.bridge_slope.data();
  for (std::size_t i = 0; i < c.eq.size(); ++i) {
    const double* column = rows_.data() + static_cast<Eigen::Index>(c.eq[i]) * rows_.rows();
    add_two_rows(m, column, c.shape[i], shape, c.slope[i], slope);
    if (curvature) c.bridge_curvature += c.curvature[i] * rows_.col(c.eq[i]);
  }
  c.bridge_obs = c.bridge_shape;  // obs starts as the shape (CoupledRun::update_kinematics)
}

void ModalBridge::prepare_obs(Contact& c, double a_slope, double a_curvature) const {
  c.bridge_obs = c.bridge_shape + a_slope * c.bridge_slope;
  if (a_curvature != 0) c.bridge_obs += a_curvature * c.bridge_curvature;
}

const Eigen::VectorXd& ModalBridge::contact_row(const Contact& c, ContactRow which, Eigen::VectorXd& row) const {
  const Eigen::VectorXd& kept = which == ContactRow::shape       ? c.bridge_shape
                                : which == ContactRow::slope     ? c.bridge_slope
                                : which == ContactRow::curvature ? c.bridge_curvature
                                                                 : c.bridge_obs;
  if (kept.size() == phi_.cols()) return kept;
  const std::vector<double>& w = which == ContactRow::shape       ? c.shape
                                 : which == ContactRow::slope     ? c.slope
                                 : which == ContactRow::curvature ? c.curvature
                                                                  : c.obs;
  modal_row(c.eq, w, row);
  return row;
}

double ModalBridge::contact_value(const Contact& c, ContactRow row, const Eigen::VectorXd& x) const {
  return contact_row(c, row, row_).dot(x);
}

void ModalBridge::subtract_contact_load(const Contact& c, double scale, double P, Eigen::VectorXd& f) const {
  f -= (scale * P) * contact_row(c, ContactRow::shape, row_);
}

void ModalBridge::other_load(const SparseLoad& load, Eigen::VectorXd& f) const {
  f.setZero(phi_.cols());
  for (std::size_t i = 0; i < load.free_eq.size(); ++i) {
    const int k = op_->eqs.local(load.free_eq[i]);
    if (k < 0) throw std::logic_error("a load on an equation outside the excited block");
    f += load.free_value[i] * rows_.col(k);
  }
}

void ModalBridge::solve_effective(const Eigen::VectorXd& b, Eigen::VectorXd& x) {
  system_->solve_effective(b, x);
  ++solves_;
}

void ModalBridge::contact_flexibility(const std::vector<Contact>& contacts, long /*step*/, Eigen::MatrixXd& G) {
  const auto nc = static_cast<Eigen::Index>(contacts.size());
  // G = Psi' D^-1 N with the contacts' observation and load rows in modal coordinates.
  Eigen::MatrixXd Psi(phi_.cols(), nc), Z(phi_.cols(), nc);
  for (Eigen::Index k = 0; k < nc; ++k) {
    const Contact& c = contacts[static_cast<std::size_t>(k)];
    Psi.col(k) = contact_row(c, ContactRow::obs, row_);
    system_->solve_effective(contact_row(c, ContactRow::shape, row_), z_);
    Z.col(k) = z_;
  }
  G.noalias() = Psi.transpose() * Z;
}

void ModalBridge::subtract_contact_responses(const std::vector<Contact>& contacts, const Eigen::VectorXd& P,
                                             double scale, long /*step*/, Eigen::VectorXd& x) {
  load_.setZero(phi_.cols());
  for (std::size_t l = 0; l < contacts.size(); ++l)
    if (const double p = P[static_cast<Eigen::Index>(l)]; p != 0) subtract_contact_load(contacts[l], scale, p, load_);
  system_->solve_effective(load_, z_);
  x += z_;
}

void ModalBridge::contact_responses(const std::vector<Contact>& contacts, long /*step*/,
                                    std::vector<Eigen::VectorXd>& r) {
  r.resize(contacts.size());
  for (std::size_t k = 0; k < contacts.size(); ++k) {
    system_->solve_effective(contact_row(contacts[k], ContactRow::shape, row_), r[k]);
  }
}

const Eigen::VectorXd& ModalBridge::residual(int eq, long step) const {
  if (const int k = op_->residual_slot.empty() ? -1 : op_->residual_slot[static_cast<std::size_t>(eq)]; k >= 0)
    return op_->residual[static_cast<std::size_t>(k)];  // made with the operator
  if (const int k = slot_[static_cast<std::size_t>(eq)]; k >= 0) {
    Residual& r = *residual_[static_cast<std::size_t>(k)];
    r.step = step;
    return r.r;
  }
  if (residual_.size() >= residual_limit_) {  // drop those not used this step or the last
    std::erase_if(residual_, [&](const auto& r) { return r->step < step - 1; });
    std::fill(slot_.begin(), slot_.end(), -1);
    for (std::size_t k = 0; k < residual_.size(); ++k) slot_[static_cast<std::size_t>(residual_[k]->eq)] = static_cast<int>(k);
  }
  auto entry = std::make_unique<Residual>(Residual{eq, Eigen::VectorXd(), step});
  residual_flexibility(*op_, eq, workspace_, unit_, entry->r);
  slot_[static_cast<std::size_t>(eq)] = static_cast<int>(residual_.size());
  residual_.push_back(std::move(entry));
  return residual_.back()->r;
}

namespace {
// a' B b for a block B stored by rows; the sizes a wheel on a beam line (4) and on a grillage
// (8, two members) has are unrolled at compile time, which a step's 55 blocks of ten wheels
// make worth it (a third of the static correction's cost).
template <int NA, int NB>
double bilinear_fixed(const double* a, const double* B, const double* b) {
  using Block = Eigen::Matrix<double, NA, NB, Eigen::RowMajor>;
  return Eigen::Map<const Eigen::Matrix<double, NA, 1>>(a).dot(Eigen::Map<const Block>(B) *
                                                               Eigen::Map<const Eigen::Matrix<double, NB, 1>>(b));
}
double bilinear(const std::vector<double>& a, const std::vector<double>& B, const std::vector<double>& b) {
  const std::size_t na = a.size(), nb = b.size();
  if (na == 8 && nb == 8) return bilinear_fixed<8, 8>(a.data(), B.data(), b.data());
  if (na == 4 && nb == 4) return bilinear_fixed<4, 4>(a.data(), B.data(), b.data());
  double g = 0;
  for (std::size_t i = 0; i < na; ++i) {
    double s = 0;
    for (std::size_t j = 0; j < nb; ++j) s += b[j] * B[i * nb + j];
    g += a[i] * s;
  }
  return g;
}
}  // namespace

void ModalBridge::static_flexibility(const std::vector<Contact>& contacts, const SparseLoad& other, long step,
                                     Eigen::MatrixXd& GR, Eigen::VectorXd& u_other) {
  const std::size_t n = contacts.size();
  const auto nc = static_cast<Eigen::Index>(n);
  GR.setZero(nc, nc);
  u_other.setZero(nc);
  if (block_eqs_.size() != n) block_eqs_.assign(n, {}), blocks_.assign(n * n, {}), moved_.assign(n, 0);
  for (std::size_t k = 0; k < n; ++k)
    if ((moved_[k] = contacts[k].eq != block_eqs_[k])) block_eqs_[k] = contacts[k].eq;
  // GR is symmetric (so is R): its upper triangle, mirrored.
  for (std::size_t k = 0; k < n; ++k) {
    const Contact& c = contacts[k];
    for (std::size_t l = k; l < n; ++l) {
      const Contact& d = contacts[l];
      std::vector<double>& block = blocks_[k * n + l];
      const std::size_t m = d.eq.size();
      if (moved_[k] || moved_[l]) {
        block.resize(c.eq.size() * m);
        for (std::size_t i = 0; i < c.eq.size(); ++i) {
          const Eigen::VectorXd& r = residual(c.eq[i], step);
          for (std::size_t j = 0; j < m; ++j) block[i * m + j] = r[d.eq[j]];
        }
      }
      const double g = bilinear(c.shape, block, d.shape);
      GR(static_cast<Eigen::Index>(k), static_cast<Eigen::Index>(l)) = g;
      GR(static_cast<Eigen::Index>(l), static_cast<Eigen::Index>(k)) = g;
    }
  }
  if (other.free_eq.empty()) return;
  for (std::size_t k = 0; k < n; ++k) {
    const Contact& c = contacts[k];
    for (std::size_t i = 0; i < c.eq.size(); ++i) {
      const Eigen::VectorXd& r = residual(c.eq[i], step);
      double s = 0;
      for (std::size_t e = 0; e < other.free_eq.size(); ++e)
        if (const int j = op_->eqs.local(other.free_eq[e]); j >= 0) s += r[j] * other.free_value[e];
      u_other[static_cast<Eigen::Index>(k)] += c.shape[i] * s;
    }
  }
}

void ModalBridge::initialize(double t0, const Eigen::VectorXd& u, const Eigen::VectorXd& f, bool static_start) {
  const Eigen::VectorXd p = phi_.transpose() * f;
  // A static start is the modal static equilibrium (no start-up transient); the truncated
  // modes' share of u is the static correction's.
  const Eigen::VectorXd q =
      static_start ? Eigen::VectorXd(p.cwiseQuotient(omega2_)) : Eigen::VectorXd(phi_.transpose() * (op_->M.selfadjointView<Eigen::Lower>() * u));
  integrator_->initialize(t0, q, Eigen::VectorXd::Zero(q.size()), p);
}

void ModalBridge::finish_step(const Eigen::VectorXd& a, const Eigen::VectorXd& f, long step) {
  guard_->check(integrator_->finish_step(a, f), step);
  integrator_->commit();
}

ResponseView& ModalBridge::view() { return *view_; }

const DynamicState& ModalBridge::physical_state() const {
  const DynamicState& q = integrator_->state();
  if (q.t != physical_t_ || physical_.u.size() == 0) {
    physical_.t = q.t;
    physical_.u.noalias() = phi_ * q.u;
    physical_.v.noalias() = phi_ * q.v;
    physical_.a.noalias() = phi_ * q.a;
    physical_t_ = q.t;
  }
  return physical_;
}

}  // namespace trestle::vbi
