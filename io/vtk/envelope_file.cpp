#include "io/vtk/envelope_file.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "io/vtk/pvd_collection.hpp"
#include "io/vtk/structure_grid.hpp"

namespace trestle {

EnvelopeFile::EnvelopeFile(const Model& model, const DofMap& map, std::string dir)
    : model_(model), map_(map), dir_(std::move(dir)) {
  for (std::size_t eq = 0; eq < map.n_free(); ++eq)
    if (!is_rotation(map.free_dof(eq).dof)) translations_.push_back(static_cast<int>(eq));
  max_.assign(map.n_free(), -1e300);
  min_.assign(map.n_free(), 1e300);
  peak_acceleration_.assign(map.n_free(), 0.0);
}

void EnvelopeFile::observe(const ResponseView& r) {
  for (const int eq : translations_) {
    const double u = r.displacement(eq);
    max_[eq] = std::max(max_[eq], u);
    min_[eq] = std::min(min_[eq], u);
    peak_acceleration_[eq] = std::max(peak_acceleration_[eq], std::abs(r.acceleration(eq)));
  }
  ++steps_;
}

std::vector<std::string> EnvelopeFile::write() const {
  std::filesystem::create_directories(dir_);
  StructureGrid grid(model_, map_);
  // Before the first step there is no envelope: zeros rather than the +-1e300 sentinels.
  auto seen = [this](const std::vector<double>& v) { return [this, p = &v](int eq) { return steps_ > 0 ? (*p)[eq] : 0.0; }; };
  grid.set_node_vectors("displacement_max", seen(max_), false);
  grid.set_node_vectors("displacement_min", seen(min_), false);
  grid.set_node_vectors("acceleration_peak", seen(peak_acceleration_), false);
  grid.update_surfaces();
  std::vector<std::string> paths{dir_ + "/envelope.vtu"};
  write_vtk_xml(grid.structure(), paths.back());
  for (const auto& [id, surface] : grid.surfaces()) {
    paths.push_back(dir_ + "/envelope_deck_" + id + ".vtu");
    write_vtk_xml(surface, paths.back());
  }
  return paths;
}

}  // namespace trestle
