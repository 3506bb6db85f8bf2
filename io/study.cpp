#include "io/study.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <pugixml.hpp>
#include <set>
#include <sstream>

#include "core/input_limits.hpp"
#include "io/atomic_file.hpp"
#include "io/source_text.hpp"

namespace trestle {

namespace fs = std::filesystem;

namespace {

constexpr int max_include_depth = 32;  // as the deck reader

// The attributes an element may have; anything else is an error at its own location.
void check_attributes(pugi::xml_node n, const SourceText& src, std::initializer_list<const char*> allowed) {
  for (pugi::xml_attribute a : n.attributes()) {
    bool ok = false;
    for (const char* name : allowed) ok = ok || std::string_view(a.name()) == name;
    if (!ok)
      throw InputError(src.attribute_location(n.offset_debug(), a.name()),
                       "<" + std::string(n.name()) + "> has no attribute '" + a.name() + "'");
  }
}

std::string required(pugi::xml_node n, const SourceText& src, const char* name) {
  pugi::xml_attribute a = n.attribute(name);
  if (!a || std::string_view(a.value()).empty())
    throw InputError(src.location(n.offset_debug()), "<" + std::string(n.name()) + "> needs " + name + "=\"...\"");
  return a.value();
}

std::vector<std::string> words(const std::string& text) {
  std::istringstream in(text);
  std::vector<std::string> out;
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

double number(pugi::xml_node n, const SourceText& src, const char* name) {
  const std::string text = required(n, src, name);
  std::size_t used = 0;
  double v = 0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || !std::isfinite(v))
    throw InputError(src.attribute_location(n.offset_debug(), name), std::string(name) + " must be a number, not '" + text + "'");
  return v;
}

// values="a b c", or from/to/step: the values of a parameter as they will be written.
std::vector<std::string> parameter_values(pugi::xml_node n, const SourceText& src) {
  if (n.attribute("values")) {
    auto v = words(n.attribute("values").value());
    if (v.empty()) throw InputError(src.attribute_location(n.offset_debug(), "values"), "values lists nothing");
    return v;
  }
  const double from = number(n, src, "from"), to = number(n, src, "to"), step = number(n, src, "step");
  if (!(step > 0) || to < from)
    throw InputError(src.attribute_location(n.offset_debug(), "step"), "a range needs from <= to and step > 0");
  const double count = std::floor((to - from) / step * (1 + 1e-12)) + 1;
  if (count > 10000) throw InputError(src.attribute_location(n.offset_debug(), "step"), "the range has more than 10000 values");
  std::vector<std::string> out;
  for (int k = 0; k < static_cast<int>(count); ++k) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.12g", from + k * step);
    out.emplace_back(buf);
  }
  return out;
}

StudySet read_set(pugi::xml_node n, const SourceText& src) {
  check_attributes(n, src, {"element", "attribute", "value"});
  return {required(n, src, "element"), required(n, src, "attribute"), required(n, src, "value"), src.location(n.offset_debug())};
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
            input_file_path(limits_, src.path(), required(c, src, "file"), src.attribute_location(c.offset_debug(), "file"));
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

StudySpec read_study(const std::string& path, const InputLimits& limits) {
  const SourceText src = SourceText::load(path);
  pugi::xml_document doc;
  const pugi::xml_parse_result parsed = doc.load_buffer(src.text().data(), src.text().size());
  if (!parsed) throw InputError(src.location(parsed.offset), std::string("malformed XML: ") + parsed.description());
  const pugi::xml_node root = doc.document_element();
  if (std::string_view(root.name()) != "study")
    throw InputError(src.location(root.offset_debug()), "a study file's root element is <study>, not <" + std::string(root.name()) + ">");
  check_attributes(root, src, {"version", "name", "title", "deck"});
  if (std::string_view(root.attribute("version").value()) != "1")
    throw InputError(src.attribute_location(root.offset_debug(), "version"), "this Trestle reads study files of version=\"1\"");
  StudySpec s;
  s.path = path;
  s.name = required(root, src, "name");
  if (s.name.find_first_of("/\\") != std::string::npos)
    throw InputError(src.attribute_location(root.offset_debug(), "name"), "a study name becomes a file name: no slashes");
  s.title = root.attribute("title").value();
  s.deck = fs::path(input_file_path(limits, fs::absolute(path).string(), required(root, src, "deck"),
                                    src.attribute_location(root.offset_debug(), "deck")))
               .lexically_normal()
               .string();

  std::set<std::string> names;
  for (pugi::xml_node n : root.children()) {
    if (n.type() != pugi::node_element) continue;
    const std::string tag = n.name();
    if (tag == "parameter") {
      check_attributes(n, src, {"name", "unit", "element", "attribute", "values", "from", "to", "step"});
      StudyParameter p;
      p.name = required(n, src, "name");
      p.unit = n.attribute("unit").value();
      p.where = src.location(n.offset_debug());
      if (n.attribute("element")) {  // one attribute takes each value
        const std::string element = required(n, src, "element"), attribute = required(n, src, "attribute");
        p.values = parameter_values(n, src);
        for (const auto& v : p.values) p.sets.push_back({{element, attribute, v, p.where}});
      } else {  // named options, each a group of sets
        for (pugi::xml_node o : n.children("option")) {
          check_attributes(o, src, {"value"});
          p.values.push_back(required(o, src, "value"));
          std::vector<StudySet> sets;
          for (pugi::xml_node x : o.children("set")) sets.push_back(read_set(x, src));
          p.sets.push_back(std::move(sets));
        }
        if (p.values.empty())
          throw InputError(p.where, "parameter '" + p.name + "' needs element/attribute with values, or <option> children");
      }
      if (!names.insert(p.name).second) throw InputError(p.where, "duplicate column name '" + p.name + "'");
      s.parameters.push_back(std::move(p));
    } else if (tag == "result") {
      check_attributes(n, src, {"name", "unit", "history", "channel", "peak"});
      StudyResult r;
      r.name = required(n, src, "name");
      r.unit = n.attribute("unit").value();
      r.history = required(n, src, "history");
      r.channel = n.attribute("channel").value();
      r.where = src.location(n.offset_debug());
      const std::string peak = n.attribute("peak") ? n.attribute("peak").value() : "abs";
      if (peak == "abs") r.peak = StudyResult::Peak::abs;
      else if (peak == "max") r.peak = StudyResult::Peak::max;
      else if (peak == "min") r.peak = StudyResult::Peak::min;
      else if (peak == "daf") r.peak = StudyResult::Peak::daf;
      else throw InputError(src.attribute_location(n.offset_debug(), "peak"), "peak is abs, max, min or daf, not '" + peak + "'");
      if (!names.insert(r.name).second) throw InputError(r.where, "duplicate column name '" + r.name + "'");
      s.results.push_back(std::move(r));
    } else {
      throw InputError(src.location(n.offset_debug()), "<study> has no child <" + tag + ">; expected <parameter> or <result>");
    }
  }
  if (s.parameters.empty()) throw InputError(src.location(root.offset_debug()), "the study varies no <parameter>");
  if (s.results.empty()) throw InputError(src.location(root.offset_debug()), "the study tabulates no <result>");
  std::size_t n_cases = 1;
  for (const auto& p : s.parameters) n_cases *= p.values.size();
  if (n_cases > 100000) throw InputError(src.location(root.offset_debug()), "the study has " + std::to_string(n_cases) + " cases; the limit is 100000");

  // Every set must reach something in the deck.
  const pugi::xml_document base = Expander(limits).load(s.deck, 0);
  for (const auto& p : s.parameters)
    for (const auto& group : p.sets)
      for (const auto& set : group)
        if (select(base, set).empty()) throw InputError(set.where, "element '" + set.element + "' matches nothing in " + s.deck);
  return s;
}

std::vector<StudyCase> write_case_decks(const StudySpec& study, const std::string& dir, const InputLimits& limits) {
  fs::create_directories(dir);
  const pugi::xml_document base = Expander(limits).load(study.deck, 0);
  std::size_t n = 1;
  for (const auto& p : study.parameters) n *= p.values.size();
  std::vector<StudyCase> cases;
  for (std::size_t k = 0; k < n; ++k) {
    StudyCase c;
    c.index = k + 1;
    c.choice.resize(study.parameters.size());
    std::size_t rest = k;
    for (std::size_t i = study.parameters.size(); i-- > 0;) {
      c.choice[i] = rest % study.parameters[i].values.size();
      rest /= study.parameters[i].values.size();
    }
    pugi::xml_document doc;
    doc.reset(base);
    std::string label = "case " + std::to_string(c.index) + " of study '" + study.name + "' (" + study.path + "):";
    for (std::size_t i = 0; i < study.parameters.size(); ++i) {
      const auto& p = study.parameters[i];
      label += " " + p.name + " = " + p.values[c.choice[i]];
      for (const auto& set : p.sets[c.choice[i]]) apply(doc, set);
    }
    doc.prepend_child(pugi::node_comment).set_value((" " + label + "; generated from " + study.deck + " ").c_str());
    char file[32];
    std::snprintf(file, sizeof file, "case_%03zu.xml", c.index);
    c.deck_path = (fs::path(dir) / file).string();
    save_xml_file(doc, c.deck_path);
    cases.push_back(std::move(c));
  }
  return cases;
}

}  // namespace trestle
