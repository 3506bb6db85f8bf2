#pragma once
// One wheel of one vehicle where it meets the deck, at the current step: what the coupling
// schemes (coupling_scheme.hpp) and the vehicle subsystems (vehicle_subsystem.hpp) share.

#include <cstddef>
#include <vector>

#include "core/transient_loads.hpp"
#include "plugins/vbi/vehicle.hpp"

namespace trestle::vbi {

// Its rows are in the bridge system's numbering (CoupledRun::bridge_equations()).
struct Contact : DeckPointRows {  // shape, slope, curvature: the deck point under the wheel
  std::size_t vehicle = 0, wheel = 0;
  ContactKind kind = ContactKind::tyre;
  double W = 0;            // static load, N
  double kt = 0, ct = 0;   // tyre
  double mass = 0;         // rigid contact
  int dof = -1;            // the wheel mass's DOF in its vehicle
  double position = 0;     // along its lane, m
  double road = 0, road_rate = 0;  // elevation and its time derivative under the wheel
  bool on_deck = false;
  DeckPoint point;  // the deck point under the wheel, for the members' end forces
  // P depends on the deck through obs . a_bridge (n plus the convective slope and curvature terms).
  std::vector<double> obs;
  // The rows in the bridge's own unknowns, made once a step by BridgeSubsystem::prepare_rows
  // (a modal bridge: sum_i w_i phi(eq_i, :)', so that each use is one short dot); empty for a
  // bridge that reads the rows themselves.
  Eigen::VectorXd bridge_shape, bridge_slope, bridge_curvature, bridge_obs;
  double rate = 0;         // d position / dt, m/s
  double rate_change = 0;  // d2 position / dt2, m/s^2
  double force = 0;        // P, N
  bool in_contact = true;
  long lift_offs = 0, landings = 0;
};

}  // namespace trestle::vbi
