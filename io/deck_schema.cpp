// The schemas and field bindings of the deck's own elements (io/deck_schema.hpp).
#include "io/deck_schema.hpp"

#include <memory>

#include "io/integrator_attributes.hpp"

namespace trestle {

const ChoiceTable<RecorderType>& recorder_types() {
  static const ChoiceTable<RecorderType> t{{"node_history", RecorderType::node_history},
                                           {"reaction_history", RecorderType::reaction_history},
                                           {"element_forces", RecorderType::element_forces}};
  return t;
}

const ChoiceTable<RecordedQuantity>& recorded_quantities() {
  static const ChoiceTable<RecordedQuantity> t{{"displacement", RecordedQuantity::displacement},
                                               {"velocity", RecordedQuantity::velocity},
                                               {"acceleration", RecordedQuantity::acceleration}};
  return t;
}

namespace deck_items {

const FieldBinding<RootInput>& root_binding() {
  static const auto b = [] {
    FieldBinding<RootInput> r("trestle", "The root element of a deck.");
    r.declare(ParamSpec::integer(version_attribute, "Deck format version; this build reads 1.").at_least(1));
    r.text("title", &RootInput::title, "A title printed with the results.").optional();
    return r;
  }();
  return b;
}

Schema root_schema(const Registries* registries) {
  Schema s = root_binding().schema();
  s.children.push_back({"plugin", std::make_shared<Schema>(plugin_schema()), 0, -1});
  s.children.push_back({"model", std::make_shared<Schema>(model_schema()), 1, 1});
  s.children.push_back({"analysis", std::make_shared<Schema>(analysis_schema(registries)), 0, 1});
  s.children.push_back({"references", std::make_shared<Schema>(references_schema()), 0, 1});
  s.children.push_back({"recorders", std::make_shared<Schema>(recorders_schema(registries)), 0, 1});
  return s;
}

const FieldBinding<ModelInput>& model_binding() {
  static const auto b = [] {
    FieldBinding<ModelInput> m("model", "The structure: nodes, materials, sections, elements, supports, loads, generators.");
    m.integer("dimension", &ModelInput::dimension, "3: six DOFs a node; 2: the x-z plane with ux, uz, ry.").defaults_to("3").at_least(2).at_most(3);
    return m;
  }();
  return b;
}

Schema model_schema() {
  Schema s = model_binding().schema();
  s.registry_children = true;
  return s;
}

const FieldBinding<FileInput>& plugin_binding() {
  static const auto b = [] {
    FieldBinding<FileInput> f("plugin", "Loads a plugin: a shared library built against this Trestle that adds elements, model items or analysis "
                                        "items (docs/extending.md). Plugins are loaded before the rest of the deck is read, in the deck itself "
                                        "(not in an included fragment); the trestle program's --plugin option does the same.");
    f.text("file", &FileInput::file, "Path of the shared library, relative to the deck.");
    return f;
  }();
  return b;
}

Schema plugin_schema() { return plugin_binding().schema(); }

const FieldBinding<FileInput>& include_binding() {
  static const auto b = [] {
    FieldBinding<FileInput> f("include", "Inserts the children of another file's <fragment version=\"1\"> root here. The path is relative to the including file.");
    f.text("file", &FileInput::file, "Path of the file to include.");
    return f;
  }();
  return b;
}

Schema include_schema() { return include_binding().schema(); }

const FieldBinding<ModalSettings>& modal_binding() {
  static const auto b = [] {
    FieldBinding<ModalSettings> m("modal", "Settings of the modal analysis (trestle modal).");
    m.integer("n_modes", &ModalSettings::n_modes, "Number of lowest modes to compute.").defaults_to("6").at_least(1).at_most(10000);
    m.choice("method", &ModalSettings::method,
             {{"automatic", EigenMethod::automatic}, {"sparse", EigenMethod::sparse}, {"dense", EigenMethod::dense}},
             "sparse: Spectra shift-invert Lanczos; dense: full eigen-solve (small models); automatic: dense up to 300 DOFs.")
        .defaults_to("automatic");
    return m;
  }();
  return b;
}

namespace {

const ChoiceTable<Dof>& dof_choices() {
  static const ChoiceTable<Dof> t{{"ux", Dof::ux}, {"uy", Dof::uy}, {"uz", Dof::uz}, {"rx", Dof::rx}, {"ry", Dof::ry}, {"rz", Dof::rz}};
  return t;
}

// The node as written; read_node_values resolves it against the model.
FieldBinding<NodeValue> node_value_binding(const char* name, const char* unit, const char* doc) {
  FieldBinding<NodeValue> b(name, doc);
  b.reference("node", &NodeValue::node_ref, ParamType::node_ref, "The node.");
  b.choice("dof", &NodeValue::dof, dof_choices(), "The DOF.");
  b.real("value", &NodeValue::value, unit, "The value (per second for rotations: rad, rad/s).");
  return b;
}

}  // namespace

const FieldBinding<NodeValue>& initial_displacement_binding() {
  static const auto b = node_value_binding("initial_displacement", "m", "An initial displacement of one DOF (added to the initial state).");
  return b;
}
const FieldBinding<NodeValue>& initial_velocity_binding() {
  static const auto b = node_value_binding("initial_velocity", "m/s", "An initial velocity of one DOF.");
  return b;
}

// read_transient turns duration or n_steps (one of them) into the number of steps, checked
// against the step limit.
FieldBinding<TransientDeckSettings> transient_binding(const Registries* registries) {
  using T = TransientDeckSettings;
  FieldBinding<T> b("transient", "Settings of the transient analysis (trestle transient). Give duration or n_steps.");
  b.real("dt", &T::dt, "s", "Time step (constant).").positive();
  b.real("duration", &T::duration, "s", "Simulated time; n_steps = round(duration / dt).").optional().positive();
  b.integer("n_steps", &T::steps, "Number of steps.").optional().at_least(1);
  if (registries) add_integrator_attributes(b.schema(), *registries);  // read by read_integrator
  b.choice("method", &T::method, {{"direct", TransientMethod::direct}, {"modal", TransientMethod::modal}}, "direct: the full system; modal: superposition of n_modes modes. In trestle run it is the bridge's method: the vehicles stay in physical coordinates, and the static correction reaches the wheel contacts.").defaults_to("direct");
  b.integer("n_modes", &T::n_modes, "Modal method: number of modes. In trestle run, deflections, moments and reactions need the modes to a few times the first bending frequency (highway example: 20 modes, to 20 Hz, peaks within 0.3 %); shears and wheel forces at a sudden event (a wheel onto a free deck end) need many more. Check by doubling n_modes (docs/performance.md, modal bridge).").defaults_to("20").at_least(1).at_most(10000);
  b.boolean("static_correction", &T::static_correction, "Modal method: add the truncated modes' quasi-static response to displacements (mode-acceleration method).").defaults_to("true");
  b.choice("initial", &T::initial, {{"rest", InitialCondition::Kind::rest}, {"static", InitialCondition::Kind::static_equilibrium}},
           "Initial state: at rest, or in static equilibrium under the loads at t = 0 (or initial_case).")
      .defaults_to("rest");
  b.text("initial_case", &T::initial_case, "initial=static: use only the nodal loads of this case (reference values).").optional();
  b.schema().children.push_back({"initial_displacement", std::make_shared<Schema>(initial_displacement_binding().schema()), 0, -1});
  b.schema().children.push_back({"initial_velocity", std::make_shared<Schema>(initial_velocity_binding().schema()), 0, -1});
  return b;
}

// Which of the three ways the damping is given is decided by hand, from the attributes given.
const FieldBinding<RayleighDeckSettings>& rayleigh_binding() {
  static const auto b = [] {
    using R = RayleighDeckSettings;
    FieldBinding<R> r("rayleigh", "Rayleigh damping C = alpha M + beta K: a ratio zeta at two frequencies (f1, f2) or two modes (mode1, mode2), or explicit alpha and beta.");
    r.real("zeta", &R::zeta, "1", "Damping ratio at the two frequencies.").optional().non_negative().below(1);
    r.real("f1", &R::f1, "Hz", "First frequency.").optional().positive();
    r.real("f2", &R::f2, "Hz", "Second frequency.").optional().positive();
    r.integer("mode1", &R::mode1, "First mode number (1-based), from a modal solution.").optional().at_least(1).at_most(10000);
    r.integer("mode2", &R::mode2, "Second mode number.").optional().at_least(1).at_most(10000);
    r.real("alpha", &R::alpha, "1/s", "Mass-proportional coefficient.").optional().non_negative();
    r.real("beta", &R::beta, "s", "Stiffness-proportional coefficient.").optional().non_negative();
    return r;
  }();
  return b;
}

const FieldBinding<ModalDamping>& modal_damping_binding() {
  static const auto b = [] {
    FieldBinding<ModalDamping> m("modal_damping", "Modal method: the damping ratio of one mode (replaces Rayleigh's for that mode).");
    m.integer("mode", &ModalDamping::first, "Mode number (1-based).").at_least(1).at_most(10000);
    m.real("zeta", &ModalDamping::second, "1", "Damping ratio.").non_negative().below(1);
    return m;
  }();
  return b;
}

// Built-in analysis settings, and those plugins register (analysis_items).
Schema analysis_schema(const Registries* registries) {
  Schema s("analysis", "Analysis settings.");
  if (registries)
    registries->analysis_items.for_each([&](const std::string& name, const ModelItemType& t) {
      s.children.push_back({name, std::make_shared<Schema>(t.schema), 0, 1});
    });
  s.children.push_back({"modal", std::make_shared<Schema>(modal_binding().schema()), 0, 1});
  s.children.push_back({"transient", std::make_shared<Schema>(transient_binding(registries).schema()), 0, 1});
  s.children.push_back({"rayleigh", std::make_shared<Schema>(rayleigh_binding().schema()), 0, 1});
  s.children.push_back({"modal_damping", std::make_shared<Schema>(modal_damping_binding().schema()), 0, -1});
  return s;
}

namespace {

// The node as written; read_recorders resolves it against the model.
FieldBinding<RecorderSpec> recorder_binding(RecorderType type, const char* doc) {
  FieldBinding<RecorderSpec> b(recorder_types().name(type), doc);
  b.text("name", &RecorderSpec::name, "Name of the recorder: its CSV file is NAME.csv.");
  if (type != RecorderType::element_forces) {
    b.reference("node", &RecorderSpec::node_ref, ParamType::node_ref, "The node.");
    b.dof_list("dofs", &RecorderSpec::dofs, "The DOFs to record.");
  } else {
    b.text("element", &RecorderSpec::element, "The element id.");
  }
  if (type == RecorderType::node_history)
    b.choice("quantity", &RecorderSpec::quantity, recorded_quantities(), "What to record.").defaults_to("displacement");
  b.integer("every", &RecorderSpec::every, "Record every k-th step (peaks use every step).").defaults_to("1").at_least(1).at_most(1e9);
  return b;
}

}  // namespace

// The built-in recorders, in the order of recorder_types().
const std::vector<FieldBinding<RecorderSpec>>& recorder_bindings() {
  static const std::vector<FieldBinding<RecorderSpec>> b = {
      recorder_binding(RecorderType::node_history, "Displacement, velocity or acceleration of DOFs of a node."),
      recorder_binding(RecorderType::reaction_history, "Support reactions (K u + C v + M a - f on fixed DOFs) of a node."),
      recorder_binding(RecorderType::element_forces, "End forces of an element in its local axes (N, Vy, Vz, T, My, Mz at each end for frame3d), the fixed-end forces of the loads standing on it included.")};
  return b;
}

const FieldBinding<ParaviewSettings>& paraview_binding() {
  static const auto b = [] {
    using P = ParaviewSettings;
    FieldBinding<P> v("paraview",
                      "VTK files for ParaView, written with --out into OUT/paraview/: the structure and each grillage's deck surface "
                      "(transient, run), the vehicles (run), the mode shapes (modal). Without this element they are written too, "
                      "with the defaults.");
    v.boolean("enabled", &P::enabled, "Write them at all.").defaults_to("true");
    v.integer("every", &P::every, "Write every k-th step (0: the smallest k that writes at most 250 frames).").defaults_to("0").at_least(0).at_most(1e9);
    v.real("start", &P::t_start, "s", "Write no step before this time.").optional();
    v.real("end", &P::t_end, "s", "Write no step after this time.").optional();
    v.real("vehicle_exaggeration", &P::vehicle_exaggeration, "-", "Factor on the vehicle bodies' motion (bounce, pitch, roll) as drawn.")
        .defaults_to("1").positive();
    return v;
  }();
  return b;
}

// Built-in recorders, and the output writers plugins register (output_writers).
Schema recorders_schema(const Registries* registries) {
  Schema s("recorders", "Histories written by trestle transient, one CSV file each, and a summary of their peaks.");
  if (registries)
    registries->output_writers.for_each([&](const std::string& name, const OutputWriterType& t) {
      s.children.push_back({name, std::make_shared<Schema>(t.schema), 0, -1});
    });
  for (const auto& r : recorder_bindings()) s.children.push_back({r.schema().name, std::make_shared<Schema>(r.schema()), 0, -1});
  s.children.push_back({"paraview", std::make_shared<Schema>(paraview_binding().schema()), 0, 1});
  return s;
}

// The node is read by hand (it resolves against the model).
const FieldBinding<DisplacementReference>& displacement_ref_binding() {
  static const auto b = [] {
    using D = DisplacementReference;
    FieldBinding<D> d("displacement", "A reference displacement printed beside Trestle's by trestle static.");
    d.text("label", &D::label, "Where the value comes from.");
    d.reference("node", &D::node_ref, ParamType::node_ref, "The node.");
    d.choice("dof", &D::dof, dof_choices(), "The DOF.");
    d.real("value", &D::value, "m", "The reference value (rad for rotations).");
    return d;
  }();
  return b;
}

const FieldBinding<FrequencyReference>& frequency_ref_binding() {
  static const auto b = [] {
    using F = FrequencyReference;
    FieldBinding<F> f("frequency", "A reference natural frequency printed beside Trestle's by trestle modal. Give mode, or direction (and rank).");
    f.text("label", &F::label, "Where the value comes from.");
    f.integer("mode", &F::mode, "1-based mode number.").optional().at_least(1).at_most(10000);
    f.choice("direction", &F::direction, {{"x", 0}, {"y", 1}, {"z", 2}}, "Compare with the rank-th mode whose effective mass is largest in this direction.").optional();
    f.integer("rank", &F::rank, "With direction: 1 for the first such mode.").defaults_to("1").at_least(1).at_most(10000);
    f.real("value", &F::value, "Hz", "The reference frequency.").positive();
    return f;
  }();
  return b;
}

Schema references_schema() {
  Schema s("references", "Independent or published values that the analyses print beside their own.");
  s.children.push_back({"displacement", std::make_shared<Schema>(displacement_ref_binding().schema()), 0, -1});
  s.children.push_back({"frequency", std::make_shared<Schema>(frequency_ref_binding().schema()), 0, -1});
  return s;
}

}  // namespace deck_items
}  // namespace trestle
