// Reads XML decks. Two phases: the XML is turned into validated ItemInput trees (every
// attribute checked against the schema of its tag, includes expanded), then the model is
// built from them through the registries. Errors of either phase carry file:line:column.
#include <pugixml.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <cstdio>
#include <set>

#include "core/plugin_loader.hpp"
#include "core/schema_binding.hpp"
#include "io/deck.hpp"
#include "io/deck_schema.hpp"
#include "io/integrator_attributes.hpp"
#include "io/source_text.hpp"

namespace trestle {

namespace {

namespace fs = std::filesystem;
using namespace deck_items;

// Looks up the schema of a child tag; returns nullptr when the tag is not allowed there.
using ChildResolver = std::function<const Schema*(std::string_view tag)>;

class XmlReader {
 public:
  XmlReader(const Registries& r, const InputLimits& limits) : registries_(&r), limits_(limits), budget_(limits) {}

  // Parses a document and returns its root element, checking that it is `<expected_root>`
  // with a supported version.
  pugi::xml_node open(std::unique_ptr<SourceText> source, const char* expected_root) {
    auto& doc = documents_.emplace_back(std::make_unique<pugi::xml_document>());
    const SourceText& src = *sources_.emplace_back(std::move(source));
    const auto result = doc->load_buffer(src.text().data(), src.text().size(), pugi::parse_default, pugi::encoding_utf8);
    if (!result)
      throw InputError(src.location(result.offset), std::string("malformed XML: ") + result.description());
    pugi::xml_node root = doc->document_element();
    if (!root) throw InputError(src.location(0), "the file has no root element");
    if (std::string_view(root.name()) != expected_root)
      throw InputError(loc(root, src), "the root element must be <" + std::string(expected_root) + ">, not <" +
                                           root.name() + ">");
    const pugi::xml_attribute version = root.attribute(version_attribute);
    if (!version)
      throw InputError(loc(root, src), "<" + std::string(expected_root) +
                                           "> needs a version attribute; this build reads version=\"" +
                                           std::to_string(deck_format_version) + "\"");
    if (std::string_view(version.value()) != std::to_string(deck_format_version))
      throw InputError(src.attribute_location(root.offset_debug(), version_attribute),
                       "unsupported deck version '" + std::string(version.value()) + "'; this build reads version " +
                           std::to_string(deck_format_version));
    source_of_[root.internal_object()] = &src;
    return root;
  }

  const SourceText& source_of(pugi::xml_node root) const { return *source_of_.at(root.internal_object()); }

  SourceLocation loc(pugi::xml_node n, const SourceText& src) const { return src.location(n.offset_debug()); }

  // Validates one element against its schema, recursing into declared children.
  ItemInput item(pugi::xml_node n, const SourceText& src, const Schema& schema) {
    ItemInput in;
    in.tag = n.name();
    in.where = loc(n, src);
    const Schema* variant = variant_of(n, src, schema, in);
    for (pugi::xml_attribute a : n.attributes()) {
      const std::string_view name = a.name();
      const int occurrence = in.params.has(name) ? 2 : 1;
      const SourceLocation where = src.attribute_location(n.offset_debug(), name, occurrence);
      const ParamSpec* spec = schema.find(name);
      if (!spec && variant) spec = variant->find(name);
      if (!spec) throw InputError(where, unknown_attribute(schema, variant, in, name));
      if (in.params.has(name)) throw InputError(where, "attribute '" + std::string(name) + "' is given twice");
      in.params.set(std::string(name), {parse_param(*spec, a.value(), where), where, true});
    }
    for (const Schema* s : {&schema, variant})
      for (const ParamSpec& spec : s ? s->params : std::vector<ParamSpec>{}) {
        if (in.params.has(spec.name)) continue;
        if (spec.required)
          throw InputError(in.where, "<" + in.tag + "> is missing required attribute '" + spec.name + "' (" + spec.doc + ")");
        if (!spec.default_text.empty())
          in.params.set(spec.name, {parse_param(spec, spec.default_text, in.where), in.where, false});
      }
    if (schema.registry_children) {
      children(n, src, [&](std::string_view tag) -> const Schema* {
        if (const auto* e = registries_->elements.find(tag)) return &e->schema;
        if (const auto* m = registries_->model_items.find(tag)) return &m->schema;
        return nullptr;
      }, [&] { return "model items " + registries_->model_items.names_text() + "; elements " +
                      registries_->elements.names_text(); }, in.children);
    } else {
      children(n, src, [&](std::string_view tag) -> const Schema* {
        for (const auto& c : schema.children)
          if (c.tag == tag) return c.schema.get();
        return nullptr;
      }, [&] { return child_names(schema); }, in.children);
      check_counts(in, schema);
    }
    return in;
  }

