#pragma once
// The finite-element model: nodes, materials, sections, elements, fixed DOFs and nodal loads.
// The model owns its elements. It knows nothing of decks, solvers or output.

#include <map>
#include <memory>
#include <set>
#include <span>
#include <typeindex>
#include <string>
#include <vector>

#include "core/dof.hpp"
#include "core/element.hpp"
#include "core/errors.hpp"
#include "core/parameter.hpp"
#include "core/time_function.hpp"

namespace trestle {

struct Node {
  std::string id;
  Vec3 x{};  // coordinates, m
  SourceLocation where;
};

struct Material {
  std::string id;
  double E = 0;        // Young's modulus, Pa
  double G = 0;        // shear modulus, Pa
  double density = 0;  // kg/m^3
  SourceLocation where;
};

struct Section {
  std::string id;
  double A = 0;    // area, m^2
  double Iy = 0;   // second moment about local y (bending in the local x-z plane), m^4
  double Iz = 0;   // second moment about local z (bending in the local x-y plane), m^4
  double J = 0;    // torsion constant, m^4
  double Asy = 0;  // shear area along local y, m^2 (0: no shear deformation)
  double Asz = 0;  // shear area along local z, m^2 (0: no shear deformation)
  SourceLocation where;
  double Ip = 0;   // polar second moment for the torsional (rotary) mass rho Ip, m^4; 0: Iy + Iz
};

struct NodalLoad {
  std::size_t node;
  Dof dof;
  double value;  // N or N*m: the reference value (static analysis), scaled by `function` in time
  SourceLocation where;
  std::shared_ptr<const TimeFunction> function;  // null: constant
  std::string load_case = "main";

  static NodalLoad constant(std::size_t node, Dof dof, double value, SourceLocation where = {}) {
    NodalLoad l{node, dof, value, std::move(where), nullptr};
    return l;
  }
};

// The node grid and longitudinal members of a generated deck (a grillage), kept so that lanes
// can be laid on it. Element pointers stay valid for the model's life.
struct DeckGrid {
  std::string id;
  std::vector<double> stations;                       // x of each station
  std::vector<double> lines;                          // y of each longitudinal line
  std::vector<std::vector<std::size_t>> node;         // node[line][station]
  std::vector<std::vector<const Element*>> members;   // members[line][segment], along +x
  double axis_y = 0;                                  // y of the deck's centre line (lane offsets are about it)
};

class MovingLoad;

class Model {
 public:
  // dimension 3: six DOFs a node; dimension 2: the x-z plane, DOFs ux, uz, ry.
  explicit Model(int dimension = 3);

  int dimension() const { return dimension_; }
  std::span<const Dof> node_dofs() const;
  bool has_dof(Dof d) const;

  std::size_t add_node(Node n);
  void add_material(Material m);
  void add_section(Section s);
  void add_element(std::unique_ptr<Element> e);
  void fix(std::size_t node, Dof dof, const SourceLocation& where = {});
  void add_load(NodalLoad load);
  void add_time_function(const std::string& id, std::shared_ptr<const TimeFunction> f, const SourceLocation& where);
  void add_deck_grid(DeckGrid grid);
  void add_moving_load(std::shared_ptr<const MovingLoad> load);

  const std::vector<Node>& nodes() const { return nodes_; }
  const std::vector<std::unique_ptr<Element>>& elements() const { return elements_; }
  const std::set<std::pair<std::size_t, Dof>>& fixed() const { return fixed_; }
  const std::vector<NodalLoad>& loads() const { return loads_; }
  const std::vector<std::shared_ptr<const MovingLoad>>& moving_loads() const { return moving_loads_; }
  std::shared_ptr<const TimeFunction> time_function(std::string_view id, const SourceLocation& where = {}) const;
  const DeckGrid& deck_grid(std::string_view id, const SourceLocation& where = {}) const;
  const std::map<std::string, DeckGrid, std::less<>>& deck_grids() const { return grids_; }
  std::size_t n_nodes() const { return nodes_.size(); }

  // Lookups that throw InputError at `where` when the id is unknown. A node reference may
  // also be "@x,y,z": the node at those coordinates (within 1e-6 m).
  std::size_t node_index(std::string_view ref, const SourceLocation& where = {}) const;
  const Material& material(std::string_view id, const SourceLocation& where = {}) const;
  const Section& section(std::string_view id, const SourceLocation& where = {}) const;
  const Element& element(std::string_view id, const SourceLocation& where = {}) const;
  // The node at coordinates x within tol, or npos.
  std::size_t node_at(const Vec3& x, double tol = 1e-6) const;
  static constexpr std::size_t npos = static_cast<std::size_t>(-1);

  // Data an extension (a plugin) keeps with the model: one object per type, created empty on
  // first use and owned by the model. Lets a plugin's deck items store their own problem data
  // without the kernel knowing its type.
  template <class T>
  T& extension() {
    auto& slot = extensions_[std::type_index(typeid(T))];
    if (!slot) slot = std::make_shared<T>();
    return *static_cast<T*>(slot.get());
  }
  template <class T>
  const T* find_extension() const {
    auto it = extensions_.find(std::type_index(typeid(T)));
    return it == extensions_.end() ? nullptr : static_cast<const T*>(it->second.get());
  }

 private:
  // The first node from index `first` on at coordinates x within tol, or npos.
  std::size_t node_at_from(const Vec3& x, double tol, std::size_t first) const;
  int dimension_;
  std::vector<Node> nodes_;
  std::map<std::string, std::size_t, std::less<>> node_ids_;
  std::map<std::string, Material, std::less<>> materials_;
  std::map<std::string, Section, std::less<>> sections_;
  std::vector<std::unique_ptr<Element>> elements_;
  std::map<std::string, std::size_t, std::less<>> element_ids_;
  std::set<std::pair<std::size_t, Dof>> fixed_;
  std::vector<NodalLoad> loads_;
  std::map<std::string, std::shared_ptr<const TimeFunction>, std::less<>> functions_;
  std::map<std::string, DeckGrid, std::less<>> grids_;
  std::vector<std::shared_ptr<const MovingLoad>> moving_loads_;
  std::map<std::type_index, std::shared_ptr<void>> extensions_;
};

}  // namespace trestle
