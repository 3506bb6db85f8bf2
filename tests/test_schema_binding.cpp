// Field bindings (core/schema_binding.hpp): one declaration gives the schema the reader
// validates against and the code that fills the struct; and schemas with variants (<road>).
#include <catch2/catch.hpp>

#include <optional>
#include <string>

#include "core/schema_binding.hpp"
#include "plugins/vbi/vbi_problem.hpp"
#include "test_support_vbi.hpp"

namespace {

using namespace trestle;
using Catch::Matchers::Contains;

enum class Colour { red, green, blue };

struct Probe {
  double mass = -1;
  int count = -1;
  std::uint64_t seed = 0;
  bool on = false;
  std::string label = "unset";
  Vec3 axis{};
  std::vector<double> times;
  std::vector<Dof> dofs;
  Colour colour = Colour::red;
  std::optional<double> limit;
  double untouched = 42;
};

FieldBinding<Probe> probe_binding() {
  FieldBinding<Probe> b("probe", "A test item.");
  b.real("mass", &Probe::mass, "kg", "Mass.").positive();
  b.integer("count", &Probe::count, "Count.").defaults_to("3").at_least(1).at_most(10);
  b.integer("seed", &Probe::seed, "Seed.").defaults_to("7").at_least(0);
  b.boolean("on", &Probe::on, "Switch.").defaults_to("true");
  b.text("label", &Probe::label, "Label.").optional();
  b.vector3("axis", &Probe::axis, "1", "Axis.").defaults_to("0 0 1");
  b.real_list("times", &Probe::times, "s", "Times.").optional();
  b.dof_list("dofs", &Probe::dofs, "DOFs.").defaults_to("ux rz");
  b.choice("colour", &Probe::colour, {{"red", Colour::red}, {"green", Colour::green}, {"blue", Colour::blue}}, "Colour.")
      .defaults_to("green");
  b.real("limit", &Probe::limit, "m", "Limit.").optional().non_negative().below(5);
  b.real("other", &Probe::untouched, "1", "Declared optional, left as it was when absent.").optional();
  return b;
}

// The registries with <probe> as a model item that stores what its binding read.
Probe last;
Registries with_probe() {
  Registries r = test::builtin();
  static const FieldBinding<Probe> b = probe_binding();
  r.model_items.add("probe", {b.schema(), [](const ItemInput& in, Model&) { last = b.read(in.params); }});
  return r;
}

Probe read_probe(const std::string& attributes) {
  last = Probe{};
  last.mass = -2;  // read() starts from a default Probe, not from this
  const Registries r = with_probe();
  read_deck_text("probe.xml", test::in_model("<probe " + attributes + "/>\n"), r);
  return last;
}

}  // namespace

TEST_CASE("a binding's schema is the parameters as declared, with the choice list from its table") {
  const Schema s = probe_binding().schema();
  REQUIRE(s.params.size() == 11);
  CHECK(s.name == "probe");
  CHECK(s.params[0].name == "mass");
  CHECK(s.params[0].type == ParamType::real);
  CHECK(s.params[0].unit == "kg");
  CHECK(s.params[0].required);
  CHECK(s.params[0].range_text() == "> 0");
  CHECK(s.params[1].type == ParamType::integer);
  CHECK(s.params[1].default_text == "3");
  CHECK(s.params[1].range_text() == "[1, 10]");
  CHECK(s.params[8].type == ParamType::choice);
  CHECK(s.params[8].choices == std::vector<std::string>{"red", "green", "blue"});
  CHECK(s.params[9].range_text() == "[0, 5)");
  CHECK_FALSE(s.params[9].required);
}