  // Validates the element children of `parent`, expanding <include>.
  void children(pugi::xml_node parent, const SourceText& src, const ChildResolver& resolve,
                const std::function<std::string()>& valid_names, std::vector<ItemInput>& out) {
    for (pugi::xml_node c : parent.children()) {
      if (c.type() == pugi::node_pcdata || c.type() == pugi::node_cdata) {
        const auto first = std::string_view(c.value()).find_first_not_of(" \t\r\n");
        if (first != std::string_view::npos)  // point at the text, not the whitespace before it
          throw InputError(src.location(c.offset_debug() + static_cast<std::ptrdiff_t>(first)),
                           "unexpected text inside <" + std::string(parent.name()) + ">");
        continue;
      }
      if (c.type() != pugi::node_element) continue;
      const std::string_view tag = c.name();
      if (tag == include_binding().schema().name) {
        include(c, src, resolve, valid_names, out);
        continue;
      }
      const Schema* schema = resolve(tag);
      if (!schema)
        throw InputError(loc(c, src), "unknown element <" + std::string(tag) + "> inside <" + parent.name() +
                                          ">; valid: " + valid_names());
      out.push_back(item(c, src, *schema));
    }
  }

  const Registries& registries() const { return *registries_; }

  // Loads the plugins named by <plugin> children of the deck's root before anything else is
  // validated, so that the deck can use their classes. They extend a copy of the registries:
  // one deck's plugins do not leak into the next deck read with the same registries.
  void load_plugins(pugi::xml_node root) {
    const auto& binding = plugin_binding();
    const SourceText& src = source_of(root);
    for (pugi::xml_node c : root.children(binding.schema().name.c_str())) {
      const ItemInput in = item(c, src, binding.schema());
      const FileInput plugin = binding.read(in.params);
      const SourceLocation where = binding.where(in.params, &FileInput::file);
      if (!limits_.file_root.empty())
        throw InputError(where, "this deck may not load plugins (it is read with a file root, " +
                                                      limits_.file_root + ")");
      if (!extended_) {
        extended_ = std::make_unique<Registries>(*registries_);
        registries_ = extended_.get();
      }
      const fs::path file = fs::path(src.path()).parent_path() / plugin.file;
      try {
        load_plugin(file.string(), *extended_);
      } catch (const InputError& e) {
        throw InputError(where, e.message());
      }
    }
  }

 private:
  void include(pugi::xml_node c, const SourceText& src, const ChildResolver& resolve,
               const std::function<std::string()>& valid_names, std::vector<ItemInput>& out) {
    const auto& binding = include_binding();
    const ItemInput inc = item(c, src, binding.schema());
    const std::string& file = binding.read(inc.params).file;
    const SourceLocation file_where = binding.where(inc.params, &FileInput::file);
    std::error_code ec;
    if (active_.empty()) active_.push_back(fs::weakly_canonical(src.path(), ec).string());  // the deck itself
    // A file included again from the same file is resolved, read and parsed once: the bound
    // on includes then costs little more than the expansions themselves.
    const auto [it, first] = included_.try_emplace({src.path(), file});
    Included& f = it->second;
    if (first) {
      try {
        f.file = input_file_path(limits_, src.path(), file, file_where);
      } catch (const InputError& e) {
        included_.erase(it);
        throw InputError(e.where(), "cannot include: " + e.message());
      }
      f.key = fs::weakly_canonical(f.file, ec).string();
      if (ec) throw InputError(file_where, "cannot include '" + f.file + "': " + ec.message());
      const auto size = fs::file_size(f.file, ec);  // a file that cannot be read is reported by load()
      f.bytes = ec ? 0.0 : static_cast<double>(size);
    }
    const std::string& key = f.key;
    if (std::find(active_.begin(), active_.end(), key) != active_.end()) {
      std::string chain;
      for (const auto& a : active_) chain += fs::path(a).filename().string() + " -> ";
      throw InputError(file_where, "include cycle: " + chain + fs::path(key).filename().string());
    }
    if (active_.size() >= 32) throw InputError(inc.where, "includes nested more than 32 deep");
    budget_.charge(f.bytes, inc.where);
    if (!f.root) {
      std::unique_ptr<SourceText> text;
      try {
        text = std::make_unique<SourceText>(SourceText::load(f.file));
      } catch (const InputError& e) {
        throw InputError(file_where, "cannot include '" + f.file + "': " + e.message());
      }
      f.root = open(std::move(text), "fragment");
    }
    const pugi::xml_node root = f.root;
    active_.push_back(key);
    children(root, source_of(root), resolve, valid_names, out);
    active_.pop_back();
  }

