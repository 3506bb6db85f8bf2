// Failure modes that must not lose or corrupt anything: result files that appear only when
// complete, numerical failures named by step, time and quantity, and runs stopped by a signal.
#include <catch2/catch.hpp>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "core/interrupt.hpp"
#include "io/atomic_file.hpp"
#include "io/csv_writer.hpp"
#include "io/recorders.hpp"
#include "io/transient_setup.hpp"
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

TransientStats run(const Deck& d, std::vector<StepObserver*> more = {}) {
  const DofMap map(*d.model);
  auto recorders = make_recorders(d, map, {});
  for (auto& r : recorders) more.push_back(r.get());
  return run_transient(*d.model, map, transient_settings(d, map, {}), more);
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
  const TransientStats stats = run(d, {&interrupter});
  clear_interrupt();
  CHECK(stats.interrupted_by == SIGINT);
  CHECK(stats.steps == 25);
  CHECK(stats.t_end == Approx(0.025));
  CHECK(interrupted_exit_code(SIGINT) == 130);
  CHECK(interrupted_exit_code(SIGTERM) == 143);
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