TEST_CASE("a binding fills its struct: types, defaults, optional members, choices to enums") {
  const Probe p = read_probe("mass=\"2.5\" count=\"4\" label=\"x\" times=\"0.5 1\" colour=\"blue\" limit=\"1.5\" on=\"false\"");
  CHECK(p.mass == 2.5);
  CHECK(p.count == 4);
  CHECK(p.seed == 7u);  // default
  CHECK_FALSE(p.on);
  CHECK(p.label == "x");
  CHECK(p.axis == Vec3{0, 0, 1});
  CHECK(p.times == std::vector<double>{0.5, 1});
  CHECK(p.dofs == std::vector<Dof>{Dof::ux, Dof::rz});
  CHECK(p.colour == Colour::blue);
  REQUIRE(p.limit.has_value());
  CHECK(*p.limit == 1.5);
  CHECK(p.untouched == 42);

  const Probe q = read_probe("mass=\"1\"");
  CHECK(q.colour == Colour::green);  // the default, through the table
  CHECK(q.label == "unset");         // optional without default: as the struct had it
  CHECK_FALSE(q.limit.has_value());
  CHECK(q.times.empty());
  CHECK(q.on);
}

TEST_CASE("a binding's ranges and choices are still checked by the reader, at file:line:column") {
  const auto error = [](const std::string& attributes) {
    try {
      read_probe(attributes);
    } catch (const InputError& e) {
      return e;
    }
    FAIL("no error for " << attributes);
    return InputError({}, "");
  };
  const InputError a = error("mass=\"0\"");
  CHECK(a.where().file == "probe.xml");
  CHECK(a.where().line == 3);
  CHECK(a.where().column == 8);  // <probe mass=: the attribute's first character
  CHECK_THAT(a.message(), Contains("attribute 'mass'") && Contains("> 0"));
  const InputError b = error("mass=\"1\" count=\"11\"");
  CHECK(b.where().column == 17);
  CHECK_THAT(b.message(), Contains("[1, 10]"));
  CHECK_THAT(error("mass=\"1\" colour=\"pink\"").message(), Contains("one of: red, green, blue"));
  CHECK_THAT(error("mass=\"1\" limit=\"5\"").message(), Contains("[0, 5)"));
  CHECK_THAT(error("count=\"2\"").message(), Contains("missing required attribute 'mass'"));
}

TEST_CASE("a binding finds a parameter by its member: name, location, whether given") {
  const FieldBinding<Probe> b = probe_binding();
  CHECK(b.name_of(&Probe::mass) == "mass");
  CHECK(b.name_of(&Probe::colour) == "colour");
  CHECK(b.name_of(&Probe::limit) == "limit");
  CHECK(b.name_of(&Probe::untouched) == "other");
  FieldBinding<Probe> partial("partial", "Binds the mass only.");
  partial.real("mass", &Probe::mass, "kg", "Mass.");
  CHECK_THROWS_AS(partial.name_of(&Probe::count), std::logic_error);  // a member no parameter fills
  ParamValues values;
  Registries r = test::builtin();
  r.model_items.add("probe", {b.schema(), [&](const ItemInput& in, Model&) { values = in.params; }});
  read_deck_text("probe.xml", test::in_model("<probe count=\"2\" mass=\"1\"/>\n"), r);
  const SourceLocation at = b.where(values, &Probe::mass);
  CHECK(at.line == 3);
  CHECK(at.column == 18);  // <probe count="2" mass=: the attribute's first character
  CHECK(b.has(values, &Probe::mass));
  CHECK(b.given(values, &Probe::mass));
  CHECK(b.has(values, &Probe::colour));          // by default
  CHECK_FALSE(b.given(values, &Probe::colour));  // but not written
  CHECK_FALSE(b.has(values, &Probe::limit));     // optional, absent
}

TEST_CASE("a choice table maps both ways") {
  const ChoiceTable<Colour> t{{"red", Colour::red}, {"blue", Colour::blue}};
  CHECK(t.value("blue") == Colour::blue);
  CHECK(t.name(Colour::red) == "red");
  CHECK(t.names() == std::vector<std::string>{"red", "blue"});
  CHECK_THROWS_AS(t.value("green"), std::logic_error);
}

