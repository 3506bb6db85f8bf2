// The seed paper's conclusions (its sections 4 and 5) checked on Trestle's own results for the
// lab model, through the parameter studies in examples/seed-lab/studies/; and the study
// machinery itself: case decks, ranges, a failing case in its own row.
// Where Trestle does not reproduce a conclusion, the test states what Trestle finds and
// docs/validation/seed-lab.md explains why.
#include <catch2/catch.hpp>

#include <csignal>
#include <filesystem>
#include <fstream>

#include "apps/trestle/study_runner.hpp"
#include "core/interrupt.hpp"
#include "io/recorders.hpp"
#include "io/transient_setup.hpp"
#include "plugins/vbi/vbi_results.hpp"
#include "test_support_vbi.hpp"

using namespace trestle;
using Catch::Matchers::WithinRel;
namespace fs = std::filesystem;

namespace {

const Registries& registries() { return test::with_vbi(); }

struct Column {
  std::vector<double> displacement, acceleration, vehicle;  // peaks, in the study's case order
};

// Runs a study of examples/seed-lab/studies/ and returns its three result columns.
Column run(const std::string& name) {
  const StudySpec study = read_study(test::source_path("examples/seed-lab/studies/" + name + ".xml"));
  const fs::path dir = fs::temp_directory_path() / ("trestle_test_seed_lab_" + name);
  fs::remove_all(dir);
  const auto cases = write_case_decks(study, dir.string());
  const auto outcomes = app::run_study_cases(study, cases, 2, registries(), false);
  Column c;
  for (const auto& o : outcomes) {
    INFO(o.message);
    REQUIRE(o.ok);
    REQUIRE(o.results.size() == 3);
    c.displacement.push_back(o.results[0]);
    c.acceleration.push_back(o.results[1]);
    c.vehicle.push_back(o.results[2]);
  }
  return c;
}

double spread(const std::vector<double>& v) {
  const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
  return (*hi - *lo) / *lo;
}

}  // namespace

TEST_CASE("seed 4: the midspan deflection peak grows with speed") {
  const Column c = run("speed");  // 0.5, 1.0, 1.5 m/s
  CHECK(c.displacement[0] < c.displacement[1]);
  CHECK(c.displacement[1] < c.displacement[2]);
  // The paper's acceleration peaks grow with speed too; Trestle's are set by the wheels'
  // entry onto the plate and do not (seed-lab.md, Table 4).
}

TEST_CASE("seed 5.1: midspan deflection in proportion to vehicle mass, and heavier vehicles shake less") {
  const Column c = run("mass");  // 26.04 ... 64.44 kg
  const std::vector<double> mass{26.04, 35.64, 45.24, 54.84, 64.44};
  std::vector<double> per_kg;
  for (std::size_t i = 0; i < mass.size(); ++i) per_kg.push_back(c.displacement[i] / mass[i]);
  CHECK(spread(per_kg) < 0.03);  // the paper: "approximately in equal proportion"
  for (std::size_t i = 1; i < mass.size(); ++i) {
    CHECK(c.acceleration[i] > c.acceleration[i - 1]);  // Table 6
    CHECK(c.vehicle[i] < c.vehicle[i - 1]);            // Table 7
  }
}

TEST_CASE("seed 5.2: a 10 cm lane shift changes the responses a little, the middle lane least shaken") {
  const Column c = run("lane");  // left 0.1, middle 0, right -0.1
  CHECK(spread(c.displacement) < 0.05);
  CHECK(spread(c.acceleration) < 0.05);
  CHECK(spread(c.vehicle) < 0.05);
  CHECK(c.acceleration[1] < std::min(c.acceleration[0], c.acceleration[2]));
  CHECK(c.vehicle[1] < std::min(c.vehicle[0], c.vehicle[2]));
  // The paper's side lanes deflect the centre line more; in Trestle the three deflections are
  // within 0.1 % of each other (seed-lab.md, Table 8). The model is symmetric about its axis.
  CHECK_THAT(c.displacement[0], WithinRel(c.displacement[2], 1e-9));
  CHECK_THAT(c.displacement[0], WithinRel(c.displacement[1], 1e-3));
}

TEST_CASE("seed 5.3: support model 3 deflects least and shakes the vehicle least, model 2 equals model 1") {
  const Column c = run("support");  // models 1, 2, 3
  CHECK(c.displacement[2] < std::min(c.displacement[0], c.displacement[1]));
  CHECK_THAT(c.displacement[2], WithinRel(6.536e-3, 1e-3));  // the calibration (Table 10, measured)
  CHECK(c.vehicle[2] < std::min(c.vehicle[0], c.vehicle[1]));  // Table 11
  // A linear analysis: an axial restraint at the second pad changes no vertical response.
  CHECK_THAT(c.displacement[1], WithinRel(c.displacement[0], 1e-9));
  CHECK_THAT(c.acceleration[1], WithinRel(c.acceleration[0], 1e-9));
}

