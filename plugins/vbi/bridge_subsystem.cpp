#include "plugins/vbi/bridge_subsystem.hpp"

#include "plugins/vbi/contact.hpp"

namespace trestle::vbi {

double BridgeSubsystem::contact_value(const Contact& c, ContactRow row, const Eigen::VectorXd& x) const {
  switch (row) {
    case ContactRow::shape: return row_value(c.eq, c.shape, x);
    case ContactRow::slope: return row_value(c.eq, c.slope, x);
    case ContactRow::curvature: return row_value(c.eq, c.curvature, x);
    case ContactRow::obs: return row_value(c.eq, c.obs, x);
  }
  return 0.0;
}

}  // namespace trestle::vbi
