#include "plugins/vbi/bilinear_quarter_car.hpp"

#include <optional>
#include <stdexcept>
#include <string>

#include "core/schema_binding.hpp"
#include "plugins/vbi/register_vbi.hpp"

namespace trestle::vbi {

void BilinearSpring::force(double d, double& F, double& k) const {
  if (d < -compression_travel) {
    F = -k1 * compression_travel + k2 * (d + compression_travel), k = k2;
  } else if (d > rebound_travel) {
    F = k1 * rebound_travel + k2 * (d - rebound_travel), k = k2;
  } else {
    F = k1 * d, k = k1;
  }
  if (d < -bump_stop_gap) F += bump_stop_k * (d + bump_stop_gap), k += bump_stop_k;
}

BilinearQuarterCar::BilinearQuarterCar(VehicleSpec spec, BilinearSpring spring, double gravity)
    : VehicleModel(std::move(spec), gravity), spring_(spring) {
  const VehicleSpec& s = this->spec();
  if (s.wheels.size() != 1 || s.pitch || s.roll || s.body_on_tyre || s.rail || s.trailer || s.contact != ContactKind::tyre)
    throw std::invalid_argument("vehicle '" + s.id + "': a bilinear quarter car is one body on one suspended wheel");
  if (s.wheels[0].suspension_k != spring.k1)
    throw std::invalid_argument("vehicle '" + s.id + "': its suspension_k must be the spring's k1 (the static tangent)");
}

void BilinearQuarterCar::internal_forces(const Eigen::VectorXd& u, const Eigen::VectorXd& v, Eigen::VectorXd& f,
                                         Eigen::MatrixXd* K_t, Eigen::MatrixXd* C_t) const {
  // DOFs: body bounce (0), wheel (1); the suspension's stretch is u0 - u1.
  double F = 0, k = 0;
  spring_.force(u[0] - u[1], F, k);
  const double c = wheel(0).suspension_c;
  const double pull = F + c * (v[0] - v[1]);  // on the body downwards, on the wheel upwards
  f.resize(2);
  f << pull, -pull;
  if (K_t) *K_t = (Eigen::MatrixXd(2, 2) << k, -k, -k, k).finished();
  if (C_t) *C_t = C();
}

std::shared_ptr<const VehicleModel> BilinearQuarterCar::with_spec(VehicleSpec spec, double gravity) const {
  return std::make_shared<const BilinearQuarterCar>(std::move(spec), spring_, gravity);
}

namespace {

struct BilinearInput {
  std::string id;
  double body_mass = 0, wheel_mass = 0, cs = 0, kt = 0, ct = 0;
  BilinearSpring spring;  // a travel or gap not given stays none
  std::optional<double> ks_beyond;
};

// The travels and the bump stop, which build_bilinear_quarter_car checks for presence.
const FieldBinding<BilinearSpring>& spring_limits_binding() {
  static const auto b = [] {
    FieldBinding<BilinearSpring> limits("", "");
    limits.real("compression_travel", &BilinearSpring::compression_travel, "m",
                "Compression from the static ride height at which ks_beyond takes over.")
        .optional()
        .positive();
    limits.real("rebound_travel", &BilinearSpring::rebound_travel, "m",
                "Extension from the static ride height at which ks_beyond takes over.")
        .optional()
        .positive();
    limits.real("bump_stop_gap", &BilinearSpring::bump_stop_gap, "m",
                "Compression from the static ride height at which the bump stop touches.")
        .optional()
        .non_negative();
    limits.real("bump_stop_k", &BilinearSpring::bump_stop_k, "N/m", "Bump stop stiffness, added to the spring's once it touches.")
        .optional()
        .positive();
    return limits;
  }();
  return b;
}

const FieldBinding<BilinearInput>& bilinear_quarter_car_binding() {
  static const auto b = [] {
    using B = BilinearInput;
    FieldBinding<B> s("bilinear_quarter_car",
                      "Vehicle type: a quarter car (2 DOFs: body bounce, wheel hop) whose suspension spring has stiffness ks "
                      "within a travel from the static ride height and ks_beyond past it, in compression and/or rebound, with "
                      "an optional bump stop; the dashpot is linear. Solved by Newton within each step.");
    FieldBinding<BilinearSpring> spring("", "");
    s.text("id", &B::id, "Name of the vehicle type, used by <vehicle type=...>.");
    s.real("body_mass", &B::body_mass, "kg", "Sprung (body) mass.").positive();
    s.real("wheel_mass", &B::wheel_mass, "kg", "Unsprung mass.").positive();
    spring.real("ks", &BilinearSpring::k1, "N/m", "Suspension stiffness k1, within the travels (and at the static equilibrium).")
        .positive();
    s.include(spring, [](B& in) -> BilinearSpring& { return in.spring; });
    s.real("ks_beyond", &B::ks_beyond, "N/m", "Suspension stiffness k2 past compression_travel or rebound_travel.")
        .optional()
        .positive();
    s.include(spring_limits_binding(), [](B& in) -> BilinearSpring& { return in.spring; });
    s.real("cs", &B::cs, "N*s/m", "Suspension damping.").defaults_to("0").non_negative();
    s.real("kt", &B::kt, "N/m", "Tyre stiffness.").positive();
    s.real("ct", &B::ct, "N*s/m", "Tyre damping.").defaults_to("0").non_negative();
    return s;
  }();
  return b;
}

void build_bilinear_quarter_car(const ItemInput& in, Model& model) {
  const ParamValues& p = in.params;
  BilinearInput b = bilinear_quarter_car_binding().read(p);
  const auto& limits = spring_limits_binding();
  const bool travel = limits.given(p, &BilinearSpring::compression_travel) || limits.given(p, &BilinearSpring::rebound_travel);
  if (travel != b.ks_beyond.has_value())
    throw InputError(travel ? in.where : bilinear_quarter_car_binding().where(p, &BilinearInput::ks_beyond),
                     travel ? "bilinear_quarter_car: a travel needs ks_beyond, the stiffness past it"
                            : "bilinear_quarter_car: ks_beyond needs compression_travel and/or rebound_travel");
  const bool gap = limits.given(p, &BilinearSpring::bump_stop_gap);
  if (gap != limits.given(p, &BilinearSpring::bump_stop_k))
    throw InputError(in.where, "bilinear_quarter_car: a bump stop needs both bump_stop_gap and bump_stop_k");
  if (!travel && !gap)
    throw InputError(in.where, "bilinear_quarter_car: give compression_travel and/or rebound_travel (with ks_beyond), or a "
                               "bump stop; without them use quarter_car");
  BilinearSpring spring = b.spring;
  spring.k2 = b.ks_beyond.value_or(spring.k1);

  VehicleSpec v;
  v.id = b.id;
  v.template_name = "bilinear_quarter_car";
  v.body_mass = b.body_mass;
  WheelSpec w;  // under the body's centre of mass
  w.suspension_k = spring.k1;
  w.suspension_c = b.cs;
  w.mass = b.wheel_mass;
  w.tyre_k = b.kt;
  w.tyre_c = b.ct;
  v.wheels.push_back(w);
  const std::string id = v.id;
  add_vehicle_type(in, model, id, [&] { return std::make_shared<const BilinearQuarterCar>(std::move(v), spring, CouplingSettings::gravity); });
}

}  // namespace

void register_bilinear_quarter_car(Registries& r, const std::string& origin) {
  r.model_items.add("bilinear_quarter_car", {bilinear_quarter_car_binding().schema(), build_bilinear_quarter_car}, origin);
}

}  // namespace trestle::vbi
