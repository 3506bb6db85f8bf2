#include "io/study.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <filesystem>
#include <pugixml.hpp>
#include <set>
#include <sstream>
#include <stdexcept>

#include "core/input_limits.hpp"
#include "io/atomic_file.hpp"
#include "io/source_text.hpp"
#include "io/study_schema.hpp"

namespace trestle {

namespace fs = std::filesystem;

namespace {

constexpr int max_include_depth = 32;  // as the deck reader

// The attributes of one element of the study, parsed against its schema (type, range,
// default). An unknown attribute is an error at its own location, a missing (or, for a
// required text, empty) required one at the element.
class Attributes {
 public:
  Attributes(pugi::xml_node n, const SourceText& src, const Schema& schema)
      : schema_(&schema), tag_(n.name()), where_(src.location(n.offset_debug())) {
    for (pugi::xml_attribute a : n.attributes())
      if (!schema.find(a.name())) {
        std::string names;
        for (const auto& p : schema.params) names += (names.empty() ? "" : ", ") + p.name;
        throw InputError(src.attribute_location(n.offset_debug(), a.name()),
                         "<" + tag_ + "> has no attribute '" + a.name() + "' (it has " + names + ")");
      }
    for (pugi::xml_attribute a : n.attributes()) {
      const std::string name = a.name();
      const SourceLocation at = src.attribute_location(n.offset_debug(), name, values_.has(name) ? 2 : 1);
      if (values_.has(name)) throw InputError(at, "attribute '" + name + "' is given twice");
      const ParamSpec& spec = *schema.find(name);
      if (spec.required && spec.type == ParamType::text && std::string_view(a.value()).empty()) need(name);
      values_.set(name, {parse_param(spec, a.value(), at), at, true});
    }
    for (const ParamSpec& spec : schema.params) {
      if (values_.has(spec.name)) continue;
      if (spec.required) need(spec.name);
      if (!spec.default_text.empty()) values_.set(spec.name, {parse_param(spec, spec.default_text, where_), where_, false});
    }
  }

  const ParamValues& values() const { return values_; }
  const SourceLocation& where() const { return where_; }
  // The rules across attributes name them again, for presence and place: a name the schema does
  // not declare is a programming error, not an attribute that is never given.
  bool given(const std::string& name) const { return values_.given(declared(name)); }
  // The attribute's location, or the element's when it is absent.
  const SourceLocation& at(const std::string& name) const { return values_.has(declared(name)) ? values_.where(name) : where_; }
  // A value that a rule across attributes requires (the schema cannot: it depends on another).
  template <class V>
  const V& required(const std::optional<V>& member, const std::string& name) const {
    if (!member) need(name);
    return *member;
  }
  [[noreturn]] void need(const std::string& name) const {
    throw InputError(where_, "<" + tag_ + "> needs " + declared(name) + "=\"...\"");
  }

 private:
  const std::string& declared(const std::string& name) const {
    if (!schema_->find(name)) throw std::logic_error("<" + tag_ + "> has no attribute '" + name + "' in its schema");
    return name;
  }

