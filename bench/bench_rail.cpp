// The EN 1991-2 dynamic check's cost: HSLM-A1..A10 over 100-420 km/h in 1 km/h steps (3,210
// passages) on a 25 m simply supported span, by modal superposition with the modes computed
// once and shared by the threads (trestle rail-check's path). Prints the wall time of the modal
// analysis and of the sweep, and the passages per second.
//   bench_rail [--elements N] [--jobs J]
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <numbers>
#include <string>
#include <thread>

#include "core/dof_map.hpp"
#include "core/registries.hpp"
#include "elements/register_elements.hpp"
#include "io/deck.hpp"
#include "plugins/rail/rail_check.hpp"
#include "plugins/rail/register_rail.hpp"

using namespace trestle;

int main(int argc, char** argv) {
  int n_elements = 50, jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  // Each option takes a whole number (--elements at least 2, --jobs at least 1); anything else,
  // --help included, gets the usage rather than a run with a value atoi made up.
  for (int i = 1; i < argc; i += 2) {
    const std::string option = argv[i];
    int* target = option == "--elements" ? &n_elements : option == "--jobs" ? &jobs : nullptr;
    char* end = nullptr;
    const long value = i + 1 < argc ? std::strtol(argv[i + 1], &end, 10) : 0;
    if (!target || i + 1 >= argc || *end != '\0' || value < (target == &n_elements ? 2 : 1) || value > 100000) {
      std::fprintf(stderr, "usage: bench_rail [--elements N>=2] [--jobs J>=1]   (N = 50, J = the cores by default)\n");
      return 2;
    }
    *target = static_cast<int>(value);
  }
  // 25 m, 15 t/m, f1 = 4 Hz (EI = m (2 L^2 f1 / pi)^2): a ballasted prestressed concrete span.
  const double L = 25, m = 15000, EI = m * std::pow(2 * L * L * 4.0 / std::numbers::pi, 2), E = 3.5e10;
  std::string deck = "<trestle version=\"1\"><model dimension=\"2\"><material id=\"c\" E=\"" + std::to_string(E) +
                     "\" nu=\"0.2\" density=\"" + std::to_string(m) + "\"/><section id=\"s\" A=\"1\" Iy=\"" +
                     std::to_string(EI / E) + "\"/>";
  for (int i = 0; i <= n_elements; ++i)
    deck += "<node id=\"" + std::to_string(i) + "\" x=\"" + std::to_string(L * i / n_elements) + "\"/>";
  for (int i = 0; i < n_elements; ++i)
    deck += "<beam2d id=\"e" + std::to_string(i) + "\" n1=\"" + std::to_string(i) + "\" n2=\"" + std::to_string(i + 1) +
            "\" material=\"c\" section=\"s\"/>";
  deck += "<fix node=\"0\" dofs=\"ux uz\"/><fix node=\"" + std::to_string(n_elements) + "\" dofs=\"uz\"/></model>";
  deck += "<analysis><rail_check from=\"0\" to=\"" + std::to_string(n_elements) +
          "\" bridge=\"prestressed_concrete\" track=\"ballasted\" v_min_kmh=\"100\" v_max_kmh=\"420\" dv_kmh=\"1\" "
          "fine_dv_kmh=\"0\"/></analysis></trestle>";
  Registries reg;
  register_core_items(reg);
  register_elements(reg);
  rail::register_rail(reg);
  const auto t0 = std::chrono::steady_clock::now();
  const Deck d = read_deck_text("bench_rail.xml", deck, reg);
  const DofMap map(*d.model);
  const rail::RailCheckResult r = rail::run_rail_check(*d.model, map, *d.model->find_extension<rail::RailCheckSpec>(), jobs);
  const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("bench_rail: %d elements, %zu modes up to %.1f Hz, %ld passages on %d threads\n", n_elements, r.mode_hz.size(),
              r.cutoff_hz, r.runs, jobs);
  std::printf("  sweep %.3f s (%.0f passages/s), total with deck and modes %.3f s\n", r.seconds, r.runs / r.seconds, total);
  const auto& c = r.trains[r.critical];
  std::printf("  critical %s at %.0f km/h: %.3f m/s^2\n", c.train.id.c_str(), 3.6 * c.peaks[c.max_acceleration].speed,
              c.peaks[c.max_acceleration].acceleration);
  return 0;
}