namespace {

// <shape kind="circle" r="..."> or <shape kind="box" a="..." b="...">: one tag, two schemas.
Registries with_shapes(std::string& read_kind) {
  Registries r = test::builtin();
  Schema s("shape", "A shape.");
  s.add(ParamSpec::text("id", "Name."));
  s.add(ParamSpec::choice("kind", {}, "Its kind."));
  s.variant_attribute = "kind";
  auto circle = std::make_shared<Schema>("circle", "A circle.");
  circle->add(ParamSpec::real("r", "m", "Radius.").positive());
  auto box = std::make_shared<Schema>("box", "A box.");
  box->add(ParamSpec::real("a", "m", "Width.").positive());
  box->add(ParamSpec::real("b", "m", "Depth.").defaults_to("1").positive());
  box->refusals.push_back({"r", "a box has no radius"});
  s.add_variant(circle).add_variant(box);
  r.model_items.add("shape", {s, [&read_kind](const ItemInput& in, Model&) {
                                read_kind = in.params.text("kind") + (in.params.has("b") ? " b=" + std::to_string(in.params.real("b")) : "");
                              }});
  return r;
}

}  // namespace

TEST_CASE("a schema with variants validates each kind against its own attributes") {
  std::string kind;
  const Registries r = with_shapes(kind);
  const auto read = [&](const std::string& shape) { read_deck_text("shapes.xml", test::in_model(shape + "\n"), r); };
  read("<shape id=\"c\" kind=\"circle\" r=\"2\"/>");
  CHECK(kind == "circle");
  read("<shape id=\"b\" kind=\"box\" a=\"2\"/>");
  CHECK(kind == "box b=1.000000");  // the variant's default
  CHECK_THROWS_WITH(read("<shape id=\"c\" kind=\"circle\" a=\"2\"/>"),
                    Contains("shapes.xml:3:29") && Contains("a does not apply to a shape of kind circle; valid: id, kind, r"));
  CHECK_THROWS_WITH(read("<shape id=\"c\" kind=\"box\" a=\"1\" r=\"2\"/>"), Contains("shapes.xml:3:32") && Contains("a box has no radius"));
  CHECK_THROWS_WITH(read("<shape id=\"c\" kind=\"box\" a=\"1\" z=\"2\"/>"),
                    Contains("shapes.xml:3:32") && Contains("unknown attribute 'z' on <shape kind=\"box\">"));
  CHECK_THROWS_WITH(read("<shape id=\"c\" kind=\"star\"/>"), Contains("shapes.xml:3:15") && Contains("one of: circle, box"));
  CHECK_THROWS_WITH(read("<shape id=\"c\"/>"), Contains("shapes.xml:3:2") && Contains("missing required attribute 'kind'"));
  CHECK_THROWS_WITH(read("<shape id=\"c\" kind=\"circle\"/>"), Contains("shapes.xml:3:2") && Contains("missing required attribute 'r'"));
}

namespace {

// A two-node beam deck with `analysis` inside <analysis>.
std::string beam_deck(const std::string& model, const std::string& analysis) {
  return "<trestle version=\"1\"><model dimension=\"2\">\n"
         "<node id=\"a\"/><node id=\"b\" x=\"10\"/>\n"
         "<material id=\"s\" E=\"2e11\" nu=\"0.3\" density=\"7850\"/><section id=\"r\" A=\"0.01\" Iy=\"1e-4\"/>\n"
         "<beam2d id=\"e\" n1=\"a\" n2=\"b\" material=\"s\" section=\"r\"/><fix node=\"a\" dofs=\"ux uz\"/><fix node=\"b\" dofs=\"uz\"/>\n" +
         model + "</model>\n<analysis>" + analysis + "</analysis></trestle>\n";
}

}  // namespace

