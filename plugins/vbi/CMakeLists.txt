# The vehicle-bridge interaction plugin: vehicles from data, moving contact, road roughness,
# iterative and monolithic coupling. Registers its deck items with register_vbi().
add_library(trestle_vbi SHARED
  bilinear_quarter_car.cpp
  bridge_dafs.cpp
  coupled_solver.cpp
  bridge_subsystem.cpp
  coupling_scheme.cpp
  deck_passage.cpp
  direct_bridge.cpp
  harmonic_samples.cpp
  influence.cpp
  influence_command.cpp
  influence_items.cpp
  iterative_coupling.cpp
  modal_bridge.cpp
  modal_operator.cpp
  monolithic_coupling.cpp
  nonlinear_vehicle.cpp
  peak_window.cpp
  program_items.cpp
  rail_irregularity.cpp
  rail_items.cpp
  rail_vehicle.cpp
  relaxation.cpp
  road_items.cpp
  roughness.cpp
  run_names.cpp
  shared_bridge.cpp
  speed_profile.cpp
  static_crawls.cpp
  static_responses.cpp
  static_vehicles.cpp
  time_step_check.cpp
  vbi_analysis.cpp
  vbi_items.cpp
  vbi_results.cpp
  vehicle.cpp
  vehicle_newton.cpp
  vehicle_series.cpp
  vehicle_subsystem.cpp
  vehicle_type_items.cpp)
add_library(trestle::vbi ALIAS trestle_vbi)
# The vehicles' ParaView files use trestle::vtk inside; no VTK type is in the plugin's headers,
# so a plugin built on trestle::vbi needs no VTK. Its command (influence) is built with CLI11.
target_link_libraries(trestle_vbi PUBLIC trestle::core trestle::solvers trestle::io PRIVATE trestle::vtk CLI11::CLI11 trestle_warnings)
