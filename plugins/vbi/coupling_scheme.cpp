#include "plugins/vbi/coupling_scheme.hpp"

namespace trestle::vbi {

void StaticCorrection::add(std::span<const double> P, std::vector<double>& y) const {
  if (!on) return;
  const auto nc = static_cast<Eigen::Index>(weight.size());
  for (Eigen::Index k = 0; k < nc; ++k) {
    const auto ku = static_cast<std::size_t>(k);
    if (weight[ku] == 0) continue;
    double u = other[k];
    for (Eigen::Index l = 0; l < nc; ++l) u -= flex(k, l) * P[static_cast<std::size_t>(l)];
    y[ku] += weight[ku] * u;
  }
}

void deck_acceleration(const BridgeSubsystem& bridge, const std::vector<Contact>& contacts, const Eigen::VectorXd& a,
                       std::vector<double>& y) {
  y.resize(contacts.size());
  for (std::size_t k = 0; k < contacts.size(); ++k) y[k] = bridge.contact_value(contacts[k], ContactRow::obs, a);
}

}  // namespace trestle::vbi