TEST_CASE("the deck holds the analyses' choices as enum values, through their tables") {
  const Deck d = test::deck(beam_deck("", "<modal method=\"dense\" n_modes=\"2\"/>"
                                          "<transient dt=\"0.01\" n_steps=\"3\" method=\"modal\" n_modes=\"2\" initial=\"static\"/>"));
  CHECK(d.modal.method == EigenMethod::dense);
  CHECK(d.modal.n_modes == 2);
  CHECK(d.transient.method == TransientMethod::modal);
  CHECK(d.transient.initial == InitialCondition::Kind::static_equilibrium);
  const Deck plain = test::deck(beam_deck("", "<transient dt=\"0.01\" n_steps=\"3\"/>"));
  CHECK(plain.modal.method == EigenMethod::automatic);  // no <modal>: the struct's default
  CHECK(plain.transient.method == TransientMethod::direct);
  CHECK(plain.transient.initial == InitialCondition::Kind::rest);
}

TEST_CASE("<vbi> choices map to the coupling settings' values") {
  // The settings read, copied out of the deck (which the lambda's return destroys).
  struct Read {
    vbi::CouplingSettings coupling;
    vbi::PeakWindow peaks;
  };
  const auto vbi = [](const std::string& attributes) -> std::optional<Read> {
    const Deck d = read_deck_text("vbi.xml", beam_deck("", "<transient dt=\"0.01\" n_steps=\"3\"/><vbi " + attributes + "/>"),
                                  test::with_vbi());
    const auto* problem = d.model->find_extension<vbi::VbiProblem>();
    if (!problem) return std::nullopt;
    return Read{problem->coupling, problem->peaks};
  };
  const std::optional<Read> p = vbi("relaxation=\"aitken\" omega=\"0.5\" on_failure=\"warn\" initial=\"static\" peaks=\"on_bridge\" max_iterations=\"7\"");
  REQUIRE(p);
  CHECK(p->coupling.relaxation == vbi::CouplingSettings::Relaxation::aitken);
  CHECK(p->coupling.omega == 0.5);
  CHECK_FALSE(p->coupling.stop_on_failure);
  CHECK(p->coupling.initial_static);
  CHECK(p->coupling.max_iterations == 7);
  CHECK(p->peaks.kind == vbi::PeakWindow::Kind::on_bridge);
  const std::optional<Read> d = vbi("");
  REQUIRE(d);
  CHECK(d->coupling.method == "iterative");
  CHECK(d->coupling.relaxation == vbi::CouplingSettings::Relaxation::none);
  CHECK(d->coupling.stop_on_failure);
  CHECK_FALSE(d->coupling.initial_static);
  CHECK(d->coupling.static_samples == 400);
  CHECK(d->peaks.kind == vbi::PeakWindow::Kind::run);
}

TEST_CASE("<road> kinds: each takes its own attributes, with the defaults of its kind") {
  const auto roads = [](const std::string& road) {
    return read_deck_text("roads.xml", beam_deck(road + "\n", ""), test::with_vbi());
  };
  // A rail kind's band defaults to wavelengths of 80 m to 1 m; an iso8608 road's to 0.01 to 10 cycles/m.
  CHECK_THROWS_WITH(roads("<road id=\"r\" type=\"german_low\" n_min=\"1\"/>"), Contains("roads.xml:5:32") && Contains("n_max must exceed n_min"));
  CHECK_NOTHROW(roads("<road id=\"r\" type=\"german_low\" n_min=\"0.9\"/>"));
  CHECK_NOTHROW(roads("<road id=\"r\" type=\"iso8608\" n_min=\"9\"/>"));
  CHECK_THROWS_WITH(roads("<road id=\"r\" type=\"german_high\" tracks=\"coherent\"/>"),
                    Contains("roads.xml:5:33") && Contains("one of: identical, independent"));
  CHECK_THROWS_WITH(roads("<road id=\"r\" type=\"smooth\" seed=\"2\"/>"),
                    Contains("roads.xml:5:28") && Contains("seed does not apply to a road of type smooth; valid: id, type"));
  CHECK_THROWS_WITH(roads("<road id=\"r\" type=\"csv\"/>"), Contains("roads.xml:5:2") && Contains("missing required attribute 'file'"));
  CHECK_THROWS_WITH(roads("<road id=\"r\" type=\"gravel\"/>"), Contains("roads.xml:5:14") && Contains("one of: smooth, iso8608, csv, fra"));
  const Deck d = roads("<road id=\"s\" type=\"smooth\"/>");
  CHECK(d.model->find_extension<vbi::VbiProblem>()->roads.at("s")->smooth);
  // A csv road's file and its errors at file= (columns 1-based: file= begins at 25); a second road of an id at id=.
  CHECK_THROWS_WITH(roads("<road id=\"r\" type=\"csv\" file=\"no_such_profile.csv\"/>"), Contains("roads.xml:5:25") && Contains("cannot open"));
  CHECK_THROWS_WITH(roads("<road id=\"s\" type=\"smooth\"/><road id=\"s\" type=\"smooth\"/>"),
                    Contains("roads.xml:5:35") && Contains("duplicate road id 's'"));
}

