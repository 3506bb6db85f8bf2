// Failure modes that must not lose or corrupt anything: result files that appear only when
// complete, numerical failures named by step, time and quantity, and runs stopped by a signal.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <thread>

#include "core/interrupt.hpp"
#include "core/stop_token.hpp"
#include "io/atomic_file.hpp"
#include "io/csv_writer.hpp"
#include "io/recorders.hpp"
#include "io/transient_setup.hpp"
#include "solvers/modal_solver.hpp"
#include "solvers/static_solver.hpp"
#include "test_support.hpp"

using namespace trestle;
using Catch::Matchers::Contains;
namespace fs = std::filesystem;

namespace {

// A directory of its own under the system temporary directory, removed afterwards.
struct ScratchDir {
  fs::path path = fs::temp_directory_path() / ("trestle-robustness-" + std::to_string(::getpid()));
  ScratchDir() { fs::create_directories(path); }
  ~ScratchDir() { fs::remove_all(path); }
  std::size_t n_files() const { return static_cast<std::size_t>(std::distance(fs::directory_iterator(path), {})); }
};

// A point mass on node a's uz (2D), optionally on a spring, under a constant force.
std::string mass_deck(const std::string& mass, const std::string& force, const std::string& spring,
                      const std::string& transient) {
  return "<trestle version=\"1\">\n<model dimension=\"2\">\n<node id=\"a\"/>\n<fix node=\"a\" dofs=\"ux ry\"/>\n" + spring +
         "<point_mass id=\"m\" node=\"a\" mass=\"" + mass + "\"/>\n<nodal_load node=\"a\" fz=\"" + force +
         "\"/>\n</model>\n<analysis>" + transient + "</analysis>\n"
         "<recorders><node_history name=\"u\" node=\"a\" dofs=\"uz\"/></recorders>\n</trestle>\n";
}

const std::string spring = "<spring id=\"k\" n1=\"a\" dof=\"uz\" k=\"1600\"/>\n";

TransientStats run(const Deck& d, std::vector<StepObserver*> more = {}, StopToken stop = {}) {
  const DofMap map(*d.model);
  auto recorders = make_recorders(d, map, {});
  for (auto& r : recorders) more.push_back(r.get());
  return run_transient(*d.model, map, transient_settings(d, map, {}), more, stop);
}

}  // namespace

TEST_CASE("a CSV writer that throws midway leaves no file under the final name, nor a temporary one") {
  ScratchDir dir;
  const std::string path = (dir.path / "history.csv").string();
  try {
    CsvWriter w(path, {"time_s", "uz_m"});
    w.cell(0.0).cell(1.0);
    w.end_row();
    throw std::runtime_error("the run failed while writing");
  } catch (const std::runtime_error&) {
  }
  CHECK_FALSE(fs::exists(path));
  CHECK(dir.n_files() == 0);

  CsvWriter w(path, {"time_s", "uz_m"});
  w.cell(0.0).cell(1.0);
  w.end_row();
  CHECK_FALSE(fs::exists(path));  // not before it is complete
  CHECK(w.close() == path);
  std::ifstream in(path);
  std::string header, row;
  std::getline(in, header);
  std::getline(in, row);
  CHECK(header == "time_s,uz_m");
  CHECK(row == "0,1");
  CHECK(dir.n_files() == 1);
}

TEST_CASE("an atomic file replaces the old one only when committed") {
  ScratchDir dir;
  const std::string path = (dir.path / "summary.md").string();
  {
    AtomicFile f(path);
    f.stream() << "old\n";
    f.commit();
  }
  {
    AtomicFile f(path);
    f.stream() << "new, but abandoned\n";
  }
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  CHECK(line == "old");
  CHECK(dir.n_files() == 1);
}

TEST_CASE("a response that becomes infinite names the step, the time and the DOF") {
  // 1e308 N on 1e-10 kg: the acceleration overflows in the first step (infinite, then NaN).
  const Deck d = test::deck(mass_deck("1e-10", "1e308", spring, "<transient dt=\"0.001\" n_steps=\"10\"/>"));
  CHECK_THROWS_WITH(run(d), Contains("structure displacement at node 'a' DOF uz became ") && Contains(" at step 1, t = 0.001 s"));
}

TEST_CASE("the modal method names the mode whose coordinate became infinite") {
  const Deck d = test::deck(mass_deck("1e-10", "1.7e308", spring, "<transient dt=\"0.001\" n_steps=\"10\" method=\"modal\" n_modes=\"1\"/>"));
  CHECK_THROWS_WITH(run(d), Contains("modal displacement at the coordinate of mode 1 (") && Contains(" Hz) became ") && Contains("at step 1, t = 0.001 s"));
}

