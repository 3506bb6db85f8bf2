// Kernel benchmark: grillage decks of about 1e3, 1e4 and 1e5 DOFs. Times model generation,
// sparse assembly of K and M, the CHOLMOD factorization, one static solve and a 10-mode
// modal solution, and reports the factor size and the process's peak memory.
//
//   build/bench/bench_kernel            (all sizes)
//   build/bench/bench_kernel --quick    (the two smaller sizes)
#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <cstring>

#include "core/assembly.hpp"
#include "core/dof_map.hpp"
#include "elements/grillage.hpp"
#include "solvers/cholmod_factor.hpp"
#include "solvers/modal_solver.hpp"
#include "solvers/static_solver.hpp"

using namespace trestle;

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

double peak_rss_mib() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_maxrss) / 1024.0;
}

void run(int n_lines, int n_div) {
  using clock = std::chrono::steady_clock;
  auto t0 = clock::now();
  Model model(3);
  Material steel{"steel", 2.06e11, 2.06e11 / 2.6, 7850, {}};
  model.add_material(steel);
  GrillageSpec g;
  g.id = "deck";
  g.length = 20.0;
  g.width = 10.0;
  g.n_lines = n_lines;
  g.n_div = n_div;
  g.thickness = 0.25;
  g.material = &model.material("steel");
  GrillageSupport pin, roller;
  pin.x = 0.0;
  pin.fixed = support_type_dofs("pin");
  roller.x = 20.0;
  roller.fixed = support_type_dofs("roller");
  g.supports = {pin, roller};
  const auto layout = generate_grillage(g, model);
  model.add_load(NodalLoad::constant(layout.node[static_cast<std::size_t>(n_lines / 2)][static_cast<std::size_t>(n_div / 2)], Dof::uz, -1e5));
  const double t_generate = seconds_since(t0);

  t0 = clock::now();
  const DofMap map(model);
  const SparseMatrix K = assemble(model, map, MatrixKind::stiffness);
  const SparseMatrix M = assemble(model, map, MatrixKind::mass);
  const double t_assemble = seconds_since(t0);

  t0 = clock::now();
  CholmodFactor factor;
  factor.factor(K);
  const double t_factor = seconds_since(t0);

  t0 = clock::now();
  const Eigen::VectorXd u = factor.solve(assemble_loads(model, map));
  const double t_solve = seconds_since(t0);

  t0 = clock::now();
  ModalOptions o;
  o.n_modes = 10;
  o.method = EigenMethod::sparse;
  const ModalResult r = solve_modal(model, map, o);
  const double t_modal = seconds_since(t0);

  std::printf("%8zu %9ld %9.3f %9.3f %9.3f %9.4f %9.3f %10.1f %9.1f  f1=%.4f Hz\n", map.n_free(),
              static_cast<long>(K.nonZeros()), t_generate, t_assemble, t_factor, t_solve, t_modal,
              factor.factor_nonzeros() * 8 / 1048576.0, peak_rss_mib(), r.frequency_hz(0));
  (void)u;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc > 2 || (argc == 2 && std::strcmp(argv[1], "--quick") != 0)) {  // --help included
    std::fprintf(stderr, "usage: bench_kernel [--quick]\n  --quick: without the 1e5-DOF size\n");
    return 2;
  }
  const bool quick = argc == 2;
  std::printf("%8s %9s %9s %9s %9s %9s %9s %10s %9s\n", "DOFs", "nnz(K)", "gen s", "assem s", "factor s",
              "solve s", "modal s", "L MiB", "RSS MiB");
  run(5, 40);     // ~1.2e3 DOFs
  run(11, 150);   // ~1e4 DOFs
  if (!quick) run(33, 500);  // ~1e5 DOFs
  return 0;
}
