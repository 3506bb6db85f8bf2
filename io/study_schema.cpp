#include "io/study_schema.hpp"

#include <memory>
#include <sstream>
#include <stdexcept>

namespace trestle {

namespace {

template <class T>
std::shared_ptr<const Schema> child(const FieldBinding<T>& b) {
  return std::make_shared<const Schema>(b.schema());
}

FieldBinding<StudySet> make_set() {
  FieldBinding<StudySet> b("set", "In an <option>: the option sets this attribute of the deck's elements the expression selects.");
  b.text("element", &StudySet::element, "XPath expression selecting one or more elements of the deck (includes inlined).");
  b.text("attribute", &StudySet::attribute, "The attribute set, or added, on each of them.");
  b.text("value", &StudySet::value, "Its value; checked against the deck's schema when the study is read.");
  return b;
}

FieldBinding<StudyOptionInput> make_option(const FieldBinding<StudySet>& set) {
  FieldBinding<StudyOptionInput> b("option", "One named value of a <parameter> that may change several attributes (its <set> children).");
  b.text("value", &StudyOptionInput::value, "The value as the tables show it.");
  b.schema().children.push_back({"set", child(set)});
  return b;
}

FieldBinding<StudyParameterInput> make_parameter(const FieldBinding<StudyOptionInput>& option) {
  FieldBinding<StudyParameter> named("", "");
  named.text("name", &StudyParameter::name, "Column name (unique among parameters and results).");
  named.text("unit", &StudyParameter::unit, "Unit shown in the Markdown table's header.").optional();
  named.text("element", &StudyParameter::element,
             "XPath expression selecting the deck elements whose attribute varies (with attribute).")
      .optional();
  named.text("attribute", &StudyParameter::attribute, "The attribute that varies (with element).").optional();
  using P = StudyParameterInput;
  FieldBinding<P> b("parameter",
                    "A column of the study: one attribute of the deck (element, attribute) takes each of a list of values, "
                    "or a value drawn at random for each case (distribution), or the <option> children name groups of "
                    "changes. Listed values and options multiply into a grid of cases; with distribution, each case draws "
                    "its own value from the case seed.");
  b.include(named, [](P& in) -> StudyParameter& { return in.parameter; });
  b.text("values", &P::values,
         "Values, separated by spaces. A word first:last or first:step:last of numbers is a range (step 1 when omitted; "
         "the last value is kept when a whole number of steps reaches it within 1e-12), e.g. 0.5:0.25:1.5 is 0.5 0.75 1 "
         "1.25 1.5. With distribution=\"choice\", the values drawn from.")
      .optional();
  b.real("from", &P::from, "", "Range start (with to and step; the same as values=\"from:step:to\").").optional();
  b.real("to", &P::to, "", "Range end.").optional();
  b.real("step", &P::step, "", "Range step.").optional().positive();
  using Kind = Distribution::Kind;
  b.choice("distribution", &P::distribution,
           {{"uniform", Kind::uniform}, {"normal", Kind::normal}, {"lognormal", Kind::lognormal}, {"choice", Kind::choice},
            {"seed", Kind::seed}},
           "Draw the value for each case: uniform in [min, max); normal (mean, std); lognormal (median, log_std: x = "
           "median exp(log_std z)); choice: one of the values or options, each as likely; seed: a whole number in [1, "
           "2^31], e.g. a road profile's seed.")
      .optional();
  b.real("min", &P::min, "", "uniform: lower end.").optional();
  b.real("max", &P::max, "", "uniform: upper end (> min).").optional();
  b.real("mean", &P::mean, "", "normal: mean.").optional();
  b.real("std", &P::std_dev, "", "normal: standard deviation.").optional().positive();
  b.real("median", &P::median, "", "lognormal: median (> 0).").optional().positive();
  b.real("log_std", &P::log_std, "1", "lognormal: standard deviation of ln x.").optional().positive();
  b.schema().children.push_back({"option", child(option)});
  return b;
}

FieldBinding<StudyResult> make_result() {
  using R = StudyResult;
  FieldBinding<R> b("result",
                    "A result column: from one channel of a history of the case's run, its peak, its dynamic amplification "
                    "factor or its value at a time.");
  b.text("name", &R::name, "Column name (unique among parameters and results).");
  b.text("unit", &R::unit, "Unit shown in the Markdown table's header.").optional();
  b.text("history", &R::history,
         "A recorder of the deck (its name), or a history of a vehicle run: contact_forces (channels VEHICLE_wheelN_P, "
         "N), vehicle_ID (the vehicle's DOFs and sensors, e.g. body_az).");
  b.text("channel", &R::channel, "The history's channel; may be omitted when it has only one.").optional();
  b.choice("peak", &R::peak, {{"abs", R::Peak::abs}, {"max", R::Peak::max}, {"min", R::Peak::min}, {"daf", R::Peak::daf}},
           "abs: largest magnitude; max, min; daf: the dynamic amplification factor of a bridge displacement, reaction "
           "or element force against the static crawl of the same vehicles (as trestle run reports it).")
      .defaults_to("abs");
  // Window::times is what from/to give, not a word of window.
  b.choice("window", &R::window,
           {{"deck", R::Window::deck}, {"run", R::Window::run}, {"on_bridge", R::Window::on_bridge}},
           "Where the peak is taken: as the deck's <vbi peaks> says, the whole run, or while a wheel of some vehicle is "
           "on the bridge.")
      .defaults_to("deck");
  b.real("from", &R::t0, "s", "Peak only from this time on (with to; instead of window).").optional();
  b.real("to", &R::t1, "s", "Peak only up to this time.").optional();
  b.real("at", &R::at, "s", "Instead of a peak: the value at this time, interpolated linearly between the recorded rows.")
      .optional();
  return b;
}

FieldBinding<StudyInput> make_study(const FieldBinding<StudyParameterInput>& parameter, const FieldBinding<StudyResult>& result) {
  FieldBinding<StudySpec> spec("", "");
  spec.declare(ParamSpec::choice("version", {"1"}, "Study file format version."));  // the schema checks it; nothing holds it
  spec.text("name", &StudySpec::name, "Study name: the tables are NAME.csv, NAME.md and NAME.json, the cases in NAME/.");
  spec.text("title", &StudySpec::title, "Title of the Markdown table.").optional();
  spec.text("deck", &StudySpec::deck, "The deck every case starts from (relative to the study file).");
  spec.integer("seed", &StudySpec::seed,
               "Study seed: case k's seed is splitmix64 output k of this seed, and each drawn value a function of the "
               "case seed alone, so any case can be rerun by itself.")
      .defaults_to("1")
      .at_least(0);
  spec.integer("samples", &StudySpec::samples, "Cases drawn for each combination of listed values (with a distribution).")
      .defaults_to("1")
      .at_least(1)
      .at_most(100000);
  spec.choice("sampling", &StudySpec::latin, study_sampling_choices(),
              "random: independent draws; latin: Latin hypercube, each parameter's samples one in each of samples "
              "equally likely strata.")
      .defaults_to("random");
  FieldBinding<StudyInput> b("study",
                             "Root of a study file (trestle study STUDY): a deck, the parameters that vary and the results "
                             "tabulated; one case per combination of listed values, times samples when some parameter is "
                             "drawn at random. Each case's deck, seed and summary are kept; the tables end in statistics "
                             "rows.");
  b.include(spec, [](StudyInput& in) -> StudySpec& { return in.spec; });
  b.text("group_by", &StudyInput::group_by,
         "A listed parameter (values or options, or drawn by choice): the tables add statistics rows for each of its "
         "values, after those over all the cases.")
      .optional();
  b.schema().children.push_back({"parameter", child(parameter), 1});
  b.schema().children.push_back({"result", child(result), 1});
  return b;
}

StudyBindings make_bindings() {
  FieldBinding<StudySet> set = make_set();
  FieldBinding<StudyOptionInput> option = make_option(set);
  FieldBinding<StudyParameterInput> parameter = make_parameter(option);
  FieldBinding<StudyResult> result = make_result();
  FieldBinding<StudyInput> study = make_study(parameter, result);
  return {std::move(set), std::move(option), std::move(parameter), std::move(result), std::move(study)};
}

}  // namespace

const ChoiceTable<bool>& study_sampling_choices() {
  static const ChoiceTable<bool> table{{"random", false}, {"latin", true}};
  return table;
}

const StudyBindings& study_bindings() {
  static const StudyBindings bindings = make_bindings();
  return bindings;
}

const Schema& study_schema() { return study_bindings().study.schema(); }

const Schema& study_child_schema(const Schema& parent, const std::string& tag) {
  for (const auto& c : parent.children)
    if (c.tag == tag) return *c.schema;
  throw std::logic_error("<" + parent.name + "> has no child schema <" + tag + ">");
}

namespace {
void write_text(std::ostringstream& o, const Schema& s, int depth) {
  const std::string indent(static_cast<std::size_t>(2 * depth), ' ');
  o << indent << "<" << s.name << ">: " << s.doc << "\n";
  for (const auto& p : s.params) {
    o << indent << "  " << p.name;
    if (p.type == ParamType::choice) {
      o << " (";
      for (std::size_t i = 0; i < p.choices.size(); ++i) o << (i ? "|" : "") << p.choices[i];
      o << ")";
    }
    o << (p.required ? " [required]" : p.default_text.empty() ? "" : " [default " + p.default_text + "]") << ": " << p.doc
      << "\n";
  }
  for (const auto& c : s.children) write_text(o, *c.schema, depth + 1);
}
}  // namespace

std::string study_format_text() {
  std::ostringstream o;
  o << "STUDY FILE FORMAT (docs/deck-reference.md, 'Study files'):\n";
  write_text(o, study_schema(), 0);
  return o.str();
}

}  // namespace trestle