TEST_CASE("a mechanism driven by a load diverges, and the run says so at the step it passes the bound") {
  // No spring: u = F t^2 / (2 m) = 5e5 t^2 passes 1e6 (1e6 x the 1 m minimum size) at t = 1.41 s.
  const Deck d = test::deck(mass_deck("1", "1e6", "", "<transient dt=\"0.01\" duration=\"3\"/>"));
  CHECK_THROWS_WITH(run(d), Contains("structure displacement at node 'a' DOF uz grew to 1.01e+06") &&
                                Contains("beyond the divergence bound 1e+06") && Contains("at step 142, t = 1.42 s") &&
                                Contains("the response diverges"));
}

TEST_CASE("an interrupt stops a transient run at the end of the step it arrives in") {
  const Deck d = test::deck(mass_deck("4", "1", spring, "<transient dt=\"0.001\" n_steps=\"1000\"/>"));
  struct Interrupter final : StepObserver {
    void observe(const ResponseView& r) override {
      if (r.step == 25) request_interrupt(SIGINT);
    }
  } interrupter;
  const TransientStats stats = run(d, {&interrupter}, interrupt_token());
  clear_interrupt();
  CHECK(stats.interrupted_by == SIGINT);
  CHECK(stats.steps == 25);
  CHECK(stats.t_end == Approx(0.025));
  CHECK(interrupted_exit_code(SIGINT) == 130);
  CHECK(interrupted_exit_code(SIGTERM) == 143);
  // The solvers read only their token: without one, the recorded signal does not stop a run.
  request_interrupt(SIGINT);
  const TransientStats untouched = run(d);
  clear_interrupt();
  CHECK(untouched.interrupted_by == 0);
  CHECK(untouched.steps == 1000);
}

TEST_CASE("a stop token requested from another thread stops a transient run at a step boundary, its results whole") {
  const Deck d = test::deck(mass_deck("4", "1", spring, "<transient dt=\"0.001\" n_steps=\"100\"/>"));
  const DofMap map(*d.model);
  const TransientSettings s = transient_settings(d, map, {});
  // While step 25 is observed, a second thread asks to stop (and is joined, so the request is
  // there before the loop reads its token at the end of that step).
  StopSource source;
  struct OtherThread final : StepObserver {
    StopSource* source = nullptr;
    void observe(const ResponseView& r) override {
      if (r.step == 25) std::thread([this] { source->request_stop(SIGTERM); }).join();
    }
  } other;
  other.source = &source;
  auto cut = make_recorders(d, map, {});
  auto whole = make_recorders(d, map, {});
  REQUIRE(!cut.empty());
  std::vector<StepObserver*> cut_obs{cut[0].get(), &other};
  const TransientStats stopped = run_transient(*d.model, map, s, cut_obs, source.token());
  std::vector<StepObserver*> whole_obs{whole[0].get()};
  const TransientStats full = run_transient(*d.model, map, s, whole_obs);
  CHECK(stopped.interrupted_by == SIGTERM);
  CHECK(stopped.steps == 25);
  CHECK(stopped.t_end == Approx(0.025));
  CHECK(full.steps == 100);
  // Whole steps: the initial state and steps 1 to 25, each row as the uninterrupted run has it.
  REQUIRE(cut[0]->rows().size() == 26);
  for (std::size_t k = 0; k < 26; ++k) CHECK(std::ranges::equal(cut[0]->rows()[k], whole[0]->rows()[k]));
}

TEST_CASE("inside an interruptible section a signal is recorded for the time loop to honour") {
  // Outside a section the handler ends the process (tests/check_interrupt_reading.sh runs that).
  install_interrupt_handlers();
  CHECK_FALSE(interrupt_is_polled());
  {
    const InterruptibleSection outer;
    {
      const InterruptibleSection inner;  // sections nest, e.g. one per study thread
      CHECK(interrupt_is_polled());
    }
    CHECK(interrupt_is_polled());
    std::raise(SIGTERM);
    CHECK(interrupt_signal() == SIGTERM);
  }
  CHECK_FALSE(interrupt_is_polled());
  clear_interrupt();
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
}