TEST_CASE("<time_function> kinds: each takes its own attributes and gives its formula") {
  const auto functions = [](const std::string& items) { return test::deck(beam_deck(items + "\n", "")); };
  const Deck d = functions(
      "<time_function id=\"c\" type=\"constant\" value=\"2.5\"/>"
      "<time_function id=\"t\" type=\"table\" times=\"0 1 3\" values=\"0 2 -2\"/>"
      "<time_function id=\"h\" type=\"harmonic\" amplitude=\"3\" frequency=\"0.5\" phase=\"0.25\" offset=\"1\"/>"
      "<time_function id=\"s\" type=\"step\" t0=\"0.4\"/><time_function id=\"r\" type=\"ramp\" t0=\"1\" t1=\"3\"/>");
  const Model& m = *d.model;
  CHECK((*m.time_function("c"))(7.0) == 2.5);
  CHECK((*m.time_function("t"))(0.5) == Approx(1.0));   // halfway from 0 to 2
  CHECK((*m.time_function("t"))(2.5) == Approx(-1.0));  // three quarters from 2 to -2
  CHECK((*m.time_function("t"))(9.0) == -2.0);          // held beyond the last time
  // 3 sin(2 pi 0.5 t + 0.25) + 1 at t = 0.3, by hand: sin(0.3 pi + 0.25) = sin(1.1924778) = 0.9292870
  CHECK((*m.time_function("h"))(0.3) == Approx(3 * 0.9292870 + 1).epsilon(1e-6));
  CHECK((*m.time_function("s"))(0.39) == 0.0);
  CHECK((*m.time_function("s"))(0.4) == 1.0);
  CHECK((*m.time_function("r"))(0.5) == 0.0);
  CHECK((*m.time_function("r"))(1.5) == Approx(0.25));
  CHECK((*m.time_function("r"))(4.0) == 1.0);
  // An attribute of another kind was ignored before; now it is refused where it is written.
  CHECK_THROWS_WITH(functions("<time_function id=\"h\" type=\"harmonic\" t0=\"1\"/>"),
                    Contains("test.xml:5:39") && Contains("t0 does not apply to a time_function of type harmonic"));
  CHECK_THROWS_WITH(functions("<time_function id=\"c\" type=\"constant\" value=\"1\" t2=\"1\"/>"),
                    Contains("test.xml:5:49") && Contains("unknown attribute 't2' on <time_function type=\"constant\">"));
  CHECK_THROWS_WITH(functions("<time_function id=\"r\" type=\"ramp\" t0=\"2\"/>"),
                    Contains("test.xml:5:2") && Contains("missing required attribute 't1'"));
  CHECK_THROWS_WITH(functions("<time_function id=\"r\" type=\"ramp\" t0=\"2\" t1=\"2\"/>"),
                    Contains("test.xml:5:42") && Contains("a ramp needs t1 > t0"));
  CHECK_THROWS_WITH(functions("<time_function id=\"t\" type=\"table\" times=\"0 0\" values=\"1 2\"/>"),
                    Contains("test.xml:5:36") && Contains("table times must increase strictly"));
}
