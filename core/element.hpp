#pragma once
// The element interface. An element computes its own physics (stiffness, mass, damping in
// global axes, over the DOF list it declares) and nothing else: it never sees a time step or
// an integrator, which combine these matrices themselves.

#include <Eigen/Dense>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/dof.hpp"
#include "core/errors.hpp"
#include "core/vec3.hpp"

namespace trestle {

// One DOF of one node, by the node's index in the model.
struct DofRef {
  std::size_t node;
  Dof dof;
  bool operator==(const DofRef&) const = default;
};

// What one entry of Element::local_end_forces() is: a label ("N", "My"), its unit, the end it
// acts at (1 or 2) and its component among a beam's six N, Vy, Vz, T, My, Mz (0..5), where the
// ParaView end-force arrays put it.
struct ResponseChannel {
  std::string label;
  std::string unit;
  int end = 1;
  int component = 0;
};

class Element {
 public:
  explicit Element(std::string id) : id_(std::move(id)) {}
  virtual ~Element() = default;
  Element(const Element&) = delete;
  Element& operator=(const Element&) = delete;

  const std::string& id() const { return id_; }
  const SourceLocation& where() const { return where_; }
  void set_where(SourceLocation w) { where_ = std::move(w); }

  // The registered type name, e.g. "frame3d".
  virtual std::string_view type() const = 0;
  // The DOFs the local matrices refer to, in their row order. Fixed for the element's life.
  virtual const std::vector<DofRef>& dofs() const = 0;
  // Matrices in global axes, square of size dofs().size().
  virtual Eigen::MatrixXd stiffness() const = 0;
  virtual Eigen::MatrixXd mass() const { return zero(); }
  virtual Eigen::MatrixXd damping() const { return zero(); }
  virtual bool has_mass() const { return false; }
  virtual bool has_damping() const { return false; }

  // Forces the element exerts on its nodes' DOFs, in global axes, for element displacements
  // `u` ordered like dofs(). The default is the linear-elastic K u.
  virtual Eigen::VectorXd nodal_forces(const Eigen::VectorXd& u) const { return stiffness() * u; }
  // The same in the element's own axes where it has them (a beam: N, Vy, Vz, T, My, Mz at each
  // end); the default is the global form.
  virtual Eigen::VectorXd local_end_forces(const Eigen::VectorXd& u) const { return nodal_forces(u); }
  // The responses the element reports: one per entry of local_end_forces(), in its order. An
  // element that reports none (the default) has no element_forces recorder nor ParaView end
  // forces; nothing else decides by the element's type.
  virtual std::vector<ResponseChannel> response_channels() const { return {}; }
  // Line elements: the end forces, laid out and in axes as local_end_forces(), of the member
  // held fixed at both ends under a point force `force` (global components) at fraction xi:
  // minus its work-equivalent nodal load N(xi)' force in local axes. While the force stands on
  // the member, its true end forces are local_end_forces(u) plus these. Empty for elements
  // that carry no loads between their nodes.
  virtual Eigen::VectorXd fixed_end_forces(double /*xi*/, const Vec3& /*force*/) const { return {}; }

  // Line elements: the 3 x n matrix N(xi) that maps the element's DOFs to the global
  // translation of the point at fraction xi (0..1) of its length, with the element's own
  // shape functions. A force F at that point is then the nodal load N' F. Returns an empty
  // matrix for elements that are not lines.
  virtual Eigen::MatrixXd interpolation(double /*xi*/) const { return {}; }
  // d N / d x along the element's axis at xi (same shape; empty for non-line elements): the
  // slope of the deflected line under a moving point.
  virtual Eigen::MatrixXd interpolation_slope(double /*xi*/) const { return {}; }
  // d2 N / d x2: the curvature of the deflected line under a moving point.
  virtual Eigen::MatrixXd interpolation_curvature(double /*xi*/) const { return {}; }
  // Line elements: row 2 (global z, the vertical) of interpolation(xi), interpolation_slope(xi)
  // and interpolation_curvature(xi), into `shape`, `slope` and `curvature` (dofs().size()
  // long each; an empty span is skipped): what a wheel on the element needs at every step.
  // Returns false, writing nothing, for elements that are not lines. The default takes row 2 of
  // the three matrices; a line element overrides it to skip the other rows and the allocations.
  virtual bool vertical_rows(double xi, std::span<double> shape, std::span<double> slope,
                             std::span<double> curvature) const;

 protected:
  Eigen::MatrixXd zero() const {
    const auto n = static_cast<Eigen::Index>(dofs().size());
    return Eigen::MatrixXd::Zero(n, n);
  }

 private:
  std::string id_;
  SourceLocation where_;
};

}  // namespace trestle
