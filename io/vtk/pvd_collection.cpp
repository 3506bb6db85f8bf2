#include "io/vtk/pvd_collection.hpp"

#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLPolyDataWriter.h>
#include <vtkXMLUnstructuredGridWriter.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <pugixml.hpp>
#include <stdexcept>

#include "core/errors.hpp"
#include "io/atomic_file.hpp"

namespace trestle {

namespace {
template <class Writer>
void write_with(vtkDataObject* data, const std::string& path) {
  auto w = vtkSmartPointer<Writer>::New();
  w->SetInputData(data);
  w->SetDataModeToAppended();
  w->EncodeAppendedDataOff();  // raw binary: smaller and faster than base64
  w->SetCompressorTypeToLZ4();  // ParaView reads it; several times faster to write than zlib
  // Into memory first: writing the file directly costs a seek and a write per array, which
  // took most of the time; one write of the whole file does not.
  w->WriteToOutputStringOn();
  if (w->Write() != 1) throw OutputError("cannot write the VTK file '" + path + "'");
  const std::string bytes = w->GetOutputString();
  AtomicFile out(path);
  out.stream().write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  out.commit();
}
}  // namespace

void write_vtk_xml(vtkDataObject* data, const std::string& path) {
  if (vtkUnstructuredGrid::SafeDownCast(data)) write_with<vtkXMLUnstructuredGridWriter>(data, path);
  else if (vtkPolyData::SafeDownCast(data)) write_with<vtkXMLPolyDataWriter>(data, path);
  else throw std::logic_error("write_vtk_xml: only unstructured grids and poly data are written");
}

PvdSeries::PvdSeries(std::string dir, std::string name, std::string extension)
    : dir_(std::move(dir)), name_(std::move(name)), extension_(std::move(extension)) {
  // The files are small: VTK's threads (its range computations) would cost more than they
  // save, and they would compete with the solver for the cores.
  // (vtkSMPTools.h does not compile as C++20 in VTK 9.1: its backend is chosen by the
  // variable it reads when first used, unless the user has set it.)
  setenv("VTK_SMP_BACKEND_IN_USE", "Sequential", 0);
  std::filesystem::create_directories(std::filesystem::path(dir_) / name_);
}

void PvdSeries::write(vtkDataObject* data, double t) {
  char file[64];
  std::snprintf(file, sizeof file, "_%06zu.", entries_.size());
  const std::string relative = name_ + "/" + name_ + file + extension_;
  write_vtk_xml(data, dir_ + "/" + relative);
  entries_.emplace_back(t, relative);
  // The collection follows the frames, so that a run that is killed leaves none unlisted:
  // after every frame of the first 256 (the default schedule writes at most 250), then
  // whenever a 64th of the frames is unlisted, which keeps the rewriting linear in the frames.
  const std::size_t n = entries_.size();
  if (n <= 256 || n - listed_ >= n / 64) write_collection();
}

std::string PvdSeries::write_collection() const {
  pugi::xml_document doc;
  auto root = doc.append_child("VTKFile");
  root.append_attribute("type") = "Collection";
  root.append_attribute("version") = "0.1";
  root.append_attribute("byte_order") = "LittleEndian";
  auto collection = root.append_child("Collection");
  for (const auto& [t, file] : entries_) {
    auto d = collection.append_child("DataSet");
    d.append_attribute("timestep") = t;
    d.append_attribute("part") = 0;
    d.append_attribute("file") = file.c_str();
  }
  const std::string path = dir_ + "/" + name_ + ".pvd";
  save_xml_file(doc, path);
  listed_ = entries_.size();
  return path;
}

bool FrameSchedule::due(long step, double t) const {
  const double tol = 1e-9 * std::max(1.0, std::abs(t));
  return step % every == 0 && t >= t_start - tol && t <= t_end + tol;
}

}  // namespace trestle
