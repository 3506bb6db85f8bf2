#include "io/vtk/mode_shape_files.hpp"

#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIntArray.h>
#include <vtkPointData.h>

#include <cmath>
#include <filesystem>
#include <numbers>

#include "io/vtk/pvd_collection.hpp"
#include "io/vtk/structure_grid.hpp"

namespace trestle {

namespace {

double model_size(const Model& model) {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = -lo;
  for (const Node& n : model.nodes())
    for (int c = 0; c < 3; ++c) lo[c] = std::min(lo[c], n.x[c]), hi[c] = std::max(hi[c], n.x[c]);
  return model.nodes().empty() ? 1.0 : std::max((hi - lo).maxCoeff(), 1e-9);
}

double largest_translation(const DofMap& map, const Eigen::VectorXd& shape) {
  double m = 0;
  for (std::size_t eq = 0; eq < map.n_free(); ++eq)
    if (!is_rotation(map.free_dof(eq).dof)) m = std::max(m, std::abs(shape[static_cast<Eigen::Index>(eq)]));
  return m;
}

}  // namespace

std::vector<std::string> write_mode_shape_files(const std::string& dir, const Model& model, const DofMap& map,
                                                const ModalResult& result) {
  std::filesystem::create_directories(dir);
  StructureGrid grid(model, map);
  auto freq = vtkSmartPointer<vtkDoubleArray>::New();
  freq->SetName("frequency_hz");
  for (Eigen::Index k = 0; k < result.n_modes(); ++k) {
    const Eigen::VectorXd shape = result.shapes.col(k);
    grid.set_node_vectors("mode_" + std::to_string(k + 1), [&](int eq) { return shape[eq]; }, true);
    freq->InsertNextValue(result.frequency_hz(k));
  }
  grid.structure()->GetFieldData()->AddArray(freq);
  const std::string modes = dir + "/modes.vtu";
  write_vtk_xml(grid.structure(), modes);

  // The animation: a fresh grid with one displacement array, a phase of one mode a frame.
  StructureGrid frame(model, map);
  auto scale_array = vtkSmartPointer<vtkDoubleArray>::New();
  scale_array->SetName("shape_scale");  // displacement = shape_scale * sin(phase) * mass-normalised shape
  scale_array->SetNumberOfTuples(1);
  // Which mode a frame shows, for a label: mode (from 1) and frequency_hz.
  auto mode_array = vtkSmartPointer<vtkIntArray>::New();
  mode_array->SetName("mode");
  mode_array->SetNumberOfTuples(1);
  auto frequency_array = vtkSmartPointer<vtkDoubleArray>::New();
  frequency_array->SetName("frequency_hz");
  frequency_array->SetNumberOfTuples(1);
  std::vector<PvdSeries> surfaces;
  std::vector<vtkDataSet*> frame_data{frame.structure()};
  for (const auto& [id, surface] : frame.surfaces()) {
    surfaces.emplace_back(dir, "modes_deck_" + id, "vtu");
    frame_data.push_back(surface);
  }
  for (vtkDataSet* data : frame_data)
    for (vtkAbstractArray* a : std::initializer_list<vtkAbstractArray*>{scale_array, mode_array, frequency_array})
      data->GetFieldData()->AddArray(a);
  PvdSeries animation(dir, "modes_animation", "vtu");
  const double size = model_size(model);
  for (Eigen::Index k = 0; k < result.n_modes(); ++k) {
    const Eigen::VectorXd shape = result.shapes.col(k);
    const double peak = largest_translation(map, shape);
    const double scale = peak > 0 ? 0.05 * size / peak : 1.0;
    scale_array->SetValue(0, scale);
    mode_array->SetValue(0, static_cast<int>(k + 1));
    frequency_array->SetValue(0, result.frequency_hz(k));
    for (int j = 0; j < mode_animation_frames; ++j) {
      const double phase = 2 * std::numbers::pi * j / mode_animation_frames;
      const double s = scale * std::sin(phase);
      const double t = static_cast<double>(k + 1) + static_cast<double>(j) / mode_animation_frames;
      frame.set_node_vectors("displacement", [&](int eq) { return s * shape[eq]; }, true);
      frame.update_surfaces();
      animation.write(frame.structure(), t);
      for (std::size_t g = 0; g < surfaces.size(); ++g) surfaces[g].write(frame.surfaces()[g].second, t);
    }
  }
  std::vector<std::string> paths{modes, animation.write_collection()};
  for (const auto& series : surfaces) paths.push_back(series.write_collection());
  return paths;
}

}  // namespace trestle