  static std::string attribute_names(const Schema& s, const Schema* variant = nullptr) {
    std::string out;
    for (const Schema* v : {&s, variant})
      for (const auto& p : v ? v->params : std::vector<ParamSpec>{}) out += (out.empty() ? "" : ", ") + p.name;
    return out.empty() ? "(none)" : out;
  }

  // The variant of `schema` the element's selector attribute names (nullptr: no variants); an
  // absent or unknown kind is an error, at the element or the attribute.
  static const Schema* variant_of(pugi::xml_node n, const SourceText& src, const Schema& schema, const ItemInput& in) {
    if (schema.variant_attribute.empty()) return nullptr;
    const std::string& name = schema.variant_attribute;
    const ParamSpec& spec = *schema.find(name);
    const pugi::xml_attribute a = n.attribute(name.c_str());
    if (!a && spec.default_text.empty())
      throw InputError(in.where, "<" + in.tag + "> is missing required attribute '" + name + "' (" + spec.doc + ")");
    const SourceLocation where = a ? src.attribute_location(n.offset_debug(), name) : in.where;
    const ParamValue value = parse_param(spec, a ? std::string_view(a.value()) : std::string_view(spec.default_text), where);
    return schema.variant(std::get<std::string>(value));  // the attribute is read with the others
  }

  // An attribute the element does not take: with variants, say when it belongs to another kind.
  static std::string unknown_attribute(const Schema& schema, const Schema* variant, const ItemInput& in, std::string_view name) {
    const std::string n(name), valid = "; valid: " + attribute_names(schema, variant);
    if (!variant) return "unknown attribute '" + n + "' on <" + in.tag + ">" + valid;
    for (const auto& [refused, reason] : variant->refusals)
      if (refused == name) return reason;
    for (const auto& other : schema.variants)
      if (other->find(name))
        return n + " does not apply to a " + in.tag + " of " + schema.variant_attribute + " " + variant->name + valid;
    return "unknown attribute '" + n + "' on <" + in.tag + " " + schema.variant_attribute + "=\"" + variant->name + "\">" + valid;
  }
  static std::string child_names(const Schema& s) {
    std::string out;
    for (const auto& c : s.children) out += (out.empty() ? "" : ", ") + c.tag;
    return out.empty() ? "(no child elements)" : out;
  }
  static void check_counts(const ItemInput& in, const Schema& s) {
    for (const auto& c : s.children) {
      const auto n = static_cast<int>(in.children_named(c.tag).size());
      if (n < c.min_count)
        throw InputError(in.where, "<" + in.tag + "> needs at least " + std::to_string(c.min_count) + " <" + c.tag + ">");
      if (c.max_count >= 0 && n > c.max_count)
        throw InputError(in.children_named(c.tag)[static_cast<std::size_t>(c.max_count)]->where,
                         "<" + in.tag + "> allows at most " + std::to_string(c.max_count) + " <" + c.tag + ">");
    }
  }

