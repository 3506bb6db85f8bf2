# io reads decks (core only) and writes results; the result writers know the solvers' result types.
add_library(trestle_io SHARED analysis.cpp atomic_file.cpp csv_writer.cpp deck_reader.cpp deck_schema.cpp integrator_attributes.cpp complete_run.cpp output_writer.cpp recorders.cpp reports.cpp result_files.cpp result_set.cpp run_folder.cpp schema_doc.cpp
  progress_meter.cpp source_text.cpp study.cpp study_sampling.cpp study_schema.cpp study_statistics.cpp study_values_check.cpp svg_plot.cpp
  transient_setup.cpp)
add_library(trestle::io ALIAS trestle_io)
target_link_libraries(trestle_io PUBLIC trestle::core trestle::solvers PRIVATE pugixml::pugixml trestle_warnings)

# ParaView output (VTK XML files and .pvd collections), kept apart so that VTK stays out of
# the deck reader.
add_library(trestle_vtk SHARED vtk/envelope_file.cpp vtk/mode_shape_files.cpp vtk/pvd_collection.cpp vtk/structure_grid.cpp vtk/structure_series.cpp
  vtk/surface_file.cpp transient_analysis.cpp result_writers.cpp)
add_library(trestle::vtk ALIAS trestle_vtk)
target_link_libraries(trestle_vtk PUBLIC trestle::io VTK::CommonCore VTK::CommonDataModel
                      PRIVATE VTK::IOXML pugixml::pugixml trestle_warnings)
