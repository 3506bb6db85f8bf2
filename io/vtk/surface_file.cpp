#include "io/vtk/surface_file.hpp"

#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include "io/vtk/pvd_collection.hpp"

namespace trestle {

void write_surface_file(const std::string& path, const std::vector<double>& x, const std::vector<double>& y, double z,
                        const std::vector<std::string>& names, const std::vector<std::vector<std::vector<double>>>& values) {
  const auto nx = static_cast<vtkIdType>(x.size()), ny = static_cast<vtkIdType>(y.size());
  auto points = vtkSmartPointer<vtkPoints>::New();
  for (vtkIdType j = 0; j < ny; ++j)
    for (vtkIdType i = 0; i < nx; ++i) points->InsertNextPoint(x[static_cast<std::size_t>(i)], y[static_cast<std::size_t>(j)], z);
  auto quads = vtkSmartPointer<vtkCellArray>::New();
  for (vtkIdType j = 0; j + 1 < ny; ++j)
    for (vtkIdType i = 0; i + 1 < nx; ++i) {
      const vtkIdType q[4] = {j * nx + i, j * nx + i + 1, (j + 1) * nx + i + 1, (j + 1) * nx + i};
      quads->InsertNextCell(4, q);
    }
  auto data = vtkSmartPointer<vtkPolyData>::New();
  data->SetPoints(points);
  data->SetPolys(quads);
  for (std::size_t k = 0; k < names.size(); ++k) {
    auto a = vtkSmartPointer<vtkDoubleArray>::New();
    a->SetName(names[k].c_str());
    a->SetNumberOfValues(nx * ny);
    for (vtkIdType j = 0; j < ny; ++j)
      for (vtkIdType i = 0; i < nx; ++i)
        a->SetValue(j * nx + i, values[static_cast<std::size_t>(j)][static_cast<std::size_t>(i)][k]);
    data->GetPointData()->AddArray(a);
  }
  write_vtk_xml(data, path);
}

}  // namespace trestle
