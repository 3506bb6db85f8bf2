// Vehicle-bridge benchmark (issue targets in docs/performance.md):
//  1. the seed's lab crossing (examples/seed-lab/lab-crossing.xml), iterative and monolithic;
//  2. a 30 m five-girder grillage at a 0.25 m mesh (3,630 DOFs) crossed by the three-axle truck
//     at 20 m/s, dt = 1 ms, 2,500 steps: both couplings, and the bridge alone under the same
//     axle loads as moving forces.
//
//   build/bench/bench_vbi          (run from the source root)
//   build/bench/bench_vbi --lab    the lab crossing alone, fastest of 10 runs
//   build/bench/bench_vbi --modal  the highway example, direct against modal bridge (also run last
//                                  by the whole benchmark)
//   build/bench/bench_vbi --rough  the rough-road cases alone: smooth against ISO 8608 roads on
//                                  the lab crossing and on examples/highway-bridge
//   build/bench/bench_vbi --modal-mesh  the highway example's bridge at 20, 40 and 80 divisions a
//                                  span: direct against modal bridge (20 modes), smooth road
//   build/bench/bench_vbi --modal-profile N [direct]  one --modal configuration (smooth road,
//                                  iterative, 20 modes or direct) N times, for perf or callgrind
//   build/bench/bench_vbi --shared N lab crossings on class A roads at several speeds, as a study
//                                  runs each case (read, set up, step), with and without a shared bridge
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>

#include "core/dof_map.hpp"
#include "elements/register_elements.hpp"
#include "io/deck.hpp"
#include "io/transient_setup.hpp"
#include "io/vtk/structure_series.hpp"
#include "plugins/vbi/coupled_solver.hpp"
#include "plugins/vbi/register_vbi.hpp"
#include "plugins/vbi/shared_bridge.hpp"
#include "plugins/vbi/vehicle_series.hpp"

using namespace trestle;