  const Registries* registries_;
  const InputLimits& limits_;
  std::unique_ptr<Registries> extended_;  // the given registries and the deck's plugins
  std::vector<std::unique_ptr<pugi::xml_document>> documents_;
  std::vector<std::unique_ptr<SourceText>> sources_;
  std::map<const void*, const SourceText*> source_of_;
  std::vector<std::string> active_;  // canonical paths of the files being included, outermost first
  IncludeBudget budget_;
  struct Included {
    std::string file, key;  // the path as resolved, and canonical
    double bytes = 0;
    pugi::xml_node root;  // parsed once, kept in documents_
  };
  std::map<std::pair<std::string, std::string>, Included> included_;  // by (including file, file attribute)
};

void build_model(const std::vector<ItemInput>& items, const Registries& r, Model& model) {
  for (const ItemInput& in : items) {
    if (const ElementType* type = r.elements.find(in.tag)) {
      auto e = type->create(in, model);
      e->set_where(in.where);
      model.add_element(std::move(e));
    } else {
      r.model_items.get(in.tag, in.where).build(in, model);
    }
  }
}

void read_references(const ItemInput& refs, Deck& deck) {
  for (const ItemInput& c : refs.children) {
    const auto& p = c.params;
    if (const auto& b = displacement_ref_binding(); c.tag == b.schema().name) {
      DisplacementReference d = b.read(p);
      d.node = deck.model->node_index(d.node_ref, b.where(p, &DisplacementReference::node_ref));
      if (!deck.model->has_dof(d.dof))
        throw InputError(b.where(p, &DisplacementReference::dof), "the model has no DOF " + std::string(dof_name(d.dof)));
      deck.displacement_refs.push_back(d);
    } else {
      const auto& f = frequency_ref_binding();
      if (f.has(p, &FrequencyReference::mode) == f.has(p, &FrequencyReference::direction))
        throw InputError(c.where, "<frequency> needs either mode or direction");
      deck.frequency_refs.push_back(f.read(p));
    }
  }
}

void read_node_values(const ItemInput& t, const FieldBinding<NodeValue>& binding, const Model& model, std::vector<NodeValue>& out) {
  for (const ItemInput* c : t.children_named(binding.schema().name)) {
    const auto& p = c->params;
    NodeValue v = binding.read(p);
    if (!model.has_dof(v.dof)) throw InputError(binding.where(p, &NodeValue::dof), "the model has no DOF " + std::string(dof_name(v.dof)));
    v.node = model.node_index(v.node_ref, binding.where(p, &NodeValue::node_ref));
    out.push_back(v);
  }
}

void read_transient(const ItemInput& t, const Registries& registries, Deck& deck, const InputLimits& limits) {
  using T = TransientDeckSettings;
  const auto& p = t.params;
  auto& s = deck.transient;
  const FieldBinding<T> b = transient_binding(&registries);
  b.fill(p, s);
  s.given = true;
  s.where = t.where;
  if (s.duration.has_value() == s.steps.has_value()) throw InputError(t.where, "<transient> needs duration or n_steps (one of them)");
  s.steps_where = s.steps ? b.where(p, &T::steps) : b.where(p, &T::duration);
  const double steps = s.steps ? static_cast<double>(*s.steps) : std::round(*s.duration / s.dt);
  if (steps < 1) throw InputError(s.steps_where, "duration is shorter than one time step");
  if (!(steps <= limits.max_steps)) {  // also catches duration / dt overflowing to infinity
    char text[256];
    std::snprintf(text, sizeof text, "%s asks for %.3g steps (at least %s of history at 8 bytes a step); the limit is %.3g steps",
                  s.steps ? "n_steps" : "duration/dt", steps, describe_bytes(8 * steps).c_str(), limits.max_steps);
    throw InputError(s.steps_where, text);
  }
  s.n_steps = static_cast<long>(steps);
  IntegratorChoice integrator = read_integrator(t, registries);
  s.integrator = std::move(integrator.preset);
  s.integrator_parameters = integrator.parameters;
  if (b.has(p, &T::initial_case)) {
    if (s.initial != InitialCondition::Kind::static_equilibrium)
      throw InputError(b.where(p, &T::initial_case), "initial_case needs initial=\"static\"");
    bool found = false;
    for (const auto& l : deck.model->loads()) found = found || l.load_case == s.initial_case;
    if (!found) throw InputError(b.where(p, &T::initial_case), "no nodal_load has case '" + s.initial_case + "'");
  }
  read_node_values(t, initial_displacement_binding(), *deck.model, s.initial_displacement);
  read_node_values(t, initial_velocity_binding(), *deck.model, s.initial_velocity);
}

void read_rayleigh(const ItemInput& r, RayleighDeckSettings& d) {
  using R = RayleighDeckSettings;
  const auto& p = r.params;
  const auto& b = rayleigh_binding();
  d = b.read(p);
  d.given = true;
  d.where = r.where;
  const auto has = [&](auto member) { return b.has(p, member); };
  const bool by_freq = has(&R::f1) || has(&R::f2), by_mode = has(&R::mode1) || has(&R::mode2),
             explicit_ = has(&R::alpha) || has(&R::beta);
  if (by_freq + by_mode + explicit_ != 1)
    throw InputError(r.where, "<rayleigh> needs one of: zeta with f1 and f2, zeta with mode1 and mode2, or alpha and/or beta");
  d.kind = explicit_ ? RayleighDeckSettings::Kind::coefficients
           : by_freq ? RayleighDeckSettings::Kind::frequencies
                     : RayleighDeckSettings::Kind::modes;
  if (explicit_) {
    if (has(&R::zeta)) throw InputError(b.where(p, &R::zeta), "<rayleigh> with alpha/beta takes no zeta");
    return;
  }
  if (!has(&R::zeta)) throw InputError(r.where, "<rayleigh> needs zeta with its two frequencies or modes");
  if (by_freq) {
    if (!has(&R::f1) || !has(&R::f2)) throw InputError(r.where, "<rayleigh> needs both f1 and f2");
    if (d.f1 == d.f2) throw InputError(b.where(p, &R::f2), "<rayleigh> needs two different frequencies");
  } else {
    if (!has(&R::mode1) || !has(&R::mode2)) throw InputError(r.where, "<rayleigh> needs both mode1 and mode2");
    if (d.mode1 == d.mode2) throw InputError(b.where(p, &R::mode2), "<rayleigh> needs two different modes");
  }
}

void read_dynamics(const ItemInput& analysis, const Registries& registries, Deck& deck, const InputLimits& limits) {
  for (const ItemInput* t : analysis.children_named("transient")) read_transient(*t, registries, deck, limits);
  for (const ItemInput* r : analysis.children_named(rayleigh_binding().schema().name)) read_rayleigh(*r, deck.rayleigh);
  for (const ItemInput* m : analysis.children_named(modal_damping_binding().schema().name))
    deck.modal_damping.push_back(modal_damping_binding().read(m->params));
}

void read_paraview(const ItemInput& in, ParaviewSettings& out) {
  const auto& p = in.params;
  paraview_binding().fill(p, out);
  out.given = true;
  out.where = in.where;
  if (out.t_end < out.t_start) throw InputError(paraview_binding().where(p, &ParaviewSettings::t_end), "paraview: end must not come before start");
}

void read_recorders(const ItemInput& recorders, const Registries& registries, Deck& deck) {
  std::set<std::string> names;
  for (const ItemInput& c : recorders.children) {
    const auto& p = c.params;
    if (const OutputWriterType* t = registries.output_writers.find(c.tag)) {
      deck.outputs.push_back({c, *t});
      continue;
    }
    if (c.tag == paraview_binding().schema().name) {
      read_paraview(c, deck.paraview);
      continue;
    }
    const auto& bindings = recorder_bindings();
    const auto binding = std::find_if(bindings.begin(), bindings.end(), [&](const auto& b) { return b.schema().name == c.tag; });
    RecorderSpec r = binding->read(p);
    r.type = recorder_types().value(c.tag);
    r.where = c.where;
    const auto where = [&](auto member) { return binding->where(p, member); };
    if (!names.insert(r.name).second) throw InputError(where(&RecorderSpec::name), "duplicate recorder name '" + r.name + "'");
    if (r.name.find_first_of("/\\") != std::string::npos)
      throw InputError(where(&RecorderSpec::name), "a recorder name becomes a file name: no slashes");
    if (r.type == RecorderType::element_forces) {
      deck.model->element(r.element, where(&RecorderSpec::element));  // must exist
    } else {
      r.node = deck.model->node_index(r.node_ref, where(&RecorderSpec::node_ref));
      for (Dof d : r.dofs)
        if (!deck.model->has_dof(d)) throw InputError(where(&RecorderSpec::dofs), "the model has no DOF " + std::string(dof_name(d)));
    }
    deck.recorders.push_back(std::move(r));
  }
}

// The recorders keep their histories in memory until the run ends: refuse a run whose
// histories would not fit, before it starts (an overnight run that dies of memory at 3 am
// writes nothing).
void check_history_memory(const Deck& deck, const InputLimits& limits) {
  if (!deck.transient.given) return;
  double bytes = 0;
  for (const RecorderSpec& r : deck.recorders) {
    const double channels = r.type == RecorderType::element_forces ? 12.0 : static_cast<double>(r.dofs.size());
    // A row: the time and the channels, and the vector that holds them (about 40 bytes).
    bytes += static_cast<double>(deck.transient.n_steps) / r.every * (8 * (1 + channels) + 40);
  }
  const double limit = limits.max_history_bytes > 0 ? limits.max_history_bytes : physical_memory_bytes();
  if (bytes <= limit) return;
  throw InputError(deck.transient.steps_where,
                   "the recorders would keep about " + describe_bytes(bytes) + " of history over " +
                       std::to_string(deck.transient.n_steps) + " steps, more than the " + describe_bytes(limit) +
                       " this machine has; record every k-th step (every=) or shorten the run");
}

Deck read(std::unique_ptr<SourceText> source, const Registries& given, const InputLimits& limits) {
  XmlReader reader(given, limits);
  const std::string path = source->path();
  pugi::xml_node root = reader.open(std::move(source), "trestle");
  reader.load_plugins(root);
  const Registries& registries = reader.registries();
  const Schema root_s = root_schema(&registries);
  const ItemInput top = reader.item(root, reader.source_of(root), root_s);
  for (const ItemInput* p : top.children_named(plugin_binding().schema().name))
    if (p->where.file != top.where.file)
      throw InputError(p->where, "<plugin> must be written in the deck itself: plugins are loaded before fragments are included");

  Deck deck;
  deck.path = path;
  deck.title = root_binding().read(top.params).title;
  const ItemInput* model_in = top.children_named(model_binding().schema().name).front();
  deck.model = std::make_unique<Model>(model_binding().read(model_in->params).dimension);
  deck.model->extension<InputLimits>() = limits;
  deck.model->extension<ExtensionRegistries>() = registries.extensions;  // for the items' builders (extension_registries.hpp)
  build_model(model_in->children, registries, *deck.model);
  // A model written out node by node is bounded by the deck's text; its analysis is refused
  // here, before it allocates, when it cannot fit.
  ModelSize size;
  size.nodes = static_cast<double>(deck.model->n_nodes());
  size.elements = static_cast<double>(deck.model->elements().size());
  size.dofs = size.nodes * (deck.model->dimension() == 2 ? 3 : 6);
  check_model_size(limits, size, model_in->where, "the model");
  for (const ItemInput* a : top.children_named("analysis"))
    for (const ItemInput* m : a->children_named("modal")) modal_binding().fill(m->params, deck.modal);
  for (const ItemInput* r : top.children_named("references")) read_references(*r, deck);
  for (const ItemInput* a : top.children_named("analysis")) {
    read_dynamics(*a, registries, deck, limits);
    for (const ItemInput& c : a->children)
      if (const ModelItemType* t = registries.analysis_items.find(c.tag)) t->build(c, *deck.model);
  }
  for (const ItemInput* r : top.children_named("recorders")) read_recorders(*r, registries, deck);
  check_history_memory(deck, limits);
  return deck;
}

}  // namespace

Deck read_deck(const std::string& path, const Registries& registries, const InputLimits& limits) {
  return read(std::make_unique<SourceText>(SourceText::load(path)), registries, limits);
}

Deck read_deck_text(const std::string& name, std::string text, const Registries& registries, const InputLimits& limits) {
  return read(std::make_unique<SourceText>(name, std::move(text)), registries, limits);
}

std::vector<Schema> deck_structure_schemas(const Registries& registries) {
  return {root_schema(&registries), model_schema(), include_schema(), analysis_schema(&registries), references_schema(),
          recorders_schema(&registries)};
}

}  // namespace trestle