  const Schema* schema_;
  std::string tag_;
  SourceLocation where_;
  ParamValues values_;
};

// An attribute of the deck, not of the study: the file of an <include> the expander inlines.
std::string include_file(pugi::xml_node n, const SourceText& src) {
  pugi::xml_attribute a = n.attribute("file");
  if (!a || std::string_view(a.value()).empty()) throw InputError(src.location(n.offset_debug()), "<include> needs file=\"...\"");
  return a.value();
}

std::vector<std::string> words(const std::string& text) {
  std::istringstream in(text);
  std::vector<std::string> out;
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

// A number as a range bound: the whole word, finite.
std::optional<double> range_number(const std::string& text) {
  std::size_t used = 0;
  double v = 0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    return std::nullopt;
  }
  if (used != text.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

// first, first + step, ... up to last (kept when a whole number of steps reaches it within 1e-12).
void append_range(double first, double step, double last, const SourceLocation& where, std::vector<std::string>& out) {
  if (!(step > 0) || last < first) throw InputError(where, "a range needs first <= last and step > 0");
  const double count = std::floor((last - first) / step * (1 + 1e-12)) + 1;
  if (count + static_cast<double>(out.size()) > 10000) throw InputError(where, "the values number more than 10000");
  for (int k = 0; k < static_cast<int>(count); ++k) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.12g", first + k * step);
    out.emplace_back(buf);
  }
}

// values="a b c" (a word first:last or first:step:last of numbers is a range), or from/to/step:
// the values of a parameter as they will be written.
std::vector<std::string> parameter_values(const StudyParameterInput& in, const Attributes& attributes) {
  if (in.values) {
    const SourceLocation& where = attributes.at("values");
    std::vector<std::string> out;
    for (const std::string& w : words(*in.values)) {
      std::vector<std::optional<double>> parts;
      std::size_t begin = 0;
      for (std::size_t colon; (colon = w.find(':', begin)) != std::string::npos; begin = colon + 1)
        parts.push_back(range_number(w.substr(begin, colon - begin)));
      parts.push_back(range_number(w.substr(begin)));
      const bool numbers = std::all_of(parts.begin(), parts.end(), [](const auto& v) { return v.has_value(); });
      if (parts.size() == 2 && numbers) append_range(*parts[0], 1, *parts[1], where, out);
      else if (parts.size() == 3 && numbers) append_range(*parts[0], *parts[1], *parts[2], where, out);
      else if (parts.size() > 1 && numbers)
        throw InputError(where, "'" + w + "' is not a range: write first:last or first:step:last");
      else out.push_back(w);
    }
    if (out.empty()) throw InputError(where, "values lists nothing");
    return out;
  }
  const double from = attributes.required(in.from, "from"), to = attributes.required(in.to, "to"),
               step = attributes.required(in.step, "step");
  std::vector<std::string> out;
  append_range(from, step, to, attributes.at("step"), out);
  return out;
}

StudySet read_set(pugi::xml_node n, const SourceText& src, const Schema& schema) {
  const Attributes attributes(n, src, schema);
  StudySet set = study_bindings().set.read(attributes.values());
  set.where = attributes.at("value");
  return set;
}

// Makes `file` attributes absolute and replaces every <include> by the fragment it names
// (itself expanded), so that the deck stands on its own wherever it is written. The includes
// are bounded and confined like the deck reader's (core/input_limits.hpp).
class Expander {
 public:
  explicit Expander(const InputLimits& limits) : limits_(limits), budget_(limits) {}

  pugi::xml_document load(const std::string& file, int depth) {
    const SourceText src = SourceText::load(file);
    pugi::xml_document doc;
    const pugi::xml_parse_result r = doc.load_buffer(src.text().data(), src.text().size());
    if (!r) throw InputError(src.location(r.offset), std::string("malformed XML: ") + r.description());
    expand(doc.document_element(), src, depth);
    return doc;
  }

 private:
  void expand(pugi::xml_node node, const SourceText& src, int depth) {
    const fs::path dir = fs::path(src.path()).parent_path();
    for (pugi::xml_node c = node.first_child(); c;) {
      const pugi::xml_node next = c.next_sibling();
      if (c.type() == pugi::node_element && std::string_view(c.name()) == "include") {
        const SourceLocation where = src.location(c.offset_debug());
        if (depth >= max_include_depth) throw InputError(where, "includes nested more than 32 deep");
        const std::string file =
            input_file_path(limits_, src.path(), include_file(c, src), src.attribute_location(c.offset_debug(), "file"));
        std::error_code ec;
        const auto size = fs::file_size(file, ec);
        budget_.charge(ec ? 0.0 : static_cast<double>(size), where);
        const pugi::xml_document fragment = load(file, depth + 1);
        for (pugi::xml_node f : fragment.document_element().children()) node.insert_copy_before(f, c);
        node.remove_child(c);
      } else if (c.type() == pugi::node_element) {
        if (pugi::xml_attribute f = c.attribute("file")) f.set_value((dir / f.value()).lexically_normal().string().c_str());
        expand(c, src, depth);
      }
      c = next;
    }
  }

  const InputLimits& limits_;
  IncludeBudget budget_;
};

pugi::xpath_node_set select(const pugi::xml_document& doc, const StudySet& s) {
  try {
    return doc.select_nodes(s.element.c_str());
  } catch (const pugi::xpath_exception& e) {
    throw InputError(s.where, "element '" + s.element + "' is not an XPath expression: " + e.what());
  }
}

void apply(pugi::xml_document& doc, const StudySet& s) {
  for (const pugi::xpath_node& x : select(doc, s)) {
    pugi::xml_node n = x.node();
    pugi::xml_attribute a = n.attribute(s.attribute.c_str());
    if (!a) a = n.append_attribute(s.attribute.c_str());
    a.set_value(s.value.c_str());
  }
}

}  // namespace


namespace {

// The attributes that belong to a distribution, with the kinds that take each; from, to and
// step make a range of listed values, so no distribution takes them.
const std::vector<std::pair<std::string, std::vector<Distribution::Kind>>>& distribution_attributes() {
  using Kind = Distribution::Kind;
  static const std::vector<std::pair<std::string, std::vector<Kind>>> owners{
      {"min", {Kind::uniform}},      {"max", {Kind::uniform}},        {"mean", {Kind::normal}},
      {"std", {Kind::normal}},       {"median", {Kind::lognormal}},   {"log_std", {Kind::lognormal}},
      {"from", {}},                  {"to", {}},                      {"step", {}}};
  return owners;
}

// The distribution of a drawn parameter, from its attributes; only those of its kind are allowed.
Distribution read_distribution(const StudyParameterInput& in, const Attributes& attributes, const std::string& word) {
  using Kind = Distribution::Kind;
  Distribution d;
  d.kind = *in.distribution;
  for (const auto& [name, kinds] : distribution_attributes())
    if (attributes.given(name) && std::find(kinds.begin(), kinds.end(), d.kind) == kinds.end())
      throw InputError(attributes.at(name), name + " does not belong to distribution=\"" + word + "\"");
  switch (d.kind) {
    case Kind::uniform:
      d.a = attributes.required(in.min, "min");
      d.b = attributes.required(in.max, "max");
      if (!(d.b > d.a)) throw InputError(attributes.at("max"), "a uniform distribution needs max > min");
      break;
    case Kind::normal:
      d.a = attributes.required(in.mean, "mean");
      d.b = attributes.required(in.std_dev, "std");
      break;
    case Kind::lognormal:
      d.a = attributes.required(in.median, "median");
      d.b = attributes.required(in.log_std, "log_std");
      break;
    case Kind::choice:
    case Kind::seed: break;
  }
  return d;
}

StudyParameter read_parameter(pugi::xml_node n, const SourceText& src, const Schema& schema) {
  const Attributes attributes(n, src, schema);
  const StudyParameterInput in = study_bindings().parameter.read(attributes.values());
  StudyParameter p = in.parameter;
  p.where = attributes.where();
  const std::string distribution = in.distribution ? attributes.values().text("distribution") : "";
  p.values_where = attributes.at(in.distribution ? "distribution" : in.values ? "values" : "from");
  if (in.distribution) p.distribution = read_distribution(in, attributes, distribution);
  else
    for (const auto& [name, kinds] : distribution_attributes())
      if (!kinds.empty() && attributes.given(name)) throw InputError(attributes.at(name), name + " needs distribution=\"...\"");
  const bool has_options = static_cast<bool>(n.child("option"));
  if (attributes.given("element") || attributes.given("attribute")) {
    if (has_options) throw InputError(p.where, "parameter '" + p.name + "' has element/attribute and <option> children: use one");
    if (p.element.empty()) attributes.need("element");
    if (p.attribute.empty()) attributes.need("attribute");
    if (p.drawn_number()) {
      if (in.values) throw InputError(attributes.at("values"), "values does not belong to distribution=\"" + distribution + "\"");
    } else {
      p.values = parameter_values(in, attributes);
      for (const auto& v : p.values) p.sets.push_back({{p.element, p.attribute, v, p.values_where}});
    }
  } else {  // named options, each a group of sets
    if (p.drawn_number())
      throw InputError(p.values_where, "distribution=\"" + distribution + "\" draws a number: it needs element and attribute");
    const Schema& option = study_child_schema(schema, "option");
    for (pugi::xml_node c : n.children()) {
      if (c.type() != pugi::node_element) continue;
      if (std::string_view(c.name()) != "option")
        throw InputError(src.location(c.offset_debug()), "<parameter> has no child <" + std::string(c.name()) + ">; expected <option>");
      p.values.push_back(study_bindings().option.read(Attributes(c, src, option).values()).value);
      std::vector<StudySet> sets;
      for (pugi::xml_node x : c.children()) {
        if (x.type() != pugi::node_element) continue;
        if (std::string_view(x.name()) != "set")
          throw InputError(src.location(x.offset_debug()), "<option> has no child <" + std::string(x.name()) + ">; expected <set>");
        sets.push_back(read_set(x, src, study_child_schema(option, "set")));
      }
      p.sets.push_back(std::move(sets));
    }
    if (p.values.empty())
      throw InputError(p.where, "parameter '" + p.name + "' needs element/attribute with values, a distribution, or <option> children");
  }
  if (p.distribution && p.distribution->kind == Distribution::Kind::choice) p.distribution->n_choices = p.values.size();
  return p;
}

StudyResult read_result(pugi::xml_node n, const SourceText& src, const Schema& schema) {
  const Attributes attributes(n, src, schema);
  StudyResult r = study_bindings().result.read(attributes.values());
  r.where = attributes.where();
  if (attributes.given("from") || attributes.given("to")) {
    if (attributes.given("window")) throw InputError(attributes.at("window"), "a result has window=\"...\" or from/to, not both");
    r.window = StudyResult::Window::times;
    for (const char* bound : {"from", "to"})
      if (!attributes.given(bound)) attributes.need(bound);
    if (!(r.t1 >= r.t0)) throw InputError(attributes.at("to"), "a time window needs to >= from");
  }
  if (r.at)
    for (const char* other : {"peak", "window", "from", "to"})
      if (attributes.given(other))
        throw InputError(attributes.at(other), std::string("at=\"...\" takes the value at a time: ") + other + " does not apply");
  return r;
}

// Every set of the study must reach something in the deck; a drawn number's too.
void check_reach(const StudySpec& s, const pugi::xml_document& base) {
  for (const auto& p : s.parameters) {
    for (const auto& group : p.sets)
      for (const auto& set : group)
        if (select(base, set).empty()) throw InputError(set.where, "element '" + set.element + "' matches nothing in " + s.deck);
    const StudySet drawn{p.element, p.attribute, "", p.where};
    if (p.drawn_number() && select(base, drawn).empty())
      throw InputError(p.where, "element '" + p.element + "' matches nothing in " + s.deck);
  }
}

}  // namespace

std::size_t StudySpec::n_grid() const {
  std::size_t n = 1;
  for (const auto& p : parameters)
    if (!p.drawn()) n *= p.values.size();
  return n;
}

StudySpec read_study(const std::string& path, const InputLimits& limits) {
  const SourceText src = SourceText::load(path);
  pugi::xml_document doc;
  const pugi::xml_parse_result parsed = doc.load_buffer(src.text().data(), src.text().size());
  if (!parsed) throw InputError(src.location(parsed.offset), std::string("malformed XML: ") + parsed.description());
  const pugi::xml_node root = doc.document_element();
  if (std::string_view(root.name()) != "study")
    throw InputError(src.location(root.offset_debug()), "a study file's root element is <study>, not <" + std::string(root.name()) + ">");
  const Schema& schema = study_schema();
  const Attributes attributes(root, src, schema);
  const StudyInput in = study_bindings().study.read(attributes.values());
  StudySpec s = in.spec;
  s.path = path;
  if (s.name.find_first_of("/\\") != std::string::npos)
    throw InputError(attributes.at("name"), "a study name becomes a file name: no slashes");
  s.deck = fs::path(input_file_path(limits, fs::absolute(path).string(), s.deck, attributes.at("deck"))).lexically_normal().string();

  std::set<std::string> names;
  for (pugi::xml_node n : root.children()) {
    if (n.type() != pugi::node_element) continue;
    const std::string tag = n.name();
    if (tag == "parameter") {
      StudyParameter p = read_parameter(n, src, study_child_schema(schema, "parameter"));
      if (!names.insert(p.name).second) throw InputError(p.where, "duplicate column name '" + p.name + "'");
      s.parameters.push_back(std::move(p));
    } else if (tag == "result") {
      StudyResult r = read_result(n, src, study_child_schema(schema, "result"));
      if (!names.insert(r.name).second) throw InputError(r.where, "duplicate column name '" + r.name + "'");
      s.results.push_back(std::move(r));
    } else {
      throw InputError(src.location(n.offset_debug()), "<study> has no child <" + tag + ">; expected <parameter> or <result>");
    }
  }
  if (s.parameters.empty()) throw InputError(src.location(root.offset_debug()), "the study varies no <parameter>");
  if (const std::string& group = in.group_by; !group.empty()) {
    const SourceLocation& where = attributes.at("group_by");
    const auto it = std::find_if(s.parameters.begin(), s.parameters.end(), [&](const auto& p) { return p.name == group; });
    if (it == s.parameters.end()) throw InputError(where, "group_by names no <parameter> of the study: '" + group + "'");
    if (it->drawn_number())
      throw InputError(where, "group_by=\"" + group + "\" names a parameter drawn from a distribution; expected one with listed "
                              "values or options (or distribution=\"choice\")");
    s.group_by = static_cast<std::size_t>(it - s.parameters.begin());
  }
  if (s.results.empty()) throw InputError(src.location(root.offset_debug()), "the study tabulates no <result>");
  const bool drawn = std::any_of(s.parameters.begin(), s.parameters.end(), [](const auto& p) { return p.drawn(); });
  if (s.samples > 1 && !drawn)
    throw InputError(attributes.at("samples"), "samples repeats identical cases: no <parameter> has a distribution");
  // Multiplied in doubles so that a huge grid cannot wrap around.
  double n_cases = static_cast<double>(s.samples);
  for (const auto& p : s.parameters)
    if (!p.drawn()) n_cases *= static_cast<double>(p.values.size());
  if (n_cases > 100000)
    throw InputError(src.location(root.offset_debug()), "the study has " + sample_text(n_cases) + " cases; the limit is 100000");

  check_reach(s, Expander(limits).load(s.deck, 0));
  return s;
}

std::vector<StudySet> StudyCase::sets(const StudySpec& study) const {
  std::vector<StudySet> out;
  for (std::size_t i = 0; i < study.parameters.size(); ++i) {
    const auto& p = study.parameters[i];
    if (p.drawn_number()) out.push_back({p.element, p.attribute, values[i], p.values_where});
    else out.insert(out.end(), p.sets[choice[i]].begin(), p.sets[choice[i]].end());
  }
  return out;
}

namespace {

// Latin hypercube: per grid point and drawn parameter, the stratum of each sample.
using Strata = std::vector<std::vector<std::size_t>>;  // [parameter][sample]

Strata latin_strata(const StudySpec& study, std::size_t grid_point) {
  Strata strata(study.parameters.size());
  for (std::size_t i = 0; i < study.parameters.size(); ++i)
    if (study.parameters[i].drawn())
      strata[i] = latin_permutation(splitmix64(splitmix64(~study.seed, grid_point + 1), i + 1), study.samples);
  return strata;
}

StudyCase make_case(const StudySpec& study, std::size_t index, const Strata* strata) {
  StudyCase c;
  c.index = index;
  c.seed = case_seed(study.seed, index);
  const std::size_t sample = (index - 1) % study.samples;
  std::size_t rest = (index - 1) / study.samples;  // the grid point, the last listed parameter fastest
  c.choice.resize(study.parameters.size());
  c.values.resize(study.parameters.size());
  for (std::size_t i = study.parameters.size(); i-- > 0;) {
    const auto& p = study.parameters[i];
    if (p.drawn()) continue;
    c.choice[i] = rest % p.values.size();
    rest /= p.values.size();
    c.values[i] = p.values[c.choice[i]];
  }
  for (std::size_t i = 0; i < study.parameters.size(); ++i) {
    const auto& p = study.parameters[i];
    if (!p.drawn()) continue;
    double u = unit_draw(splitmix64(c.seed, i + 1));  // parameter i's own draw: adding one changes no other
    if (strata) u = (static_cast<double>((*strata)[i][sample]) + u) / static_cast<double>(study.samples);
    const double v = sample_value(*p.distribution, u);
    if (p.drawn_number()) {
      c.choice[i] = static_cast<std::size_t>(-1);
      c.values[i] = sample_text(v);
    } else {
      c.choice[i] = std::min(static_cast<std::size_t>(v), p.values.size() - 1);
      c.values[i] = p.values[c.choice[i]];
    }
  }
  return c;
}

}  // namespace

StudyCase study_case(const StudySpec& study, std::size_t index) {
  if (!study.latin) return make_case(study, index, nullptr);
  const Strata strata = latin_strata(study, (index - 1) / study.samples);
  return make_case(study, index, &strata);
}

std::vector<StudyCase> study_cases(const StudySpec& study) {
  std::vector<StudyCase> cases;
  const std::size_t n = study.n_cases();
  cases.reserve(n);
  Strata strata;
  for (std::size_t k = 1; k <= n; ++k) {
    if (study.latin && (k - 1) % study.samples == 0) strata = latin_strata(study, (k - 1) / study.samples);
    cases.push_back(make_case(study, k, study.latin ? &strata : nullptr));
  }
  return cases;
}

std::vector<StudyCase> write_case_decks(const StudySpec& study, const std::string& dir, const InputLimits& limits) {
  fs::create_directories(dir);
  const pugi::xml_document base = Expander(limits).load(study.deck, 0);
  std::vector<StudyCase> cases = study_cases(study);
  for (StudyCase& c : cases) {
    pugi::xml_document doc;
    doc.reset(base);
    std::string label = "case " + std::to_string(c.index) + " of study '" + study.name + "' (" + study.path + "):";
    for (std::size_t i = 0; i < study.parameters.size(); ++i) label += " " + study.parameters[i].name + " = " + c.values[i];
    for (const auto& set : c.sets(study)) apply(doc, set);
    label += "; case seed " + std::to_string(c.seed);
    doc.prepend_child(pugi::node_comment).set_value((" " + label + "; generated from " + study.deck + " ").c_str());
    char file[32];
    std::snprintf(file, sizeof file, "case_%03zu.xml", c.index);
    c.deck_path = (fs::path(dir) / file).string();
    save_xml_file(doc, c.deck_path);
  }
  return cases;
}

std::string study_deck_text(const StudySpec& study, const std::vector<StudySet>& sets, const InputLimits& limits) {
  pugi::xml_document doc = Expander(limits).load(study.deck, 0);
  for (const auto& set : sets) apply(doc, set);
  std::ostringstream out;
  doc.save(out, "  ");
  return out.str();
}

}  // namespace trestle
