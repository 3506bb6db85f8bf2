// What a deck may make the reader do: how many includes it may expand, which files it may
// read under a file root (--root), and how large a model it may ask for. Each bound is hit
// before the work it guards is done, so each refusal is also timed.
#include <catch2/catch.hpp>

#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <initializer_list>
#include <string>
#include <vector>

#include "io/study.hpp"
#include "test_support_vbi.hpp"

namespace {

namespace fs = std::filesystem;
using Catch::Matchers::Contains;
using trestle::InputError;
using trestle::InputLimits;

// A fresh directory, removed at the end of the test; canonical, so that paths compare.
struct TempDir {
  fs::path path;
  TempDir() {
    // The process id and a counter, as in test_deck_errors.cpp: ctest runs the cases in parallel
    // processes, which can read the same clock tick. A name left by a killed run is skipped.
    static int counter = 0;
    do
      path = fs::temp_directory_path() / ("trestle-input-bounds-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
    while (!fs::create_directory(path));
    path = fs::canonical(path);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  std::string write(const std::string& relative, const std::string& text) const {
    const fs::path p = path / relative;
    fs::create_directories(p.parent_path());
    std::ofstream(p) << text;
    return p.string();
  }
};

// Runs `read`, which must throw InputError at file:line:column with all of `words` in its
// one-line message; returns the message.
std::string expect_error_from(const std::function<void()>& read, const std::string& file, int line, int column,
                              std::initializer_list<std::string> words) {
  try {
    read();
  } catch (const InputError& e) {
    INFO("error: " << e.what());
    CHECK(e.where().file == file);
    CHECK(e.where().line == line);
    CHECK(e.where().column == column);
    CHECK_THAT(e.what(), Catch::Matchers::StartsWith(e.where().str() + ": "));
    CHECK(std::string(e.what()).find('\n') == std::string::npos);
    for (const auto& w : words) CHECK_THAT(e.what(), Contains(w));
    return e.what();
  }
  FAIL("read without an InputError; expected one at " << file << ":" << line << ":" << column);
  return {};
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

const std::string empty_fragment = "<fragment version=\"1\"/>\n";

const trestle::Registries& registries() { return trestle::test::with_vbi(); }

// The estimate written out independently of ModelSize, from the figures measured.
double estimate_bytes(double nodes, double elements, double dofs) { return 300 * nodes + 680 * elements + 570 * dofs; }

}  // namespace

TEST_CASE("10^5 includes of one empty file stop at the 1001st, at once") {
  TempDir dir;
  dir.write("empty.xml", empty_fragment);
  std::string text = "<trestle version=\"1\">\n<model>\n";
  for (int k = 0; k < 100000; ++k) text += "<include file=\"empty.xml\"/>\n";
  text += "</model>\n</trestle>\n";
  const std::string deck = dir.write("deck.xml", text);
  const auto start = std::chrono::steady_clock::now();
  // Includes 1 to 1000 are on lines 3 to 1002; the 1001st is on line 1003 (column 2: the tag name).
  expect_error_from([&] { trestle::read_deck(deck, registries()); }, deck, 1003, 2,
                    {"more than 1000 includes expanded in one deck"});
  const double t = seconds_since(start);
  INFO("refused after " << t << " s");
  CHECK(t < 1.0);  // before the bound, 10^5 includes took over 60 s (issue 18)
  // 1000 are allowed: the bound is exactly where it says.
  std::string thousand = "<trestle version=\"1\">\n<model>\n";
  for (int k = 0; k < 1000; ++k) thousand += "<include file=\"empty.xml\"/>\n";
  thousand += "<node id=\"a\"/>\n</model>\n</trestle>\n";
  CHECK(trestle::read_deck(dir.write("thousand.xml", thousand), registries()).model->n_nodes() == 1);
}

TEST_CASE("an include bomb (eight files, ten includes a level) stops at the 1001st include, at once") {
  TempDir dir;
  // level k includes level k + 1 ten times; level 7 is empty: 10^7 expansions unbounded.
  for (int k = 1; k <= 6; ++k) {
    std::string text = "<fragment version=\"1\">\n";
    for (int i = 0; i < 10; ++i) text += "<include file=\"level" + std::to_string(k + 1) + ".xml\"/>\n";
    dir.write("level" + std::to_string(k) + ".xml", text + "</fragment>\n");
  }
  dir.write("level7.xml", empty_fragment);
  std::string text = "<trestle version=\"1\">\n<model>\n";
  for (int i = 0; i < 10; ++i) text += "<include file=\"level1.xml\"/>\n";
  const std::string deck = dir.write("deck.xml", text + "</model>\n</trestle>\n");
  for (int k = 1; k <= 7; ++k) CHECK(fs::file_size(dir.path / ("level" + std::to_string(k) + ".xml")) < 1024);
  // Depth first: deck -> level1 -> ... -> level7 is 7 includes, and each further include of
  // level6 brings one level7 (2 includes), ... Counting by hand is what the reader does; the
  // test checks that the error is at an <include> of a level file, line 2 to 11, column 2 (the tag name).
  const auto start = std::chrono::steady_clock::now();
  try {
    trestle::read_deck(deck, registries());
    FAIL("the bomb was read");
  } catch (const InputError& e) {
    INFO(e.what());
    CHECK_THAT(e.what(), Contains("more than 1000 includes expanded in one deck"));
    CHECK_THAT(e.where().file, Contains(dir.path.string() + "/level"));
    CHECK(e.where().line >= 2);
    CHECK(e.where().line <= 11);
    CHECK(e.where().column == 2);
  }
  const double t = seconds_since(start);
  INFO("refused after " << t << " s");
  CHECK(t < 1.0);  // unbounded it grew at 40 MB/s, to 1.6 GB at 40 s (issue 18)
}

TEST_CASE("included text is bounded in bytes, checked before the file is read") {
  TempDir dir;
  const std::string part = dir.write("part.xml", "<fragment version=\"1\">\n<!-- " + std::string(1000, 'x') + " -->\n</fragment>\n");
  const double size = static_cast<double>(fs::file_size(part));
  InputLimits limits;
  limits.max_included_bytes = 2.5 * size;  // two fit, the third does not
  const std::string text = "<trestle version=\"1\">\n<model>\n<include file=\"part.xml\"/>\n<include file=\"part.xml\"/>\n"
                           "<include file=\"part.xml\"/>\n</model>\n</trestle>\n";
  const std::string deck = dir.write("deck.xml", text);
  expect_error_from([&] { trestle::read_deck(deck, registries(), limits); }, deck, 5, 2,
                    {"the includes would add 3.", "kB of text to the deck, more than the limit of 2."});
}

TEST_CASE("with a file root, files outside it are refused before they are opened") {
  TempDir dir;
  const fs::path root = dir.path / "root";
  dir.write("outside.xml", "<fragment version=\"1\"><node id=\"b\"/></fragment>\n");
  dir.write("root/inside.xml", "<fragment version=\"1\"><node id=\"b\"/></fragment>\n");
  dir.write("root/sub/empty.xml", empty_fragment);
  fs::create_symlink(dir.path / "outside.xml", root / "link-out.xml");
  fs::create_symlink(root / "inside.xml", root / "link-in.xml");
  InputLimits confined;
  confined.file_root = root.string();
  const std::string deck = (root / "deck.xml").string();
  auto read = [&](const std::string& file, const InputLimits& limits) {
    const std::string text = "<trestle version=\"1\">\n<model><include file=\"" + file + "\"/></model>\n</trestle>\n";
    return trestle::read_deck_text(deck, text, registries(), limits);
  };
  // The error names the path as written, at its file attribute (line 2, column 17), and was
  // raised before the file was parsed (no "malformed XML", no "root element").
  for (const std::string& file : std::vector<std::string>{"/etc/passwd", "../../../../etc/hostname", "../outside.xml", "link-out.xml",
                                 (dir.path / "outside.xml").string(), "sub/../../outside.xml"}) {
    INFO("include of " << file);
    const std::string message = expect_error_from([&] { read(file, confined); }, deck, 2, 17,
                                                  {"cannot include: '" + file + "' is outside " + root.string()});
    CHECK_THAT(message, !Contains("malformed") && !Contains("root element"));
  }
  // Inside the root, by any path, it reads; without a root, outside files read too.
  for (const std::string& file : std::vector<std::string>{"inside.xml", "sub/../inside.xml", "link-in.xml", (root / "inside.xml").string()}) {
    INFO("include of " << file);
    CHECK(read(file, confined).model->n_nodes() == 1);
  }
  CHECK(read("../outside.xml", InputLimits{}).model->n_nodes() == 1);
}

TEST_CASE("with a file root, vehicle files and road profiles must lie under it") {
  TempDir dir;
  const fs::path root = dir.path / "root";
  fs::create_directories(root);
  const std::string vehicles = trestle::test::source_path("examples/vehicles");
  InputLimits confined;
  confined.file_root = root.string();
  const std::string deck = (root / "deck.xml").string();
  // A vehicle file from the examples is outside the root.
  const std::string with_vehicle = "<trestle version=\"1\">\n<model>\n<include file=\"" + vehicles +
                                   "/two-axle-truck.xml\"/>\n</model>\n</trestle>\n";
  expect_error_from([&] { trestle::read_deck_text(deck, with_vehicle, registries(), confined); }, deck, 3, 10,
                    {"cannot include", "is outside " + root.string()});
  InputLimits examples;
  examples.file_root = trestle::test::source_path("examples");
  CHECK_NOTHROW(trestle::read_deck_text(trestle::test::source_path("examples/seed-lab/x.xml"), with_vehicle, registries(), examples));
  // A road profile outside it.
  dir.write("bump.csv", "x_m,r_m\n0,0\n1,0.01\n");
  const std::string with_road = "<trestle version=\"1\">\n<model>\n<road id=\"r\" type=\"csv\" file=\"../bump.csv\"/>\n</model>\n</trestle>\n";
  expect_error_from([&] { trestle::read_deck_text(deck, with_road, registries(), confined); }, deck, 3, 25,
                    {"'../bump.csv' is outside " + root.string()});
  CHECK_NOTHROW(trestle::read_deck_text(deck, with_road, registries()));
}

TEST_CASE("with a file root, a study's deck and the files it includes must lie under it") {
  TempDir dir;
  const fs::path root = dir.path / "root";
  dir.write("outside.xml", "<trestle version=\"1\"><model><node id=\"a\" x=\"0\"/></model></trestle>\n");
  dir.write("part.xml", "<fragment version=\"1\"><node id=\"a\" x=\"0\"/></fragment>\n");
  dir.write("root/inside.xml", "<trestle version=\"1\"><model><include file=\"../part.xml\"/></model></trestle>\n");
  InputLimits confined;
  confined.file_root = root.string();
  auto study = [&](const std::string& deck) {
    return dir.write("root/study.xml", "<study version=\"1\" name=\"s\" deck=\"" + deck +
                                           "\">\n<parameter name=\"x\" element=\"//node\" attribute=\"x\" values=\"1 2\"/>\n"
                                           "<result name=\"u\" history=\"u\"/>\n</study>\n");
  };
  for (const std::string deck : {"/etc/passwd", "../../../../etc/hostname", "../outside.xml"}) {
    const std::string file = study(deck);
    expect_error_from([&] { trestle::read_study(file, confined); }, file, 1, 29,
                      {"'" + deck + "' is outside " + root.string()});
  }
  const std::string file = study("inside.xml");
  expect_error_from([&] { trestle::read_study(file, confined); }, (root / "inside.xml").string(), 1, 38,
                    {"'../part.xml' is outside " + root.string()});
  CHECK(trestle::read_study(file).deck == (root / "inside.xml").string());  // without a root it reads
}

TEST_CASE("a study's includes are bounded like a deck's") {
  TempDir dir;
  dir.write("empty.xml", empty_fragment);
  std::string text = "<trestle version=\"1\">\n<model>\n<node id=\"a\"/>\n";
  for (int k = 0; k < 2000; ++k) text += "<include file=\"empty.xml\"/>\n";
  const std::string deck = dir.write("deck.xml", text + "</model>\n</trestle>\n");
  const std::string file = dir.write("study.xml", "<study version=\"1\" name=\"s\" deck=\"deck.xml\">\n"
                                                  "<parameter name=\"x\" element=\"//node\" attribute=\"x\" values=\"1 2\"/>\n"
                                                  "<result name=\"u\" history=\"u\"/>\n</study>\n");
  expect_error_from([&] { trestle::read_study(file); }, deck, 1004, 2, {"more than 1000 includes expanded in one deck"});
}

// The estimate is ModelSize's: 300 B a node, 680 B an element, 570 B a DOF, measured with
// `trestle check` and `trestle static` on plate grillages of 1.1e5 and 1.1e6 nodes (peak RSS;
// docs/robustness.md shows the figures). The counts here follow from the grillage's layout.
TEST_CASE("a grillage of 2.5e7 nodes is refused at once, with the memory it would need") {
  // 50 lines x 500,000 stations: 2.5e7 nodes, 50 x 499,999 + 49 x 500,000 members, 1.5e8 DOFs.
  const double nodes = 2.5e7, elements = 50 * 499999.0 + 49 * 500000.0, dofs = 6 * nodes;
  const double bytes = estimate_bytes(nodes, elements, dofs);  // 1.27e11
  const std::string text =
      "<trestle version=\"1\">\n<model>\n<material id=\"s\" E=\"2e11\" nu=\"0.3\" density=\"7850\"/>\n"
      "<grillage id=\"deck\" length=\"500\" width=\"20\" n_lines=\"50\" n_div=\"499999\" thickness=\"0.2\" material=\"s\"/>\n"
      "</model>\n</trestle>\n";
  if (trestle::physical_memory_bytes() >= bytes) {
    WARN("this machine has " << trestle::physical_memory_bytes() << " bytes, more than the estimate: the default is not tested");
  } else {
    const auto start = std::chrono::steady_clock::now();
    const std::string message = expect_error_from([&] { trestle::read_deck_text("big.xml", text, registries()); }, "big.xml", 4,
                                                  58, {"grillage 'deck': n_lines x (n_div + 1) asks for 2.5e+07 nodes, 4.95e+07 "
                                                       "elements and 1.5e+08 DOFs: at least 127 GB to build and analyse",
                                                       "this machine has"});
    CHECK_THAT(message, Contains(trestle::describe_bytes(trestle::physical_memory_bytes())));
    CHECK(seconds_since(start) < 0.1);  // nothing was generated (before, 3.5 min and 7.3 GB in reading)
  }
  // The same bound given explicitly: refused above it, read below it (a small grillage).
  InputLimits limits;
  limits.max_model_bytes = 24.0 * (1 << 30);
  expect_error_from([&] { trestle::read_deck_text("big.xml", text, registries(), limits); }, "big.xml", 4, 58,
                    {"at least 127 GB", "more than the 25.8 GB allowed"});
  std::string small = text;
  small.replace(small.find("499999"), 6, "9");  // 50 x 10 nodes, 50 x 9 + 49 x 10 members, 3000 DOFs
  limits.max_model_bytes = estimate_bytes(500, 940, 3000);
  CHECK(trestle::read_deck_text("small.xml", small, registries(), limits).model->n_nodes() == 500);
  limits.max_model_bytes = estimate_bytes(500, 940, 3000) - 1;
  expect_error_from([&] { trestle::read_deck_text("small.xml", small, registries(), limits); }, "small.xml", 4, 58,
                    {"asks for 500 nodes, 940 elements and 3e+03 DOFs"});
}

TEST_CASE("a model written node by node is refused at <model> when its analysis cannot fit") {
  std::string nodes;
  for (int k = 0; k < 100; ++k) nodes += "<node id=\"n" + std::to_string(k) + "\" x=\"" + std::to_string(k) + "\"/>\n";
  const std::string text = "<trestle version=\"1\">\n<model dimension=\"2\">\n" + nodes + "</model>\n</trestle>\n";
  InputLimits limits;
  limits.max_model_bytes = estimate_bytes(100, 0, 300);  // 100 2D nodes: 300 DOFs
  CHECK(trestle::read_deck_text("nodes.xml", text, registries(), limits).model->n_nodes() == 100);
  limits.max_model_bytes -= 1;
  expect_error_from([&] { trestle::read_deck_text("nodes.xml", text, registries(), limits); }, "nodes.xml", 2, 2,
                    {"the model asks for 100 nodes, 0 elements and 300 DOFs: at least 201 kB"});
}

// Found by fuzz_end_to_end: mode1="9223372036854775807" became the int -1, and the Rayleigh
// damping read omega_squared[-2]. Every mode number (and every count kept in an int) is now
// bounded by its schema, so it is refused at the attribute as written.
TEST_CASE("mode numbers and step counts beyond an int are refused at their attribute") {
  auto analysis = [](const std::string& children) {
    return "<trestle version=\"1\">\n<model><node id=\"a\"/></model>\n<analysis>\n" + children + "\n</analysis>\n</trestle>\n";
  };
  expect_error_from([&] { trestle::read_deck_text("r.xml", analysis("<rayleigh zeta=\"0.03\" mode1=\"9223372036854775807\" mode2=\"4\"/>"), registries()); },
                    "r.xml", 4, 23, {"mode1", "10000"});
  expect_error_from([&] { trestle::read_deck_text("r.xml", analysis("<modal_damping mode=\"4294967297\" zeta=\"0.02\"/>"), registries()); },
                    "r.xml", 4, 16, {"mode", "10000"});
  const std::string recorder = "<trestle version=\"1\">\n<model><node id=\"a\"/></model>\n<recorders>\n"
                               "<node_history name=\"u\" node=\"a\" dofs=\"ux\" every=\"4294967297\"/>\n</recorders>\n</trestle>\n";
  expect_error_from([&] { trestle::read_deck_text("r.xml", recorder, registries()); }, "r.xml", 4, 43, {"every"});
}
