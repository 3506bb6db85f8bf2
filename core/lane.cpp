#include "core/lane.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <queue>

namespace trestle {

namespace {

Eigen::Vector3d vec(const Vec3& x) { return {x[0], x[1], x[2]}; }

bool is_line_element(const Element& e) { return e.interpolation(0.5).size() > 0; }

// A chain of line elements with cumulative lengths.
class ElementChain {
 public:
  struct Segment {
    const Element* element;
    double s0, length;
    bool reversed;  // the element runs from the chain's later node to its earlier one
    Eigen::Vector3d a, b;  // chain-order end coordinates
  };
  void add(const Element* e, const Vec3& a, const Vec3& b, bool reversed) {
    const double L = (vec(b) - vec(a)).norm();
    if (!(L > 0)) throw ModelError("a lane runs through an element of zero length");
    segments_.push_back({e, length_, L, reversed, vec(a), vec(b)});
    length_ += L;
  }
  double length() const { return length_; }
  // Element, xi and d xi / d s at s in [0, length].
  struct Where {
    const Element* element;
    double xi, dxi_ds;
  };
  Where at(double s) const {
    auto it = std::upper_bound(segments_.begin(), segments_.end(), s,
                               [](double v, const Segment& g) { return v < g.s0; });
    const Segment& g = it == segments_.begin() ? segments_.front() : *(it - 1);
    const double t = std::clamp((s - g.s0) / g.length, 0.0, 1.0);
    return {g.element, g.reversed ? 1 - t : t, (g.reversed ? -1.0 : 1.0) / g.length};
  }
  void add_elements(std::vector<const Element*>& out) const {
    for (const auto& g : segments_) out.push_back(g.element);
  }
  Vec3 position(double s) const {
    const Segment& g = s <= 0 ? segments_.front() : s >= length_ ? segments_.back() : *std::prev(std::upper_bound(
        segments_.begin(), segments_.end(), s, [](double v, const Segment& x) { return v < x.s0; }));
    const Eigen::Vector3d p = g.a + (g.b - g.a) * ((s - g.s0) / g.length);
    return {p[0], p[1], p[2]};
  }

 private:
  std::vector<Segment> segments_;
  double length_ = 0;
};

class BeamLineLane final : public Lane {
 public:
  explicit BeamLineLane(ElementChain chain) : chain_(std::move(chain)) {}
  double length() const override { return chain_.length(); }
  void locate(double s, DeckPoint& p) const override {
    p.parts.clear();
    if (s < 0 || s > chain_.length()) return;
    const auto w = chain_.at(s);
    p.parts.push_back({w.element, w.xi, 1.0, w.dxi_ds});
  }
  Vec3 position(double s) const override { return chain_.position(s); }
  std::vector<const Element*> elements() const override {
    std::vector<const Element*> out;
    chain_.add_elements(out);
    return out;
  }

 private:
  ElementChain chain_;
};

class GrillageLane final : public Lane {
 public:
  GrillageLane(ElementChain left, ElementChain right, double eta, double y)
      : left_(std::move(left)), right_(std::move(right)), eta_(eta), y_(y) {}
  double length() const override { return left_.length(); }
  void locate(double s, DeckPoint& p) const override {
    p.parts.clear();
    if (s < 0 || s > left_.length()) return;
    if (eta_ < 1) {
      const auto w = left_.at(s);
      p.parts.push_back({w.element, w.xi, 1 - eta_, w.dxi_ds});
    }
    if (eta_ > 0) {
      const auto w = right_.at(s);
      p.parts.push_back({w.element, w.xi, eta_, w.dxi_ds});
    }
  }
  Vec3 position(double s) const override {
    Vec3 x = left_.position(s);
    x[1] = y_;
    return x;
  }
  std::vector<const Element*> elements() const override {
    std::vector<const Element*> out;
    if (eta_ < 1) left_.add_elements(out);
    if (eta_ > 0) right_.add_elements(out);
    return out;
  }

 private:
  ElementChain left_, right_;
  double eta_, y_;
};

ElementChain chain_of(const Model& model, const std::vector<const Element*>& members) {
  if (members.empty()) throw ModelError("a grillage line has no members");
  ElementChain c;
  for (const Element* e : members) {
    const auto& n = model.nodes();
    c.add(e, n[e->dofs().front().node].x, n[e->dofs().back().node].x, false);
  }
  return c;
}

}  // namespace

std::shared_ptr<const Lane> beam_line_lane(const Model& model, std::size_t from, std::size_t to,
                                           const SourceLocation& where) {
  // Breadth-first search over the nodes joined by line elements.
  std::multimap<std::size_t, const Element*> at_node;
  for (const auto& e : model.elements())
    if (is_line_element(*e)) {
      at_node.emplace(e->dofs().front().node, e.get());
      at_node.emplace(e->dofs().back().node, e.get());
    }
  std::map<std::size_t, std::pair<std::size_t, const Element*>> came_from;
  std::queue<std::size_t> q;
  q.push(from);
  came_from[from] = {from, nullptr};
  while (!q.empty() && !came_from.count(to)) {
    const std::size_t n = q.front();
    q.pop();
    auto [lo, hi] = at_node.equal_range(n);
    for (auto it = lo; it != hi; ++it) {
      const Element* e = it->second;
      const std::size_t other = e->dofs().front().node == n ? e->dofs().back().node : e->dofs().front().node;
      if (came_from.count(other)) continue;
      came_from[other] = {n, e};
      q.push(other);
    }
  }
  if (from == to || !came_from.count(to))
    throw InputError(where, "no chain of beam elements joins node '" + model.nodes()[from].id + "' to node '" +
                                model.nodes()[to].id + "'");
  std::vector<std::pair<std::size_t, const Element*>> steps;  // (node reached, element) from `to` back
  for (std::size_t n = to; n != from; n = came_from[n].first) steps.emplace_back(n, came_from[n].second);
  std::reverse(steps.begin(), steps.end());
  ElementChain chain;
  std::size_t prev = from;
  for (auto [node, e] : steps) {
    chain.add(e, model.nodes()[prev].x, model.nodes()[node].x, e->dofs().front().node != prev);
    prev = node;
  }
  return std::make_shared<BeamLineLane>(std::move(chain));
}

std::shared_ptr<const Lane> grillage_lane(const Model& model, const DeckGrid& grid, double offset,
                                          const SourceLocation& where) {
  const auto& y = grid.lines;
  const double tol = 1e-9 * (y.back() - y.front());
  if (offset < y.front() - grid.axis_y - tol || offset > y.back() - grid.axis_y + tol) {
    char text[320];
    std::snprintf(text, sizeof text,
                  "lane offset %g m lies outside grillage '%s': offsets from its centre line (y = %g m) must lie between "
                  "%g and %g m, its outer lines",
                  offset, grid.id.c_str(), grid.axis_y, y.front() - grid.axis_y, y.back() - grid.axis_y);
    throw InputError(where, text);
  }
  offset += grid.axis_y;
  std::size_t j = 0;
  while (j + 2 < y.size() && offset > y[j + 1]) ++j;
  const double eta = std::clamp((offset - y[j]) / (y[j + 1] - y[j]), 0.0, 1.0);
  return std::make_shared<GrillageLane>(chain_of(model, grid.members[j]), chain_of(model, grid.members[j + 1]), eta,
                                        offset);
}

}  // namespace trestle