TEST_CASE("a load on a DOF that nothing holds is a singular effective matrix, named by node and DOF") {
  // ry of node a has no mass, damping or stiffness, and the moment my loads it.
  std::string text = mass_deck("4", "0", spring, "<transient dt=\"0.001\" n_steps=\"10\"/>");
  const std::string fix = "<fix node=\"a\" dofs=\"ux ry\"/>";
  text.replace(text.find(fix), fix.size(), "<fix node=\"a\" dofs=\"ux\"/><nodal_load node=\"a\" my=\"1\"/>");
  CHECK_THROWS_AS(run(test::deck(text)), ModelError);
  CHECK_THROWS_WITH(run(test::deck(text)), Contains("effective matrix of the time step") &&
                                               Contains("is singular at node 'a' DOF ry") && Contains("fix it or connect it"));
}

namespace {

// The README's cantilever: 2 m of steel, 1 kN down at its tip.
std::string cantilever(const std::string& E, const std::string& A, const std::string& Iy, const std::string& fz,
                       const std::string& density = "7850") {
  return test::in_model("<material id=\"steel\" E=\"" + E + "\" nu=\"0.3\" density=\"" + density +
                            "\"/>\n<section id=\"s\" A=\"" + A + "\" Iy=\"" + Iy +
                            "\"/>\n<node id=\"a\"/> <node id=\"b\" x=\"2\"/>\n"
                            "<beam2d id=\"ab\" n1=\"a\" n2=\"b\" material=\"steel\" section=\"s\"/>\n"
                            "<fix node=\"a\" dofs=\"ux uz ry\"/>\n<nodal_load node=\"b\" fz=\"" + fz + "\"/>\n",
                        2);
}

StaticResult static_of(const std::string& text) {
  const Deck d = test::deck(text);
  const DofMap map(*d.model);
  return solve_static(*d.model, map);
}

ModalResult modes_of(const std::string& text) {
  const Deck d = test::deck(text);
  const DofMap map(*d.model);
  ModalOptions o;
  o.n_modes = 3;
  return solve_modal(*d.model, map, o);
}

}  // namespace

TEST_CASE("a static solution that is not finite, or beyond any structure's deflection, is a solver error") {
  // The sound cantilever: P L^3 / (3 E I) at the tip, so the guard leaves real answers alone.
  const StaticResult ok = static_of(cantilever("2.1e11", "0.01", "8.3e-6", "-1000"));
  CHECK(ok.displacement[1] == Approx(-1000.0 * 8 / (3 * 2.1e11 * 8.3e-6)).epsilon(1e-12));
  // E = 1e-300: K underflows to the smallest doubles and the tip deflection is -inf.
  CHECK_THROWS_WITH(static_of(cantilever("1e-300", "0.01", "8.3e-6", "-1000")),
                    Contains("the static displacement at node 'b' DOF uz is infinite") &&
                        Contains("check E, A, I and the loads"));
  // A load near the largest double: u is finite (1.5e302 m) but absurd, and the reactions overflow.
  CHECK_THROWS_WITH(static_of(cantilever("2.1e11", "0.01", "8.3e-6", "-1e308")),
                    Contains("the static displacement at node 'b' DOF uz is -1.53e+302, beyond 2e+06 (1e6 x the model's size)"));
  // A tiny section: uz = -1.3e292 m, finite, and no structure's.
  CHECK_THROWS_WITH(static_of(cantilever("2.1e11", "1e-300", "1e-300", "-1000")),
                    Contains("the static displacement at node 'b' DOF uz is -1.27e+292"));
}

TEST_CASE("a mode that no structure has is a solver error, not a period of 150 digits") {
  // The sound cantilever's first mode against the Euler-Bernoulli value (1.8751^2 / 2 pi) sqrt(EI / m L^4),
  // within the discretisation error of one element (0.5 %).
  const ModalResult ok = modes_of(cantilever("2.1e11", "0.01", "8.3e-6", "-1000"));
  const double m = 7850 * 0.01, L = 2;
  CHECK(ok.frequency_hz(0) == Approx(1.87510407 * 1.87510407 / (2 * M_PI) * std::sqrt(2.1e11 * 8.3e-6 / (m * L * L * L * L)))
                                  .epsilon(5e-3));
  CHECK_THROWS_WITH(modes_of(cantilever("2.1e11", "0.01", "8.3e-6", "-1000", "1e308")),
                    Contains("mode 1 has omega^2 = ") && Contains("beyond 2e+06 (1e6 x the model's size)") &&
                        Contains("check densities, point masses, E, A and I"));
  CHECK_THROWS_WITH(modes_of(cantilever("1e-300", "0.01", "8.3e-6", "-1000")), Contains("mode 1 has omega^2 = "));
}
