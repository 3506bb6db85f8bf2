add_library(trestle_core SHARED
  assembled_matrices.cpp assembly.cpp core_items.cpp dof.cpp load_items.cpp dof_map.cpp element.cpp errors.cpp input_limits.cpp integrator_preset.cpp integrator_presets.cpp interrupt.cpp lane.cpp model.cpp moving_load.cpp parameter.cpp plugin_loader.cpp
  time_function.cpp transient_loads.cpp)
add_library(trestle::core ALIAS trestle_core)
target_include_directories(trestle_core PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(trestle_core PUBLIC Eigen3::Eigen PRIVATE ${CMAKE_DL_LIBS} trestle_warnings)