TEST_CASE("a study writes a deck per case, takes ranges, and reports a failing case in its row") {
  const fs::path dir = fs::temp_directory_path() / "trestle_test_study";
  fs::remove_all(dir);
  fs::create_directories(dir);
  // dt from 0.002 down to -0.002: the last case's deck is invalid and must fail on its own.
  const fs::path file = dir / "dt.xml";
  std::ofstream(file) << "<study version=\"1\" name=\"dt\" deck=\"" << test::source_path("examples/seed-lab/lab-crossing.xml")
                      << "\">\n  <parameter name=\"dt\" unit=\"s\" element=\"//transient\" attribute=\"dt\" from=\"-0.002\""
                         " to=\"0.002\" step=\"0.002\"/>\n"
                         "  <result name=\"d\" unit=\"m\" history=\"midspan\"/>\n</study>\n";
  const StudySpec study = read_study(file.string());
  REQUIRE(study.parameters[0].values == std::vector<std::string>{"-0.002", "0", "0.002"});
  const auto cases = write_case_decks(study, (dir / "dt").string());
  REQUIRE(cases.size() == 3);
  for (const auto& c : cases) CHECK(fs::exists(c.deck_path));
  const auto outcomes = app::run_study_cases(study, cases, 2, registries(), false);
  CHECK_FALSE(outcomes[0].ok);
  CHECK_FALSE(outcomes[1].ok);
  CHECK(outcomes[0].message.find("case_001.xml") != std::string::npos);  // the case's own deck, with its line
  REQUIRE(outcomes[2].ok);
  CHECK(outcomes[2].results[0] > 8e-3);
  app::write_study_tables(study, cases, outcomes, dir.string());
  std::ifstream csv(dir / "dt.csv");
  std::string header, row1;
  std::getline(csv, header);
  std::getline(csv, row1);
  CHECK(header == "case,dt,status,d");
  CHECK(row1.find("failed: ") != std::string::npos);
}

TEST_CASE("a study's errors name the study file, line and column") {
  const fs::path dir = fs::temp_directory_path() / "trestle_test_study_errors";
  fs::create_directories(dir);
  const fs::path file = dir / "bad.xml";
  std::ofstream(file) << "<study version=\"1\" name=\"bad\" deck=\"" << test::source_path("examples/seed-lab/lab-crossing.xml")
                      << "\">\n  <parameter name=\"v\" element=\"//vehicle[@id='nobody']\" attribute=\"speed\" values=\"1\"/>\n"
                         "  <result name=\"d\" history=\"midspan\"/>\n</study>\n";
  try {
    read_study(file.string());
    FAIL("no error");
  } catch (const InputError& e) {
    const std::string what = e.what();
    CHECK(what.find("bad.xml:2:") != std::string::npos);
    CHECK(what.find("matches nothing") != std::string::npos);
  }
}

TEST_CASE("an interrupted study reports its cases as interrupted, not with partial peaks") {
  const StudySpec study = read_study(test::source_path("examples/seed-lab/studies/lane.xml"));
  const fs::path dir = fs::temp_directory_path() / "trestle_test_study_interrupted";
  fs::remove_all(dir);
  const auto cases = write_case_decks(study, dir.string());
  request_interrupt(SIGINT);
  const auto outcomes = app::run_study_cases(study, cases, 2, registries(), false);
  clear_interrupt();
  for (const auto& o : outcomes) {
    CHECK_FALSE(o.ok);
    CHECK(o.message.find("interrupted") != std::string::npos);
  }
}

TEST_CASE("a study tabulates a DAF (peak=\"daf\"), as a run of the case's deck computes it") {
  const fs::path dir = fs::temp_directory_path() / "trestle_test_study_daf";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path file = dir / "daf.xml";
  std::ofstream(file) << "<study version=\"1\" name=\"daf\" deck=\"" << test::source_path("examples/seed-lab/lab-crossing.xml")
                      << "\">\n  <parameter name=\"speed\" unit=\"m/s\" element=\"//vehicle[@id='car']\" attribute=\"speed\""
                         " values=\"1.0 1.5\"/>\n"
                         "  <result name=\"daf\" history=\"midspan\" peak=\"daf\"/>\n"
                         "  <result name=\"no_daf\" history=\"midspan_acc\" peak=\"daf\"/>\n</study>\n";
  const StudySpec study = read_study(file.string());
  const auto cases = write_case_decks(study, (dir / "daf").string());
  const auto outcomes = app::run_study_cases(study, cases, 2, registries(), false);
  // An acceleration has no static counterpart: the case fails, saying so.
  CHECK_FALSE(outcomes[0].ok);
  CHECK(outcomes[0].message.find("static counterpart") != std::string::npos);
  // Without it, each case's DAF is dynamic peak / static crawl peak of a run of its deck.
  std::ofstream(file) << "<study version=\"1\" name=\"daf\" deck=\"" << test::source_path("examples/seed-lab/lab-crossing.xml")
                      << "\">\n  <parameter name=\"speed\" unit=\"m/s\" element=\"//vehicle[@id='car']\" attribute=\"speed\""
                         " values=\"1.0 1.5\"/>\n"
                         "  <result name=\"daf\" history=\"midspan\" peak=\"daf\"/>\n</study>\n";
  const StudySpec good = read_study(file.string());
  const auto good_cases = write_case_decks(good, (dir / "daf").string());
  const auto results = app::run_study_cases(good, good_cases, 2, registries(), false);
  for (std::size_t k = 0; k < good_cases.size(); ++k) {
    REQUIRE(results[k].ok);
    const Deck d = read_deck(good_cases[k].deck_path, registries());
    const DofMap map(*d.model);
    const auto& problem = *d.model->find_extension<vbi::VbiProblem>();
    const RayleighDamping rayleigh = resolve_rayleigh(d, map);
    const TransientSettings s = transient_settings(d, map, rayleigh);
    auto recs = make_recorders(d, map, rayleigh);
    std::vector<StepObserver*> obs{recs[0].get()};
    vbi::CoupledRun(*d.model, map, problem, s).run(obs, {});
    const auto statics = vbi::crawl_static_peaks(*d.model, map, problem, s, {map.equation(d.recorders[0].node, Dof::uz)});
    CHECK_THAT(results[k].results[0], WithinRel(recs[0]->peaks()[0].min / statics[0], 1e-12));
    CHECK(results[k].results[0] > 1.0);
  }
}
