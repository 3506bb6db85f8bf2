// Every kind of input error the deck reader reports: the message must say what is wrong and
// the location must point at the offending element (the first character of its tag name) or
// attribute (the first character of the attribute name), as file:line:column.
#include <catch2/catch.hpp>

#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <functional>
#include <initializer_list>
#include <string>

#include "test_support.hpp"

namespace {

namespace fs = std::filesystem;
using Catch::Matchers::Contains;
using trestle::InputError;
using trestle::test::deck;
using trestle::test::in_model;

// The raw string literals below start with a newline so that each deck line sits on its own
// source line; that first newline is dropped, so the first line of the literal is line 1.
std::string lines(const char* text) { return text[0] == '\n' ? text + 1 : text; }

// Runs `read`, which must throw InputError, and checks where it points and what it says.
void expect_error_from(const std::function<void()>& read, const std::string& file, int line, int column,
                       std::initializer_list<std::string> words) {
  try {
    read();
  } catch (const InputError& e) {
    INFO("error: " << e.what());
    CHECK(e.where().file == file);
    CHECK(e.where().line == line);
    CHECK(e.where().column == column);
    // One line, "file:line:column: message".
    CHECK_THAT(e.what(), Catch::Matchers::StartsWith(e.where().str() + ": "));
    CHECK(std::string(e.what()).find('\n') == std::string::npos);
    for (const auto& w : words) CHECK_THAT(e.what(), Contains(w));
    return;
  }
  FAIL("the deck was read without an InputError; expected one at " << file << ":" << line << ":" << column);
}

// The same for a deck in memory named `file`.
void expect_error(const std::string& text, int line, int column, std::initializer_list<std::string> words,
                  const std::string& file = "test.xml") {
  expect_error_from([&] { deck(text, file); }, file, line, column, words);
}

// A fresh directory under the system temporary directory, removed at the end of the test.
struct TempDir {
  fs::path path;
  TempDir() {
    // The process id and a counter: ctest runs this file's cases in parallel processes, and two
    // of them once read the same clock tick (one's include cycle overwrote the other's files).
    // A name left by a killed run is skipped.
    static std::atomic<int> counter{0};
    do
      path = fs::temp_directory_path() /
             ("trestle-deck-errors-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
    while (!fs::create_directory(path));
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  // Writes `text` to `relative` (creating directories) and returns the full path as a string.
  std::string write(const std::string& relative, const std::string& text) const {
    const fs::path p = path / relative;
    fs::create_directories(p.parent_path());
    std::ofstream(p) << text;
    return p.string();
  }
};

void expect_file_error(const std::string& main_path, const std::string& file, int line, int column,
                       std::initializer_list<std::string> words) {
  expect_error_from([&] { trestle::read_deck(main_path, trestle::test::builtin()); }, file, line, column, words);
}

// Lines 3 to 6 of a deck made with in_model(): two nodes, a material and a section; the
// element under test goes on line 7.
const std::string beam_parts = lines(R"(
<node id="a"/>
<node id="b" x="1"/>
<material id="s" E="2e11" nu="0.3" density="7850"/>
<section id="r" A="0.01" Iy="1e-5" Iz="1e-5" J="2e-5"/>
)");

}  // namespace

TEST_CASE("a valid deck reads without error (the error decks below differ from it in one place)") {
  const auto d = deck(in_model(beam_parts + R"(<frame3d id="m" n1="a" n2="b" material="s" section="r"/>
<fix node="a" dofs="ux uy uz rx ry rz"/>
<nodal_load node="@1,0,0" fz="-10"/>
)"));
  CHECK(d.model->n_nodes() == 2);
  CHECK(d.model->elements().size() == 1);
}

TEST_CASE("malformed XML: an unclosed tag") {
  // <node> on line 3 is never closed; pugixml notices at the name of </model> on line 4.
  expect_error(lines(R"(
<trestle version="1">
<model>
<node id="a">
</model>
</trestle>
)"),
               4, 3, {"malformed XML", "mismatch"});
}

TEST_CASE("malformed XML: the file ends inside an element") {
  expect_error(lines(R"(
<trestle version="1">
<model>
<node id="a"/>
)"),
               3, 15, {"malformed XML"});  // pugixml points at the last character of the file
}

TEST_CASE("the root element must be <trestle>") {
  expect_error(lines(R"(
<?xml version="1.0"?>
<!-- a comment before the root -->
<deck version="1">
<model/>
</deck>
)"),
               3, 2, {"the root element must be <trestle>, not <deck>"});
}

TEST_CASE("the root element needs a version") {
  expect_error(lines(R"(
<trestle title="no version">
<model/>
</trestle>
)"),
               1, 2, {"<trestle> needs a version attribute", "version=\"1\""});
}

TEST_CASE("an unsupported deck version") {
  // Column 20: the 'v' of version, after the title attribute.
  expect_error(lines(R"(
<trestle title="x" version="2">
<model/>
</trestle>
)"),
               1, 20, {"unsupported deck version '2'", "reads version 1"});
}

TEST_CASE("an unknown element inside <model> lists the valid names") {
  expect_error(in_model(lines(R"(
<node id="a"/>
<nodes id="b"/>
)")),
               4, 2, {"unknown element <nodes> inside <model>", "frame3d", "node", "grillage", "material"});
}

TEST_CASE("an unknown element inside <references> lists the valid names") {
  expect_error(lines(R"(
<trestle version="1">
<model/>
<references>
  <frequencies label="x" mode="1" value="3"/>
</references>
</trestle>
)"),
               4, 4, {"unknown element <frequencies> inside <references>", "displacement, frequency"});
}

TEST_CASE("an unknown attribute lists the valid attributes") {
  expect_error(in_model(lines(R"(
<material id="s" E="2e11" nu="0.3" rho="7850"/>
)")),
               3, 36, {"unknown attribute 'rho' on <material>", "valid: id, E, nu, G, density"});
}

TEST_CASE("a missing required attribute") {
  expect_error(in_model(lines(R"(
<node id="a"/>
<material id="s" E="2e11" nu="0.3"/>
)")),
               4, 2, {"<material> is missing required attribute 'density'", "Mass density"});
}

TEST_CASE("a malformed number") {
  expect_error(in_model(lines(R"(
<material id="s" E="2.0e11x" nu="0.3" density="7850"/>
)")),
               3, 18, {"attribute 'E'", "expected a number in Pa", "got '2.0e11x'"});
}

TEST_CASE("a malformed whole number") {
  expect_error(lines(R"(
<trestle version="1">
<model/>
<analysis><modal n_modes="6.5"/></analysis>
</trestle>
)"),
               3, 18, {"attribute 'n_modes'", "expected a whole number", "got '6.5'"});
}

TEST_CASE("numbers out of range") {
  SECTION("a negative Young's modulus") {
    expect_error(in_model(lines(R"(
<material id="s" E="-2e11" nu="0.3" density="7850"/>
)")),
                 3, 18, {"attribute 'E'", "range > 0", "got '-2e11'"});
  }
  SECTION("Poisson's ratio of 0.5") {
    expect_error(in_model(lines(R"(
<material id="s" E="2e11" nu="0.5" density="7850"/>
)")),
                 3, 27, {"attribute 'nu'", "range [-0.999, 0.5)", "got '0.5'"});
  }
  SECTION("a model dimension of 4") {
    expect_error(lines(R"(
<trestle version="1">
<model dimension="4"/>
</trestle>
)"),
                 2, 8, {"attribute 'dimension'", "range [2, 3]", "got '4'"});
  }
}

TEST_CASE("a bad choice lists the choices") {
  expect_error(in_model(lines(R"(
<node id="a"/>
<spring id="k" n1="a" dof="uw" k="1e6"/>
)")),
               4, 23, {"attribute 'dof'", "one of: ux, uy, uz, rx, ry, rz", "got 'uw'"});
}

TEST_CASE("a bad DOF name in a DOF list") {
  expect_error(in_model(lines(R"(
<node id="a"/>
<fix node="a" dofs="ux uy uq"/>
)")),
               4, 15, {"attribute 'dofs'", "DOF names from ux, uy, uz, rx, ry, rz", "got 'uq'"});
}

TEST_CASE("a duplicate node id says where the node was first defined") {
  expect_error(in_model(lines(R"(
<node id="a"/>
<node id="b" x="1"/>
<node id="a" x="2"/>
)")),
               5, 2, {"duplicate node id 'a'", "first defined at test.xml:3:2"});
}

TEST_CASE("a duplicate element id says where the element was first defined") {
  expect_error(in_model(beam_parts + lines(R"(
<frame3d id="m" n1="a" n2="b" material="s" section="r"/>
<frame3d id="m" n1="b" n2="a" material="s" section="r"/>
)")),
               8, 2, {"duplicate element id 'm'", "first defined at test.xml:7:2"});
}

TEST_CASE("a duplicate material id says where the material was first defined") {
  expect_error(in_model(beam_parts + lines(R"(
<material id="s" E="7e10" nu="0.33" density="2700"/>
)")),
               7, 2, {"duplicate material id 's'", "first defined at test.xml:5:2"});
}

TEST_CASE("references to things that do not exist") {
  SECTION("a missing node") {
    expect_error(in_model(beam_parts + lines(R"(
<frame3d id="m" n1="a" n2="c" material="s" section="r"/>
)")),
                 7, 24, {"no node with id 'c'", "2 nodes are defined, from 'a' to 'b'"});
  }
  SECTION("a node used before it is defined") {
    expect_error(in_model(lines(R"(
<fix node="a" dofs="ux"/>
<node id="a"/>
)")),
                 3, 6, {"no node with id 'a'", "no nodes are defined yet", "defined before it is used"});
  }
  SECTION("a missing material") {
    expect_error(in_model(beam_parts + lines(R"(
<frame3d id="m" n1="a" n2="b" material="steel" section="r"/>
)")),
                 7, 31, {"no material with id 'steel'", "defined: s"});
  }
  SECTION("a missing section") {
    expect_error(in_model(beam_parts + lines(R"(
<frame3d id="m" n1="a" n2="b" material="s" section="x"/>
)")),
                 7, 44, {"no section with id 'x'", "defined: r"});
  }
}

TEST_CASE("a node reference by coordinates where there is no node") {
  SECTION("no node at the point") {
    expect_error(in_model(lines(R"(
<node id="a"/>
<nodal_load node="@5,0,0" fz="-1"/>
)")),
                 4, 13, {"no node at coordinates 5,0,0"});
  }
  SECTION("a malformed point") {
    expect_error(in_model(lines(R"(
<node id="a"/>
<nodal_load node="@5,0" fz="-1"/>
)")),
                 4, 13, {"node reference '@5,0'", "expected \"@x,y,z\""});
  }
  SECTION("two coincident nodes there: the reference names neither") {
    expect_error(in_model(lines(R"(
<node id="a" x="5"/> <node id="hinge" x="5"/>
<nodal_load node="@5,0,0" fz="-1"/>
)")),
                 4, 13, {"node reference '@5,0,0' is ambiguous", "nodes 'a' and 'hinge' both lie there"});
  }
}

TEST_CASE("an include of a file that does not exist") {
  expect_error(in_model(lines(R"(
<node id="a"/>
<include file="no-such-trestle-fragment.xml"/>
)")),
               4, 10, {"cannot include 'decks/no-such-trestle-fragment.xml'", "cannot open file"},
               "decks/test.xml");
}

TEST_CASE("an error inside an included file reports the included file and line") {
  TempDir dir;
  const std::string main = dir.write("main.xml", lines(R"(
<trestle version="1">
<model>
  <node id="a"/>
  <include file="part.xml"/>
</model>
</trestle>
)"));

  SECTION("an unknown attribute in the included file") {
    const std::string part = dir.write("part.xml", lines(R"(
<fragment version="1">
<node id="b" x="1"/>
<node id="c" x="2" colour="red"/>
</fragment>
)"));
    expect_file_error(main, part, 3, 20, {"unknown attribute 'colour' on <node>"});
  }
  SECTION("a duplicate id across the two files names both") {
    const std::string part = dir.write("part.xml", lines(R"(
<fragment version="1">
<node id="a" x="1"/>
</fragment>
)"));
    expect_file_error(main, part, 2, 2, {"duplicate node id 'a'", "first defined at " + main + ":3:4"});
  }
  SECTION("malformed XML in the included file") {
    const std::string part = dir.write("part.xml", lines(R"(
<fragment version="1">
<node id="b" x="1">
</fragment>
)"));
    expect_file_error(main, part, 3, 3, {"malformed XML"});
  }
  SECTION("an included file must have a <fragment> root") {
    const std::string part = dir.write("part.xml", lines(R"(
<trestle version="1">
</trestle>
)"));
    expect_file_error(main, part, 1, 2, {"the root element must be <fragment>, not <trestle>"});
  }
}

TEST_CASE("nested includes are relative to the including file") {
  TempDir dir;
  const std::string main = dir.write("main.xml", lines(R"(
<trestle version="1">
<model>
<include file="sub/outer.xml"/>
</model>
</trestle>
)"));
  dir.write("sub/outer.xml", lines(R"(
<fragment version="1">
<node id="a"/>
<include file="inner.xml"/>
</fragment>
)"));
  const std::string inner = dir.write("sub/inner.xml", lines(R"(
<fragment version="1">
<node id="b" x="1"/>
<fix node="b" dofs="ux uz" />
<nodal_load node="c" fz="-1"/>
</fragment>
)"));
  expect_file_error(main, inner, 4, 13, {"no node with id 'c'"});
}

TEST_CASE("an include cycle") {
  TempDir dir;
  const std::string main = dir.write("main.xml", lines(R"(
<trestle version="1">
<model>
<include file="a.xml"/>
</model>
</trestle>
)"));
  SECTION("a file that includes itself") {
    const std::string a = dir.write("a.xml", lines(R"(
<fragment version="1">
<include file="a.xml"/>
</fragment>
)"));
    expect_file_error(main, a, 2, 10, {"include cycle", "a.xml"});
  }
  SECTION("two files that include each other") {
    dir.write("a.xml", lines(R"(
<fragment version="1">
<include file="b.xml"/>
</fragment>
)"));
    const std::string b = dir.write("b.xml", lines(R"(
<fragment version="1">
<node id="n"/>
<include file="a.xml"/>
</fragment>
)"));
    expect_file_error(main, b, 3, 10, {"include cycle: main.xml -> a.xml -> b.xml -> a.xml"});
  }
}

TEST_CASE("a 2D model rejects what needs three dimensions") {
  SECTION("a frame3d element") {
    expect_error(in_model(lines(R"(
<node id="a"/>
<node id="b" x="1"/>
<material id="s" E="2e11" nu="0.3" density="7850"/>
<section id="r" A="0.01" Iy="1e-5"/>
<frame3d id="m" n1="a" n2="b" material="s" section="r"/>
)"), 2),
                 7, 2, {"frame3d needs a 3D model"});
  }
  SECTION("a load on uy") {
    expect_error(in_model(lines(R"(
<node id="a"/>
<nodal_load node="a" fy="10"/>
)"), 2),
                 4, 22, {"a load on DOF uy", "2D model does not have it"});
  }
  SECTION("fixing uy") {
    expect_error(in_model(lines(R"(
<node id="a"/>
<fix node="a" dofs="ux uy"/>
)"), 2),
                 4, 15, {"cannot fix DOF uy", "2D model does not have it"});
  }
  SECTION("a node off the x-z plane") {
    expect_error(in_model(lines(R"(
<node id="a"/>
<node id="b" y="1"/>
)"), 2),
                 4, 2, {"node 'b'", "y must be 0"});
  }
}

TEST_CASE("misused references") {
  const std::string model = lines(R"(
<trestle version="1">
<model dimension="2">
<node id="a"/>
</model>
<references>
)");  // the reference under test goes on line 6
  const std::string end = "</references>\n</trestle>\n";

  SECTION("a frequency with neither mode nor direction") {
    expect_error(model + R"(<frequency label="paper" value="3.1"/>)" + "\n" + end, 6, 2,
                 {"<frequency> needs either mode or direction"});
  }
  SECTION("a frequency with both mode and direction") {
    expect_error(model + R"(<frequency label="paper" mode="1" direction="z" value="3.1"/>)" + "\n" + end, 6, 2,
                 {"<frequency> needs either mode or direction"});
  }
  SECTION("a displacement at a missing node") {
    expect_error(model + R"(<displacement label="paper" node="b" dof="uz" value="-1e-3"/>)" + "\n" + end, 6, 29,
                 {"no node with id 'b'"});
  }
  SECTION("a displacement on a DOF the model does not have") {
    expect_error(model + R"(<displacement label="paper" node="a" dof="uy" value="-1e-3"/>)" + "\n" + end, 6, 38,
                 {"the model has no DOF uy"});
  }
}

TEST_CASE("deck structure errors") {
  SECTION("no <model>") {
    expect_error(lines(R"(
<trestle version="1">
<analysis/>
</trestle>
)"),
                 1, 2, {"<trestle> needs at least 1 <model>"});
  }
  SECTION("two <model> elements: the second is reported") {
    expect_error(lines(R"(
<trestle version="1">
<model/>
<model/>
</trestle>
)"),
                 3, 2, {"<trestle> allows at most 1 <model>"});
  }
}

// Locations that need care: text after whitespace, a repeated attribute, a directory.

TEST_CASE("text inside an element is reported where the text starts") {
  expect_error(in_model(lines(R"(
<node id="a"/>
node b
)")),
               4, 1, {"unexpected text inside <model>"});
}

TEST_CASE("an attribute given twice is reported at its second occurrence") {
  expect_error(in_model(lines(R"(
<node id="a" x="1" x="2"/>
)")),
               3, 20, {"attribute 'x' is given twice"});
}

TEST_CASE("an include of a directory says it is not a file") {
  TempDir dir;
  fs::create_directories(dir.path / "sub");
  const std::string main = dir.write("main.xml", lines(R"(
<trestle version="1">
<model>
<include file="sub"/>
</model>
</trestle>
)"));
  expect_file_error(main, main, 3, 10, {"cannot include", "not a regular file"});
}

// Absurd sizes are refused while reading, before anything is allocated, at the attribute that
// asks for them and with the estimate.
TEST_CASE("a run of 1e12 steps is refused at its duration, with the memory it would take") {
  expect_error(lines(R"(
<trestle version="1">
<model><node id="a"/></model>
<analysis><transient dt="1e-9" duration="1000"/></analysis>
</trestle>
)"),
               3, 32, {"duration/dt asks for 1e+12 steps", "at least 8 TB of history", "the limit is 1e+09 steps"});
  expect_error(lines(R"(
<trestle version="1">
<model><node id="a"/></model>
<analysis><transient dt="1e-300" duration="1e300"/></analysis>
</trestle>
)"),
               3, 34, {"duration/dt asks for inf steps"});
}

TEST_CASE("a grillage of 1e9 nodes is refused at n_div, with the memory it would take") {
  expect_error(lines(R"(
<trestle version="1">
<model>
<material id="s" E="2e11" nu="0.3" density="7850"/>
<grillage id="deck" length="30" width="10" n_lines="1000" n_div="999999" thickness="0.2" material="s"/>
</model>
</trestle>
)"),
               4, 59, {"grillage 'deck': n_lines x (n_div + 1) asks for 1e+09 nodes, 2e+09 elements and 6e+09 DOFs",
                       "at least 5.08 TB to build and analyse", "the limit is 5e+07 nodes"});
}

TEST_CASE("a beam_line of 2e9 nodes is refused at n_div, before a node is made") {
  // Two spans of 1e9 divisions: 2e9 + 1 nodes, 2e9 elements, 6e9 DOFs of a 2D line.
  expect_error(lines(R"(
<trestle version="1">
<model dimension="2">
<material id="s" E="2e11" nu="0.3" density="7850"/><section id="r" A="0.02" Iy="6.7e-5"/>
<beam_line id="b" spans="10 10" n_div="1000000000" material="s" section="r"/>
</model>
</trestle>
)"),
               4, 33, {"beam_line 'b': spans x n_div + 1 asks for 2e+09 nodes, 2e+09 elements and 6e+09 DOFs",
                       "the limit is 5e+07 nodes"});
}

TEST_CASE("histories that would not fit in memory are refused before the run") {
  trestle::InputLimits limits;
  limits.max_history_bytes = 1e6;
  const std::string text = lines(R"(
<trestle version="1">
<model><node id="a"/></model>
<analysis><transient dt="1e-3" n_steps="100000"/></analysis>
<recorders><node_history name="u" node="a" dofs="ux uy uz"/></recorders>
</trestle>
)");
  expect_error_from([&] { read_deck_text("test.xml", text, trestle::test::builtin(), limits); }, "test.xml", 3, 32,
                    {"the recorders would keep about 7.2 MB of history over 100000 steps", "every="});
  limits.max_history_bytes = 1e7;
  CHECK_NOTHROW(read_deck_text("test.xml", text, trestle::test::builtin(), limits));
}

TEST_CASE("with a file root, a deck reads no file outside it and loads no plugin") {
  TempDir dir;
  const std::string outside = dir.write("outside.xml", "<fragment version=\"1\"><node id=\"b\"/></fragment>\n");
  trestle::InputLimits limits;
  limits.file_root = (dir.path / "root").string();
  fs::create_directories(limits.file_root);
  const std::string include = lines(R"(
<trestle version="1">
<model><include file="../outside.xml"/></model>
</trestle>
)");
  const std::string name = (dir.path / "root" / "deck.xml").string();
  expect_error_from([&] { read_deck_text(name, include, trestle::test::builtin(), limits); }, name, 2, 17,
                    {"cannot include", "is outside", "the only directory this deck may read"});
  CHECK_NOTHROW(read_deck_text(name, include, trestle::test::builtin()));  // without a root it may
  const std::string plugin = lines(R"(
<trestle version="1">
<plugin file="plugin.so"/>
<model/>
</trestle>
)");
  expect_error_from([&] { read_deck_text(name, plugin, trestle::test::builtin(), limits); }, name, 2, 9,
                    {"this deck may not load plugins"});
}

// The recorder's tag and quantity= are enums read through one table each (io/deck.hpp): a
// word outside them is an error at the element or the attribute, listing the valid words.
TEST_CASE("a recorder of an unknown type or quantity is refused where it is written") {
  const auto recorder = [](const std::string& r) {
    return "<trestle version=\"1\">\n<model><node id=\"a\"/></model>\n"
           "<analysis><transient dt=\"1e-3\" n_steps=\"10\"/></analysis>\n<recorders>" + r + "</recorders>\n</trestle>\n";
  };
  expect_error(recorder("<node_history name=\"u\" node=\"a\" dofs=\"uz\" quantity=\"speed\"/>"), 4, 54,
               {"speed", "displacement", "velocity", "acceleration"});
  expect_error(recorder("<node_histroy name=\"u\" node=\"a\" dofs=\"uz\"/>"), 4, 13,
               {"unknown element <node_histroy> inside <recorders>", "node_history", "reaction_history", "element_forces"});
  expect_error(recorder("<reaction_history name=\"r\" node=\"a\" dofs=\"uz\" quantity=\"velocity\"/>"), 4, 58,
               {"unknown attribute 'quantity' on <reaction_history>"});
}

TEST_CASE("an integrator parameter out of its range is refused at the attribute") {
  const auto transient = [](const std::string& a) {
    return "<trestle version=\"1\">\n<model><node id=\"a\"/></model>\n<analysis><transient dt=\"1e-3\" n_steps=\"10\" " + a +
           "/></analysis>\n</trestle>\n";
  };
  expect_error(transient("integrator=\"hht\" alpha=\"-0.5\""), 3, 62, {"alpha", "-0.5"});
  expect_error(transient("integrator=\"newmark\" gamma=\"0.4\""), 3, 66, {"gamma", "0.4"});
  expect_error(transient("integrator=\"generalized_alpha\" rho_inf=\"1.5\""), 3, 76, {"rho_inf", "1.5"});
}
