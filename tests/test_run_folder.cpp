// The output folder of a run: its lock, its marker, what a rerun clears, how a folder is
// classified, and what a full disk and a second signal leave in it.
#include <catch2/catch.hpp>

#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/errors.hpp"
#include "core/interrupt.hpp"
#include "io/atomic_file.hpp"
#include "io/csv_writer.hpp"
#include "io/run_folder.hpp"

using namespace trestle;
using Catch::Matchers::Contains;
namespace fs = std::filesystem;

namespace {

struct ScratchDir {
  fs::path path = fs::temp_directory_path() / ("trestle-run-folder-" + std::to_string(::getpid()));
  ScratchDir() {
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~ScratchDir() { fs::remove_all(path); }
  std::string str() const { return path.string(); }
};

void publish(const fs::path& path, const std::string& text) {
  AtomicFile f(path.string());
  f.stream() << text;
  f.commit();
}

std::string read(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string pid_text(pid_t pid) { return std::to_string(static_cast<long>(pid)); }

}  // namespace

TEST_CASE("a second run into a folder in use is refused, naming the folder and the run that holds it") {
  ScratchDir dir;
  const std::string host = [] {
    char h[256] = "";
    gethostname(h, sizeof h - 1);
    return std::string(h);
  }();
  {
    RunFolder first(dir.str(), "run", "bridge.xml");
    CHECK(classify_output_folder(dir.str()) == FolderState::running);
    try {
      RunFolder second(dir.str(), "transient", "other.xml");
      FAIL("the second run was let in");
    } catch (const OutputFolderBusy& e) {
      const std::string m = e.what();
      CHECK_THAT(m, Contains("output folder '" + dir.str() + "' is in use by another trestle run (pid " +
                             pid_text(::getpid()) + " on " + host + ", started 20"));
      CHECK_THAT(m, Contains("Z: trestle run bridge.xml); wait for it to end or choose another --out"));
      CHECK(m.find('\n') == std::string::npos);
    }
  }
  // Released with its run: the next one gets in.
  RunFolder third(dir.str(), "run", "bridge.xml");
  CHECK_THAT(third.run_id(), Contains("-" + pid_text(::getpid())));
}

TEST_CASE("a run killed with SIGKILL leaves no lock behind, and its folder reads as partial") {
  ScratchDir dir;
  int ready[2];
  REQUIRE(::pipe(ready) == 0);
  const pid_t child = ::fork();
  REQUIRE(child >= 0);
  if (child == 0) {
    RunFolder held(dir.str(), "run", "bridge.xml");
    publish(dir.path / "contact_forces.csv", "time_s\n0\n");
    [[maybe_unused]] const auto w = ::write(ready[1], "x", 1);
    ::pause();  // until killed
    ::_exit(0);
  }
  char c = 0;
  REQUIRE(::read(ready[0], &c, 1) == 1);
  CHECK_THROWS_WITH(RunFolder(dir.str(), "run", "again.xml"), Contains("(pid " + pid_text(child) + " on "));
  ::kill(child, SIGKILL);
  int status = 0;
  ::waitpid(child, &status, 0);
  CHECK(WIFSIGNALED(status));
  CHECK(classify_output_folder(dir.str()) == FolderState::partial);  // no result line
  const RunMarker killed = read_run_marker((dir.path / run_marker_name).string());
  CHECK(killed.pid == child);
  CHECK(killed.files == std::vector<std::string>{"contact_forces.csv"});
  CHECK(killed.result.empty());
  // The kernel released the lock with the process: the rerun gets in, and clears what it wrote.
  RunFolder rerun(dir.str(), "run", "again.xml");
  CHECK_FALSE(fs::exists(dir.path / "contact_forces.csv"));
  ::close(ready[0]);
  ::close(ready[1]);
}

TEST_CASE("the marker names the run, lists each published file once, and classifies the folder") {
  ScratchDir dir;
  CHECK(classify_output_folder((dir.path / "none").string()) == FolderState::empty);
  CHECK(classify_output_folder(dir.str()) == FolderState::empty);
  std::string id;
  {
    RunFolder f(dir.str() + "/", "transient", "beam.xml");  // a trailing / as typed
    id = f.run_id();
    publish(dir.path / "mid.csv", "time_s,uz_m\n0,0\n");
    publish(dir.path / "paraview" / "structure.pvd", "<VTKFile/>\n");
    publish(dir.path / "paraview" / "structure.pvd", "<VTKFile/>\n");  // rewritten: listed once
    publish(dir.path.parent_path() / "elsewhere.txt", "not the run's\n");  // outside: not listed
    CsvWriter w((dir.path / "peaks.csv").string(), {"recorder"});
    w.close();
    f.finish("complete", true);
  }
  fs::remove(dir.path.parent_path() / "elsewhere.txt");
  const RunMarker m = read_run_marker((dir.path / run_marker_name).string());
  CHECK(m.run_id == id);
  CHECK(m.command == "transient");
  CHECK(m.deck == "beam.xml");
  CHECK(m.pid == ::getpid());
  CHECK(m.started.size() == 20);  // 2026-12-15T07:25:30Z
  CHECK(m.files == std::vector<std::string>{"mid.csv", "paraview/structure.pvd", "peaks.csv"});
  CHECK(m.status == "complete");
  CHECK(m.result == "complete");
  CHECK(classify_output_folder(dir.str()) == FolderState::complete);
  fs::remove(dir.path / "peaks.csv");  // a listed file lost: no longer whole
  CHECK(classify_output_folder(dir.str()) == FolderState::partial);

  {
    RunFolder f(dir.str(), "transient", "beam.xml");
    publish(dir.path / "mid.csv", "time_s,uz_m\n0,0\n");
    f.finish("interrupted by SIGINT at step 12, t = 0.012 s", false);
  }
  CHECK(classify_output_folder(dir.str()) == FolderState::partial);
  CHECK(read_run_marker((dir.path / run_marker_name).string()).status == "interrupted by SIGINT at step 12, t = 0.012 s");

  try {  // an error unwinds through the run: the marker says so
    RunFolder f(dir.str(), "static", "frame.xml");
    throw std::runtime_error("the solver failed");
  } catch (const std::runtime_error&) {
  }
  const RunMarker failed = read_run_marker((dir.path / run_marker_name).string());
  CHECK_THAT(failed.status, Contains("failed"));
  CHECK(failed.result == "partial");

  fs::remove(dir.path / run_marker_name);  // the failed run had cleared the one before
  CHECK(classify_output_folder(dir.str()) == FolderState::empty);
  std::ofstream(dir.path / "results.csv") << "from somewhere else\n";
  CHECK(classify_output_folder(dir.str()) == FolderState::unmarked);
}

TEST_CASE("a rerun clears the previous run's files and temporaries, and nothing else") {
  ScratchDir dir;
  {
    RunFolder f(dir.str(), "run", "bridge.xml");
    publish(dir.path / "contact_forces.csv", "time_s\n");
    for (int k = 0; k < 3; ++k)
      publish(dir.path / "paraview" / "structure" / ("structure_00000" + std::to_string(k) + ".vtu"), "frame\n");
    publish(dir.path / "paraview" / "structure.pvd", "<VTKFile/>\n");
    f.finish("complete", true);
  }
  // Left beside it: the temporary of a frame the run was writing, and the user's own files.
  std::ofstream(dir.path / "paraview" / "structure" / ("structure_000003.vtu.partial-" + pid_text(::getpid()))) << "x";
  std::ofstream(dir.path / "notes.txt") << "mine\n";
  std::ofstream(dir.path / "paraview" / "my_view.pvsm") << "mine\n";
  std::ofstream(dir.path / "other.csv.partial-1") << "another process's\n";

  RunFolder again(dir.str(), "run", "bridge.xml");
  CHECK_FALSE(fs::exists(dir.path / "contact_forces.csv"));
  CHECK_FALSE(fs::exists(dir.path / "paraview" / "structure"));  // emptied, so removed
  CHECK_FALSE(fs::exists(dir.path / "paraview" / "structure.pvd"));
  CHECK(read(dir.path / "notes.txt") == "mine\n");
  CHECK(read(dir.path / "paraview" / "my_view.pvsm") == "mine\n");  // so paraview/ stays
  CHECK(fs::exists(dir.path / "other.csv.partial-1"));
  CHECK(read_run_marker((dir.path / run_marker_name).string()).files.empty());
}

TEST_CASE("a marker that names a file outside its folder is refused at its line, and nothing is removed") {
  ScratchDir dir;
  fs::create_directories(dir.path / "out");
  std::ofstream(dir.path / "precious.txt") << "keep\n";
  std::ofstream(dir.path / "out" / run_marker_name) << "trestle-run 1\nrun: x\nfile: a.csv\nfile: ../precious.txt\n";
  std::ofstream(dir.path / "out" / "a.csv") << "t\n";
  const std::string marker = (dir.path / "out" / run_marker_name).string();
  CHECK_THROWS_AS(RunFolder((dir.path / "out").string(), "run", "d.xml"), InputError);
  CHECK_THROWS_WITH(RunFolder((dir.path / "out").string(), "run", "d.xml"),
                    Contains(marker + ":4:7: the run marker names '../precious.txt', which is not a file inside its folder"));
  CHECK(fs::exists(dir.path / "precious.txt"));
  CHECK(fs::exists(dir.path / "out" / "a.csv"));

  // A listed path whose folder became a link to elsewhere is not followed.
  fs::remove(marker);
  fs::create_directories(dir.path / "elsewhere");
  std::ofstream(dir.path / "elsewhere" / "victim.txt") << "keep\n";
  fs::create_directory_symlink(dir.path / "elsewhere", dir.path / "out" / "sub");
  std::ofstream(marker) << "trestle-run 1\nrun: x\nfile: sub/victim.txt\nfile: a.csv\nresult: complete\n";
  { RunFolder((dir.path / "out").string(), "run", "d.xml"); }
  CHECK(fs::exists(dir.path / "elsewhere" / "victim.txt"));
  CHECK_FALSE(fs::exists(dir.path / "out" / "a.csv"));

  std::ofstream(marker) << "results of something else\n";
  CHECK_THROWS_WITH(read_run_marker(marker), Contains(marker + ":1:1: not a Trestle run marker"));
  CHECK(classify_output_folder((dir.path / "out").string()) == FolderState::partial);
}

TEST_CASE("a full device is reported with the system's reason, and leaves no file") {
  // /dev/full fails every write with ENOSPC, as a full disk does: the temporary name of the
  // result is made a link to it.
  REQUIRE(fs::exists("/dev/full"));
  ScratchDir dir;
  const fs::path small = dir.path / "summary.md", large = dir.path / "frame.vtu";
  for (const fs::path& p : {small, large}) fs::create_symlink("/dev/full", temporary_name_for(p.string()));
  AtomicFile a(small.string());
  a.stream() << "a few bytes, buffered until the commit\n";
  CHECK_THROWS_AS(a.commit(), OutputError);
  AtomicFile b(large.string());
  b.stream() << std::string(1 << 20, 'x');  // larger than the buffer: written at once, and fails
  CHECK_THAT(b.failure(), Contains("No space left on device"));
  CHECK_THROWS_WITH(b.commit(), "cannot write '" + large.string() + "': No space left on device");
  CHECK(fs::is_empty(dir.path));

  fs::create_symlink("/dev/full", temporary_name_for((dir.path / "h.csv").string()));
  CsvWriter w((dir.path / "h.csv").string(), {"time_s"});
  CHECK_THROWS_WITH([&] {
    for (int k = 0; k < 100000; ++k) w.cell(0.1 * k).end_row();
  }(), "cannot write '" + (dir.path / "h.csv").string() + "': No space left on device");
}

TEST_CASE("a second signal removes the temporaries in progress and marks the folder partial before the process ends") {
  ScratchDir dir;
  const pid_t child = ::fork();
  REQUIRE(child >= 0);
  if (child == 0) {
    install_interrupt_handlers();
    const InterruptibleSection stepping;  // as a run's time loop: the first signal is recorded
    RunFolder f(dir.str(), "transient", "beam.xml");
    publish(dir.path / "paraview" / "structure.pvd", "<VTKFile/>\n");
    AtomicFile csv((dir.path / "mid.csv").string());  // being written when the signals come
    csv.stream() << "time_s,uz_m\n";
    std::raise(SIGINT);  // the first: recorded, the run would stop at the end of its step
    if (interrupt_signal() != SIGINT) ::_exit(3);
    std::raise(SIGINT);  // the second: clean up and end now
    ::_exit(4);          // not reached
  }
  int status = 0;
  ::waitpid(child, &status, 0);
  REQUIRE(WIFSIGNALED(status));
  CHECK(WTERMSIG(status) == SIGINT);
  CHECK(fs::exists(dir.path / "paraview" / "structure.pvd"));
  for (const auto& e : fs::recursive_directory_iterator(dir.path))
    CHECK(e.path().filename().string().find(".partial-") == std::string::npos);
  const RunMarker m = read_run_marker((dir.path / run_marker_name).string());
  CHECK(m.status == "stopped at once by a second SIGINT, before the results were written");
  CHECK(m.result == "partial");
  CHECK(m.files == std::vector<std::string>{"paraview/structure.pvd"});
  CHECK(classify_output_folder(dir.str()) == FolderState::partial);
}
