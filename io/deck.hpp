#pragma once
// A deck after reading: the model, analysis settings and reference values to compare with.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/input_limits.hpp"
#include "core/model.hpp"
#include "core/registries.hpp"
#include "core/schema_binding.hpp"
#include "solvers/modal_solver.hpp"
#include "solvers/transient.hpp"

namespace trestle {

// The deck format version this build reads (the `version` attribute of <trestle>).
inline constexpr int deck_format_version = 1;

struct ModalSettings {
  int n_modes = 6;
  EigenMethod method = EigenMethod::automatic;
};

// A published or independent value to print beside Trestle's result.
struct DisplacementReference {
  std::string label;
  std::size_t node = 0;
  std::string node_ref;  // as written, for printing
  Dof dof = Dof::uz;
  double value = 0;  // m or rad
};

struct FrequencyReference {
  std::string label;
  int mode = 0;        // 1-based mode number, or 0 to pick by direction
  int direction = -1;  // 0 x, 1 y, 2 z: the rank-th mode dominated by this direction
  int rank = 1;
  double value = 0;    // Hz
};

// <analysis><transient>, <rayleigh>, <modal_damping> as written; the program resolves them
// (Rayleigh from mode numbers needs a modal solution).
struct TransientDeckSettings {
  bool given = false;
  double dt = 0;
  long n_steps = 0;
  std::optional<double> duration;  // as written: n_steps = round(duration / dt), or
  std::optional<long> steps;       // as written (n_steps=)
  std::string integrator = "newmark";         // a registered preset (io/integrator_attributes.hpp)
  IntegratorParameters integrator_parameters;  // its parameters
  TransientMethod method = TransientMethod::direct;
  int n_modes = 20;
  bool static_correction = true;
  InitialCondition::Kind initial = InitialCondition::Kind::rest;
  std::string initial_case;      // static: this load case only
  struct NodeValue {
    std::size_t node = 0;
    std::string node_ref;  // as written
    Dof dof = Dof::uz;
    double value = 0;
  };
  std::vector<NodeValue> initial_displacement, initial_velocity;
  SourceLocation where;
  SourceLocation steps_where;  // the duration or n_steps attribute
};

struct RayleighDeckSettings {
  bool given = false;
  enum class Kind { coefficients, frequencies, modes } kind = Kind::coefficients;
  double zeta = 0;
  double f1 = 0, f2 = 0;  // Hz, or
  int mode1 = 0, mode2 = 0;  // 1-based mode numbers, or
  double alpha = 0, beta = 0;  // explicit coefficients
  SourceLocation where;
};

// A built-in recorder of <recorders> (its tag), and what a node_history records; the words
// the deck writes for them are in recorder_types() and recorded_quantities().
enum class RecorderType { node_history, reaction_history, element_forces };
enum class RecordedQuantity { displacement, velocity, acceleration };
const ChoiceTable<RecorderType>& recorder_types();
const ChoiceTable<RecordedQuantity>& recorded_quantities();

struct RecorderSpec {
  RecorderType type = RecorderType::node_history;
  std::string name;
  std::size_t node = 0;
  std::string node_ref;  // as written
  std::vector<Dof> dofs;
  RecordedQuantity quantity = RecordedQuantity::displacement;
  std::string element;
  int every = 1;
  SourceLocation where;
};

// <recorders><paraview>: VTK files of the structure, the deck surfaces, the vehicles and the
// mode shapes, for ParaView.
struct ParaviewSettings {
  bool given = false;    // the deck has <paraview>
  bool enabled = true;
  int every = 0;         // write every k-th step; 0: the smallest k that writes at most max_frames
  double t_start = -1e300, t_end = 1e300;
  double vehicle_exaggeration = 1;  // of the vehicle bodies' motion
  static constexpr long max_frames = 250;
  SourceLocation where;
};

// A registered output writer the deck asks for in <recorders> (Registries::output_writers):
// its item, and the type that builds it (copied: the deck's plugins outlive the reading).
struct OutputRequest {
  ItemInput input;
  OutputWriterType type;
};

struct Deck {
  std::string path;
  std::string title;
  std::unique_ptr<Model> model;
  ModalSettings modal;
  std::vector<DisplacementReference> displacement_refs;
  std::vector<FrequencyReference> frequency_refs;
  TransientDeckSettings transient;
  RayleighDeckSettings rayleigh;
  std::vector<std::pair<int, double>> modal_damping;  // (1-based mode, ratio)
  std::vector<RecorderSpec> recorders;
  ParaviewSettings paraview;
  std::vector<OutputRequest> outputs;  // in the deck's order
};

// Reads and validates a deck, building its model with the classes in `registries`. Throws
// InputError (file:line:column: message) on any problem in the file or the files it includes.
// Plugins the deck names (<plugin file=...>) extend a copy of `registries` for this deck only.
// Sizes beyond `limits` (steps, nodes, history memory) are InputErrors raised before anything
// is allocated; the limits stay with the model (core/input_limits.hpp).
Deck read_deck(const std::string& path, const Registries& registries, const InputLimits& limits = {});
// The same from text in memory; `name` stands for the file in messages and is the base of
// relative include paths.
Deck read_deck_text(const std::string& name, std::string text, const Registries& registries,
                    const InputLimits& limits = {});

// Schemas of the deck's own structure (root, model, include, analysis, references), for the
// generated reference.
std::vector<Schema> deck_structure_schemas(const Registries& registries);

}  // namespace trestle
