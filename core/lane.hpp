#pragma once
// Lanes: lines along which loads and wheels travel over a deck. A point on a lane is located
// through the line elements under it, so that a force there is distributed, and the deck's
// motion there interpolated, with the elements' own shape functions.

#include <memory>
#include <string>
#include <vector>

#include "core/element.hpp"
#include "core/model.hpp"

namespace trestle {

// A deck point as a weighted sum of points on line elements: on a beam line one part, on a
// grillage lane two (the longitudinal lines either side, by linear interpolation across).
struct DeckPoint {
  struct Part {
    const Element* element;
    double xi;      // fraction of the element's length from its first node
    double weight;  // share of the point carried by this element
    double dxi_ds;  // rate of xi with distance along the lane (+-1 / element length)
  };
  std::vector<Part> parts;
  bool on_deck() const { return !parts.empty(); }
};

class Lane {
 public:
  virtual ~Lane() = default;
  virtual double length() const = 0;
  // The deck point at distance s from the lane's start; empty when s is off [0, length].
  virtual void locate(double s, DeckPoint& point) const = 0;
  // Global coordinates of the lane's centre line at s (extended straight beyond its ends).
  virtual Vec3 position(double s) const = 0;
  // The line elements a point on the lane can lie on.
  virtual std::vector<const Element*> elements() const = 0;
};

// The chain of line elements joining node `from` to node `to` (fewest elements). Throws
// InputError at `where` when no chain of line elements joins them.
std::shared_ptr<const Lane> beam_line_lane(const Model& model, std::size_t from, std::size_t to,
                                           const SourceLocation& where);
// A lane on a grillage at transverse position `offset` from the deck's centre line (y =
// grid.axis_y + offset). Throws InputError at `where` when it lies outside the outer lines,
// naming the offsets allowed.
std::shared_ptr<const Lane> grillage_lane(const Model& model, const DeckGrid& grid, double offset,
                                          const SourceLocation& where);

}  // namespace trestle