namespace {

Registries registries() {
  Registries r;
  register_core_items(r);
  register_elements(r);
  vbi::register_vbi(r);
  return r;
}

std::string read(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open " + path + " (run from the source root)");
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void replace(std::string& text, const std::string& what, const std::string& with) {
  const auto at = text.find(what);
  if (at == std::string::npos) throw std::runtime_error("bench deck edit failed: " + what);
  text.replace(at, what.size(), with);
}

struct Timing {
  double wall;
  double iterations;
  long solves;
  double peak;
  double cpu = 0;  // process CPU time (user + system) of the coupled run, s: less sensitive than wall to a loaded machine
  double setup = 0;  // the coupled run's construction: assembly and factor, or the modes
};

struct Peak final : StepObserver {
  int eq;
  double min = 0;
  explicit Peak(int e) : eq(e) {}
  void observe(const ResponseView& r) override { min = std::min(min, r.displacement(eq)); }
};

// A road that evaluates its harmonic sums at every call: what every rough run did before the
// profiles were sampled (plugins/vbi/harmonic_samples.hpp).
class ExactSums final : public vbi::RoadProfile {
 public:
  explicit ExactSums(std::shared_ptr<const vbi::RoadProfile> p)
      : p_(std::move(p)), h_(dynamic_cast<const vbi::HarmonicProfile&>(*p_)) {}
  double elevation(double x) const override { return h_.exact_elevation(x); }
  double slope(double x) const override { return h_.exact_slope(x); }

 private:
  std::shared_ptr<const vbi::RoadProfile> p_;
  const vbi::HarmonicProfile& h_;
};

void use_exact_sums(const Deck& d) {
  for (vbi::VehiclePlacement& v : d.model->extension<vbi::VbiProblem>().vehicles) {
    if (v.road->smooth || !dynamic_cast<const vbi::HarmonicProfile*>(v.road->left.get())) continue;
    auto road = std::make_shared<vbi::TwoTrackProfile>(*v.road);
    road->left = std::make_shared<ExactSums>(road->left);
    road->right = road->right == v.road->left ? road->left : std::make_shared<ExactSums>(road->right);
    v.road = road;
  }
}

// vtk_every > 0 also writes the ParaView files (structure, deck surface, vehicles) every so
// many steps into a temporary folder; the wall time then includes writing them.
Timing run_vbi(const std::string& name, const std::string& text, const Registries& reg, const std::string& node,
               int vtk_every = 0, bool exact_sums = false, vbi::SharedBridges* shared = nullptr) {
  const Deck d = read_deck_text(name, text, reg);
  if (exact_sums) use_exact_sums(d);
  const DofMap map(*d.model);
  const TransientSettings s = transient_settings(d, map, resolve_rayleigh(d, map));
  Peak peak(map.equation(d.model->node_index(node), Dof::uz));
  std::vector<StepObserver*> obs{&peak};
  std::vector<vbi::VbiObserver*> vbi_obs;
  const auto dir = std::filesystem::temp_directory_path() / "trestle_bench_vtk";
  std::unique_ptr<StructureSeries> structure;
  std::unique_ptr<vbi::VehicleSeries> vehicles;
  if (vtk_every > 0) {
    std::filesystem::remove_all(dir);
    structure = std::make_unique<StructureSeries>(*d.model, map, dir.string(), FrameSchedule{vtk_every});
    vehicles = std::make_unique<vbi::VehicleSeries>(dir.string(), FrameSchedule{vtk_every});
    obs.push_back(structure.get());
    vbi_obs.push_back(vehicles.get());
  }
  vbi::CoupledRun run(*d.model, map, *d.model->find_extension<vbi::VbiProblem>(), s, shared);
  const std::clock_t cpu0 = std::clock();
  const auto st = run.run(obs, vbi_obs);
  const double cpu = static_cast<double>(std::clock() - cpu0) / CLOCKS_PER_SEC;
  if (vtk_every > 0) std::filesystem::remove_all(dir);
  return {st.wall_seconds, static_cast<double>(st.total_iterations) / static_cast<double>(st.steps), st.bridge_solves, peak.min,
          cpu, st.setup_seconds};
}

Timing run_bridge_alone(const std::string& name, const std::string& text, const Registries& reg, const std::string& node) {
  const Deck d = read_deck_text(name, text, reg);
  const DofMap map(*d.model);
  const TransientSettings s = transient_settings(d, map, resolve_rayleigh(d, map));
  Peak peak(map.equation(d.model->node_index(node), Dof::uz));
  StepObserver* obs[] = {&peak};
  const auto st = run_transient(*d.model, map, s, obs);
  return {st.wall_seconds, 1, st.steps, peak.min};
}

// This machine's timings vary by up to 2x from run to run (a shared virtual machine): each case
// runs three times and the fastest run is reported, the usual estimate of the cost itself.
template <class Run>
Timing best_of(int n, Run run) {
  Timing best = run();
  double cpu = best.cpu;  // the least CPU time of the runs, kept apart: on a loaded machine it is the steadier figure
  for (int k = 1; k < n; ++k) {
    const Timing t = run();
    cpu = std::min(cpu, t.cpu);
    if (t.wall < best.wall) best = t;
  }
  best.cpu = cpu;
  return best;
}
template <class Run>
Timing best_of_3(Run run) {
  return best_of(3, run);
}

void print(const char* what, const Timing& t, long steps) {
  std::printf("  %-36s %8.3f s  %7.1f us/step  %5.2f iterations/step  %6ld bridge solves  peak %.4f mm\n", what, t.wall,
              1e6 * t.wall / static_cast<double>(steps), t.iterations, t.solves, 1e3 * t.peak);
}

// The bridge of examples/highway-bridge (30 + 40 + 30 m, five girders) crossed by its 40 t
// truck at 25 m/s, 2,700 steps of 2 ms: the direct bridge against the modal one.
int modal_bridge(const Registries& reg) {
  const std::string path = "examples/highway-bridge/highway-bridge.xml";
  const std::string rough = read(path);
  std::string smooth = rough;
  replace(smooth, "road=\"class-b\"", "");
  const std::string mid = "@50,-2.5,0";
  std::printf("\nHighway example (examples/highway-bridge), 2,700 steps of 2 ms, fastest of 3 runs; setup is the\n"
              "coupled run's construction (assembly and factor, or the modes and the stiffness factor):\n");
  for (const auto& [road, deck] : {std::pair{"smooth road", smooth}, std::pair{"class B road (the example's)", rough}}) {
    for (const char* coupling : {"iterative", "monolithic"}) {
      std::string direct = deck;
      if (std::string(coupling) == "monolithic") replace(direct, "coupling=\"iterative\"", "coupling=\"monolithic\"");
      const Timing d = best_of_3([&] { return run_vbi(path, direct, reg, mid); });
      std::printf("  %s, %s coupling:\n", road, coupling);
      std::printf("    %-18s setup %7.3f s  run %7.3f s  %7.1f us/step  cpu %7.3f s  %6ld solves  peak %.4f mm\n", "direct",
                  d.setup, d.wall, 1e6 * d.wall / 2700, d.cpu, d.solves, 1e3 * d.peak);
      for (const char* n : {"10", "20", "40"}) {
        std::string modal = direct;
        replace(modal, "duration=\"5.4\"", "duration=\"5.4\" method=\"modal\" n_modes=\"" + std::string(n) + "\"");
        const Timing m = best_of_3([&] { return run_vbi(path, modal, reg, mid); });
        std::printf("    %-18s setup %7.3f s  run %7.3f s  %7.1f us/step  cpu %7.3f s  %6ld solves  peak %.4f mm (%+.3f %%)  "
                    "run %.1fx faster (cpu %.1fx), setup + run %.1fx\n",
                    (std::string("modal, ") + n + " modes").c_str(), m.setup, m.wall, 1e6 * m.wall / 2700, m.cpu, m.solves,
                    1e3 * m.peak, 100 * (m.peak - d.peak) / d.peak, d.wall / m.wall, d.cpu / m.cpu,
                    (d.setup + d.wall) / (m.setup + m.wall));
      }
    }
  }
  return 0;
}

// The highway example's bridge on a finer mesh (n_div divisions a span, 20 as shipped), smooth
// road, iterative coupling: how the modal bridge's advantage over the direct one grows with the
// deck's size, the per-step work of the wheels, vehicles and recorders staying the same.
int modal_mesh(const Registries& reg) {
  const std::string path = "examples/highway-bridge/highway-bridge.xml";
  std::string deck = read(path);
  replace(deck, "road=\"class-b\"", "");
  std::string bridge = read("examples/highway-bridge/bridge-model.xml");
  bridge = bridge.substr(bridge.find("<material"), bridge.find("</fragment>") - bridge.find("<material"));
  const std::string mid = "@50,-2.5,0";
  std::printf("\nHighway example's bridge at finer meshes, smooth road, iterative coupling, 2,700 steps of 2 ms,\n"
              "least CPU of 3 runs:\n");
  for (const char* n_div : {"20", "40", "80"}) {
    std::string b = bridge;
    replace(b, "n_div=\"20\"", std::string("n_div=\"") + n_div + "\"");
    std::string direct = deck;
    replace(direct, "<include file=\"bridge-model.xml\"/>", b);
    const Deck d = read_deck_text(path, direct, reg);
    const DofMap map(*d.model);
    std::string modal = direct;
    replace(modal, "duration=\"5.4\"", "duration=\"5.4\" method=\"modal\" n_modes=\"20\"");
    const Timing t_direct = best_of_3([&] { return run_vbi(path, direct, reg, mid); });
    const Timing t_modal = best_of_3([&] { return run_vbi(path, modal, reg, mid); });
    // As a study's later cases: the operator (modes, factor, the lanes' residual flexibilities)
    // made by the first case and shared.
    vbi::SharedBridges shared;
    run_vbi(path, modal, reg, mid, 0, false, &shared);
    const Timing t_case = best_of_3([&] { return run_vbi(path, modal, reg, mid, 0, false, &shared); });
    std::printf("  n_div %3s (%6zu DOFs): direct cpu %7.3f s (%6.1f us/step, setup %.3f s)  modal 20 cpu %7.3f s (%5.1f us/step, "
                "setup %.3f s, %.3f s on a shared operator)  run %.1fx faster  peaks %.4f / %.4f mm\n",
                n_div, map.n_free(), t_direct.cpu, 1e6 * t_direct.cpu / 2700, t_direct.setup, t_modal.cpu,
                1e6 * t_modal.cpu / 2700, t_modal.setup, t_case.setup, t_direct.cpu / t_modal.cpu, 1e3 * t_direct.peak,
                1e3 * t_modal.peak);
  }
  return 0;
}

// One configuration of --modal, repeated, for a profiler (perf record, callgrind): the highway
// example, smooth road, iterative coupling, modal bridge at 20 modes (direct with "direct").
int modal_profile(const Registries& reg, int runs, bool direct) {
  const std::string path = "examples/highway-bridge/highway-bridge.xml";
  std::string deck = read(path);
  replace(deck, "road=\"class-b\"", "");
  if (!direct) replace(deck, "duration=\"5.4\"", "duration=\"5.4\" method=\"modal\" n_modes=\"20\"");
  const Timing t = best_of(runs, [&] { return run_vbi(path, deck, reg, "@50,-2.5,0"); });
  std::printf("highway example, smooth, iterative, %s: least cpu of %d runs %.4f s (%.2f us/step), peak %.6f mm\n",
              direct ? "direct" : "modal 20", runs, t.cpu, 1e6 * t.cpu / 2700, 1e3 * t.peak);
  return 0;
}

// Rough against smooth (issue 14's target: at most 1.2x), on the lab crossing and on the
// highway example as shipped, and the rough run on the exact harmonic sums for comparison.
void rough_roads(const Registries& reg, int runs) {
  const std::string lab_path = "examples/seed-lab/lab-crossing.xml";
  const std::string lab = read(lab_path);
  std::string lab_a = lab, lab_c = lab;
  replace(lab_a, "<road id=\"floor\" type=\"smooth\"/>", "<road id=\"floor\" type=\"iso8608\" class=\"A\" seed=\"1\"/>");
  replace(lab_c, "<road id=\"floor\" type=\"smooth\"/>",
          "<road id=\"floor\" type=\"iso8608\" class=\"C\" seed=\"7\" tracks=\"coherent\" track_width=\"0.3\"/>");
  auto report = [&](const char* what, const Timing& t, const Timing& smooth, long steps) {
    std::printf("  %-44s %7.3f s  CPU %7.3f s  %7.1f us/step  %.2fx smooth (CPU %.2fx)  %.2f iterations/step  %ld bridge solves  peak %.4f mm\n",
                what, t.wall, t.cpu, 1e6 * t.wall / static_cast<double>(steps), t.wall / smooth.wall, t.cpu / smooth.cpu,
                t.iterations, t.solves, 1e3 * t.peak);
  };
  std::printf("\nRough roads on the seed lab crossing (iterative, 4,500 steps, 4 wheels), fastest of %d runs:\n", runs);
  const auto lab_run = [&](const std::string& text, bool exact) {
    return best_of(runs, [&] { return run_vbi(lab_path, text, reg, "@1.5,0,0", 0, exact); });
  };
  const Timing ls = lab_run(lab, false);
  report("smooth", ls, ls, 4500);
  report("ISO 8608 class A, identical tracks", lab_run(lab_a, false), ls, 4500);
  report("class C, coherent tracks (2,000 terms right)", lab_run(lab_c, false), ls, 4500);
  report("class A on the exact sums (before sampling)", lab_run(lab_a, true), ls, 4500);
  std::string lab_mono = lab, lab_a_mono = lab_a;
  replace(lab_mono, "coupling=\"iterative\"", "coupling=\"monolithic\"");
  replace(lab_a_mono, "coupling=\"iterative\"", "coupling=\"monolithic\"");
  const Timing lms = lab_run(lab_mono, false);
  report("monolithic, smooth", lms, lms, 4500);
  report("monolithic, class A", lab_run(lab_a_mono, false), lms, 4500);

  const std::string hw_path = "examples/highway-bridge/highway-bridge.xml";
  const std::string hw = read(hw_path);
  std::string hw_smooth = hw;
  replace(hw_smooth, "<road id=\"class-b\" type=\"iso8608\" class=\"B\" seed=\"17\"/>", "<road id=\"class-b\" type=\"smooth\"/>");
  std::printf("\nRough roads on examples/highway-bridge (iterative, 2,700 steps, 10 wheels), fastest of %d runs:\n", runs);
  const auto hw_run = [&](const std::string& text, bool exact) {
    return best_of(runs, [&] { return run_vbi(hw_path, text, reg, "@50,-2.5,0", 0, exact); });
  };
  const Timing hs = hw_run(hw_smooth, false);
  report("smooth", hs, hs, 2700);
  report("ISO 8608 class B as shipped", hw_run(hw, false), hs, 2700);
  report("class B on the exact sums (before sampling)", hw_run(hw, true), hs, 2700);
  // Monolithic coupling solves each step once whatever the road, so its ratio is the road's own cost.
  std::string hw_mono = hw, hw_mono_smooth = hw_smooth;
  replace(hw_mono, "coupling=\"iterative\"", "coupling=\"monolithic\"");
  replace(hw_mono_smooth, "coupling=\"iterative\"", "coupling=\"monolithic\"");
  const Timing hms = hw_run(hw_mono_smooth, false);
  report("monolithic, smooth", hms, hms, 2700);
  report("monolithic, class B", hw_run(hw_mono, false), hms, 2700);
}

// One case as `trestle study` runs it: the deck read, the DOFs numbered, damping and settings
// resolved, the coupled run built and stepped. Returns the whole case's wall time and adds the
// stepping's (CoupledRun::run) to `stepping`.
double study_case(const std::string& path, const std::string& text, const Registries& reg, vbi::SharedBridges* shared,
                  double& stepping) {
  const auto start = std::chrono::steady_clock::now();
  const Deck d = read_deck_text(path, text, reg);
  const DofMap map(*d.model);
  const TransientSettings s = transient_settings(d, map, resolve_rayleigh(d, map));
  vbi::CoupledRun run(*d.model, map, *d.model->find_extension<vbi::VbiProblem>(), s, shared);
  stepping += run.run({}, {}).wall_seconds;
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// N crossings on one thread, each deck read, set up and stepped as a study case: the per-case
// overhead beyond the crossing's own time steps, with each case building its bridge and with
// one bridge shared by all.
void shared_cases(const Registries& reg, const std::string& path, const std::vector<std::string>& decks) {
  const auto n = static_cast<double>(decks.size());
  // The two ways alternate, so that the load of a shared machine falls on both alike.
  double best_total[2] = {1e300, 1e300}, best_stepping[2] = {0, 0};
  for (int rep = 0; rep < 3; ++rep)
    for (const bool share : {false, true}) {
      vbi::SharedBridges shared;
      double total = 0, stepping = 0;
      for (const auto& t : decks) total += study_case(path, t, reg, share ? &shared : nullptr, stepping);
      if (total < best_total[share]) best_total[share] = total, best_stepping[share] = stepping;
    }
  for (const bool share : {false, true})
    std::printf("  %-28s %7.3f s in all  %7.3f s stepping  %6.2f ms/case beyond it  overhead %5.1f %%\n",
                share ? "one shared bridge" : "a bridge per case", best_total[share], best_stepping[share],
                1e3 * (best_total[share] - best_stepping[share]) / n,
                100 * (best_total[share] - best_stepping[share]) / best_stepping[share]);
}

// The lab crossing on class A roads (seed k) at speeds 0.8-1.6 m/s; the highway example on
// its class B road (seed k) at 20-30 m/s.
int shared_bridge(const Registries& reg, int n) {
  const std::string lab_path = "examples/seed-lab/lab-crossing.xml", highway_path = "examples/highway-bridge/highway-bridge.xml";
  const std::string lab = read(lab_path), highway = read(highway_path);
  std::vector<std::string> labs, highways;
  for (int k = 0; k < n; ++k) {
    std::string t = lab;
    replace(t, "<road id=\"floor\" type=\"smooth\"/>",
            "<road id=\"floor\" type=\"iso8608\" class=\"A\" seed=\"" + std::to_string(k + 1) + "\"/>");
    replace(t, "speed=\"1.0\"", "speed=\"" + std::to_string(0.8 + 0.8 * (k % 5) / 4) + "\"");
    labs.push_back(t);
    t = highway;
    replace(t, "seed=\"17\"", "seed=\"" + std::to_string(k + 1) + "\"");
    replace(t, "speed=\"25\"", "speed=\"" + std::to_string(20 + 10 * (k % 5) / 4.0) + "\"");
    highways.push_back(t);
  }
  std::printf("%d lab crossings (class A roads, 0.8-1.6 m/s, 4,500 steps of 1 ms) on one thread, each read, set up and\n"
              "stepped as a study case; overhead = (case time - stepping time) / stepping time, fastest of 3:\n", n);
  shared_cases(reg, lab_path, labs);
  std::printf("%d highway example crossings (class B roads, 20-30 m/s, 2,700 steps of 2 ms), the same way:\n", n);
  shared_cases(reg, highway_path, highways);
  return 0;
}

}  // namespace

static int run_benchmarks(int argc, char** argv) {
  // Any other argument (--help included) is a mistake: say what there is rather than run it all.
  const std::string mode = argc > 1 ? argv[1] : "";
  if (!(mode.empty() || mode == "--lab" || mode == "--rough" || mode == "--shared" || mode == "--modal" ||
        mode == "--modal-mesh" || mode == "--modal-profile") ||
      (argc > 2 && mode != "--shared" && mode != "--modal-profile")) {
    std::fprintf(stderr,
                 "usage: bench_vbi [--lab | --rough | --shared [N] | --modal | --modal-mesh | --modal-profile [N [direct]]]\n"
                 "  (from the source root)\n"
                 "  no argument: every part; --lab: the seed lab crossing only; --rough: rough against smooth\n"
                 "  roads; --shared N: N study cases with and without a shared bridge; --modal: the modal bridge;\n"
                 "  --modal-mesh: modal against direct bridge on finer meshes of the highway example;\n"
                 "  --modal-profile N [direct]: the highway example's modal (or direct) run N times, for a profiler\n");
    return 2;
  }
  const bool lab_only = argc > 1 && std::string(argv[1]) == "--lab";
  const int lab_runs = lab_only ? 10 : 3;
  const Registries reg = registries();
  if (argc > 1 && std::string(argv[1]) == "--rough") {
    rough_roads(reg, 5);
    return 0;
  }
  if (argc > 1 && std::string(argv[1]) == "--shared") return shared_bridge(reg, argc > 2 ? std::stoi(argv[2]) : 5);
  if (mode == "--modal-mesh") return modal_mesh(reg);
  if (mode == "--modal-profile")
    return modal_profile(reg, argc > 2 ? std::stoi(argv[2]) : 10, argc > 3 && std::string(argv[3]) == "direct");
  const std::string lab_path = "examples/seed-lab/lab-crossing.xml";
  std::string lab = read(lab_path), lab_mono = lab;
  replace(lab_mono, "coupling=\"iterative\"", "coupling=\"monolithic\"");
  std::printf("Seed lab crossing (905 DOFs, 455 of them out of plane, 4,500 steps of 1 ms), fastest of %d runs:\n", lab_runs);
  print("iterative, tolerance 1e-9", best_of(lab_runs, [&] { return run_vbi(lab_path, lab, reg, "@1.5,0,0"); }), 4500);
  print("monolithic", best_of(lab_runs, [&] { return run_vbi(lab_path, lab_mono, reg, "@1.5,0,0"); }), 4500);
  if (lab_only) return 0;
  if (argc > 1 && std::string(argv[1]) == "--modal") return modal_bridge(reg);

  // The highway case: girders of a concrete deck; the truck enters from the approach.
  const std::string head =
      "<trestle version=\"1\"><model>\n<material id=\"c\" E=\"3.45e10\" nu=\"0.2\" density=\"2500\"/>\n"
      "<section id=\"girder\" A=\"0.6\" Iy=\"0.2\" Iz=\"0.05\" J=\"0.02\"/>\n"
      "<section id=\"slab\" A=\"0.05\" Iy=\"1e-4\" Iz=\"0.01\" J=\"2e-4\"/>\n"
      "<grillage id=\"deck\" length=\"30\" width=\"10\" n_lines=\"5\" n_div=\"120\" material=\"c\" "
      "longitudinal_section=\"girder\" transverse_section=\"slab\">"
      "<support x=\"0\" type=\"pin\"/><support x=\"30\" type=\"roller\"/></grillage>\n";
  const std::string tail = "</model><analysis><transient dt=\"0.001\" n_steps=\"2500\"/>"
                           "<rayleigh zeta=\"0.02\" mode1=\"1\" mode2=\"3\"/>VBI</analysis></trestle>";
  std::string truck = read("examples/vehicles/three-axle-truck.xml");
  truck = truck.substr(truck.find("<truck"), truck.find("</fragment>") - truck.find("<truck"));
  const std::string vehicle = truck + "<vehicle id=\"t\" type=\"three-axle-truck\" grillage=\"deck\" offset=\"-1.75\" speed=\"20\" start=\"-6\"/>\n";
  std::string iterative = head + vehicle + tail, monolithic = iterative;
  replace(iterative, "VBI", "<vbi coupling=\"iterative\" tolerance=\"1e-8\"/>");
  replace(monolithic, "VBI", "<vbi coupling=\"monolithic\"/>");
  // The same static axle loads (35.6, 142.3, 142.3 kN in two wheel lines) as moving forces.
  std::string forces = head;
  for (double y : {-2.75, -0.75})
    forces += "<moving_load id=\"w" + std::to_string(y) + "\" grillage=\"deck\" offset=\"" + std::to_string(y) +
              "\" speed=\"20\" start=\"-6\"><axle offset=\"5.78\" force=\"17800\"/><axle offset=\"1.48\" force=\"71182\"/>"
              "<axle offset=\"-2.82\" force=\"71122\"/></moving_load>\n";
  forces += tail;
  replace(forces, "VBI", "");
  const std::string mid = "@15,-2.5,0";
  std::printf("\nHighway case: 30 m five-girder grillage, 0.25 m mesh, three-axle truck at 20 m/s, 2,500 steps of 1 ms, fastest of 3 runs:\n");
  const Timing it = best_of_3([&] { return run_vbi("highway.xml", iterative, reg, mid); }),
               mono = best_of_3([&] { return run_vbi("highway.xml", monolithic, reg, mid); }),
               alone = best_of_3([&] { return run_bridge_alone("highway.xml", forces, reg, mid); });
  print("iterative, tolerance 1e-8", it, 2500);
  print("monolithic", mono, 2500);
  print("bridge alone, axle loads as forces", alone, 2500);
  std::printf("  monolithic / bridge alone: %.2f\n", mono.wall / alone.wall);

  // ParaView output on the same run: its cost against the run without it, and a frame's cost.
  // Every step also updates the envelope (io/vtk/envelope_file.hpp): "every 100000" is the
  // envelope with a single frame.
  std::printf("\nParaView output on the highway case (monolithic; structure, deck surface and vehicles):\n");
  const Timing mono_cpu = best_of_3([&] { return run_vbi("highway.xml", monolithic, reg, mid); });
  for (const int every : {100000, 10, 1}) {
    const Timing t = best_of_3([&] { return run_vbi("highway.xml", monolithic, reg, mid, every); });
    const int frames = 2500 / every + 1;
    std::printf("  every %6d steps (%4d frames)  wall %7.3f s (+%.0f %%), %.2f ms a frame; CPU %7.3f s, %.2f ms a frame\n",
                every, frames, t.wall, 100 * (t.wall - mono.wall) / mono.wall, 1e3 * (t.wall - mono.wall) / frames, t.cpu,
                1e3 * (t.cpu - mono_cpu.cpu) / frames);
  }
  std::printf("\nParaView output on the lab crossing (monolithic), every step (4,501 frames):\n");
  const Timing lab_none = best_of_3([&] { return run_vbi(lab_path, lab_mono, reg, "@1.5,0,0"); });
  const Timing lab_all = best_of_3([&] { return run_vbi(lab_path, lab_mono, reg, "@1.5,0,0", 1); });
  std::printf("  wall %.3f s against %.3f s without output: %.2f ms a frame; CPU %.3f s against %.3f s: %.2f ms a frame\n",
              lab_all.wall, lab_none.wall, 1e3 * (lab_all.wall - lab_none.wall) / 4501, lab_all.cpu, lab_none.cpu,
              1e3 * (lab_all.cpu - lab_none.cpu) / 4501);
  rough_roads(reg, 3);
  return modal_bridge(reg);
}

// A deck that cannot be read (run from outside the source root) or a run that fails ends the
// program with its message, not an abort.
int main(int argc, char** argv) {
  try {
    return run_benchmarks(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_vbi: %s\n", e.what());
    return 1;
  }
}
