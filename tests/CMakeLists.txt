include(Catch)

# Catch2's main(), compiled once for all test programs.
add_library(trestle_test_main OBJECT test_main.cpp)
target_link_libraries(trestle_test_main PUBLIC Catch2::Catch2)

function(trestle_test name)
  add_executable(${name} ${name}.cpp $<TARGET_OBJECTS:trestle_test_main>)
  target_link_libraries(${name} PRIVATE Catch2::Catch2 trestle::elements trestle::solvers trestle::io trestle_warnings)
  target_compile_definitions(${name} PRIVATE TRESTLE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  # --warn NoTests: a test name that matches nothing (a ";" in it splits it in two) fails.
  catch_discover_tests(${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} TEST_PREFIX "${name}: " EXTRA_ARGS --warn NoTests)
endfunction()

trestle_test(test_beam_elements)
trestle_test(test_simple_models)
trestle_test(test_grillage)
trestle_test(test_deck_errors)
trestle_test(test_solvers)
trestle_test(test_examples)
target_link_libraries(test_examples PRIVATE trestle::vbi)
trestle_test(test_time_integration)
trestle_test(test_integrator_presets)
trestle_test(test_moving_loads)
trestle_test(test_excited_equations)
trestle_test(test_transient_decks)
trestle_test(test_vbi)
target_link_libraries(test_vbi PRIVATE trestle::vbi)
trestle_test(test_modal_bridge)
target_link_libraries(test_modal_bridge PRIVATE trestle::vbi)
trestle_test(test_coupling_schemes)
target_link_libraries(test_coupling_schemes PRIVATE trestle::vbi)
trestle_test(test_sprung_mass)
target_link_libraries(test_sprung_mass PRIVATE trestle::vbi)
trestle_test(test_nonlinear_vehicle)
target_link_libraries(test_nonlinear_vehicle PRIVATE trestle::vbi)
trestle_test(test_influence)
target_link_libraries(test_influence PRIVATE trestle::vbi)
trestle_test(test_run_results)
target_link_libraries(test_run_results PRIVATE trestle::vbi)
trestle_test(test_member_span_loads)
target_link_libraries(test_member_span_loads PRIVATE trestle::vbi)
trestle_test(test_rail_vehicles)
target_link_libraries(test_rail_vehicles PRIVATE trestle::vbi)
trestle_test(test_rail_irregularity)
target_link_libraries(test_rail_irregularity PRIVATE trestle::vbi)
trestle_test(test_rail_track)
target_link_libraries(test_rail_track PRIVATE trestle::vbi)
trestle_test(test_roughness)
trestle_test(test_robustness)
trestle_test(test_run_folder)
trestle_test(test_input_bounds)
trestle_test(test_study_sampling)
target_link_libraries(test_study_sampling PRIVATE trestle::vbi)
target_link_libraries(test_input_bounds PRIVATE trestle::vbi)
target_link_libraries(test_roughness PRIVATE trestle::vbi)
trestle_test(test_road_samples)
target_link_libraries(test_road_samples PRIVATE trestle::vbi)
trestle_test(test_coupling_stop)
target_link_libraries(test_coupling_stop PRIVATE trestle::vbi)
trestle_test(test_rail)
target_link_libraries(test_rail PRIVATE trestle::rail)

# The committed deck reference must equal what the program generates.
add_test(NAME "deck reference is current"
         COMMAND ${CMAKE_COMMAND} -DTRESTLE=$<TARGET_FILE:trestle>
                 -DCOMMITTED=${PROJECT_SOURCE_DIR}/docs/deck-reference.md
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_deck_reference.cmake)
# The command-line program: exit codes and one-line errors.
add_test(NAME "cli reports bad input in one line"
         COMMAND ${CMAKE_COMMAND} -DTRESTLE=$<TARGET_FILE:trestle> -DSOURCE=${PROJECT_SOURCE_DIR}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_cli.cmake)

# The program names no plugin: its sources include nothing under plugins/.
add_test(NAME "the trestle program includes no plugin header"
         COMMAND ${CMAKE_COMMAND} -DSOURCE=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_app_includes.cmake)

# trestle --root: confinement of includes, vehicle files, profiles and a study's deck.
add_test(NAME "with --root, files outside it are refused"
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_root.sh $<TARGET_FILE:trestle> ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/root)

# The plugin loader, against tiny plugins: one well-formed, one clashing with it, one built for
# another ABI version, one without entry points.
foreach(plugin marker_plugin clashing_plugin wrong_abi_plugin no_entry_plugin)
  add_library(test_${plugin} MODULE plugins/${plugin}.cpp)
  target_link_libraries(test_${plugin} PRIVATE trestle::core trestle_warnings)
endforeach()
trestle_test(test_plugins)
target_compile_definitions(test_plugins PRIVATE
  MARKER_PLUGIN="$<TARGET_FILE:test_marker_plugin>" CLASHING_PLUGIN="$<TARGET_FILE:test_clashing_plugin>"
  WRONG_ABI_PLUGIN="$<TARGET_FILE:test_wrong_abi_plugin>" NO_ENTRY_PLUGIN="$<TARGET_FILE:test_no_entry_plugin>")
add_dependencies(test_plugins test_marker_plugin test_clashing_plugin test_wrong_abi_plugin test_no_entry_plugin)
trestle_test(test_paraview)
target_link_libraries(test_paraview PRIVATE trestle::vbi trestle::vtk VTK::IOXML pugixml::pugixml)
# The ParaView script, headless on a display of its own; fails where pvbatch is missing.
if(TRESTLE_PARAVIEW_TESTS)
  add_test(NAME "paraview script renders a run"
           COMMAND ${CMAKE_COMMAND} -DTRESTLE=$<TARGET_FILE:trestle> -DSOURCE=${PROJECT_SOURCE_DIR}
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_paraview_script.cmake)
endif()
# The seed paper's conclusions on Trestle's results, through the study runner of the program.
trestle_test(test_seed_lab)
target_sources(test_seed_lab PRIVATE ${PROJECT_SOURCE_DIR}/apps/trestle/study_runner.cpp
  ${PROJECT_SOURCE_DIR}/apps/trestle/study_results.cpp ${PROJECT_SOURCE_DIR}/apps/trestle/study_tables.cpp)
target_link_libraries(test_seed_lab PRIVATE trestle::vbi)
target_link_libraries(test_seed_lab PRIVATE trestle::vtk)  # the kernel's analysis (io/transient_analysis.hpp)
# examples/monte-carlo/, a few samples of each study.
trestle_test(test_monte_carlo)
target_sources(test_monte_carlo PRIVATE ${PROJECT_SOURCE_DIR}/apps/trestle/study_runner.cpp
  ${PROJECT_SOURCE_DIR}/apps/trestle/study_results.cpp ${PROJECT_SOURCE_DIR}/apps/trestle/study_tables.cpp)
target_link_libraries(test_monte_carlo PRIVATE trestle::vbi)
target_link_libraries(test_monte_carlo PRIVATE trestle::vtk)  # the kernel's analysis (io/transient_analysis.hpp)
# The files that keep a study's case outcomes for --resume.
trestle_test(test_study_resume)
target_sources(test_study_resume PRIVATE ${PROJECT_SOURCE_DIR}/apps/trestle/study_resume.cpp
               ${PROJECT_SOURCE_DIR}/apps/trestle/study_runner.cpp ${PROJECT_SOURCE_DIR}/apps/trestle/study_results.cpp)
target_link_libraries(test_study_resume PRIVATE trestle::vbi)
target_link_libraries(test_study_resume PRIVATE trestle::vtk)  # the kernel's analysis (io/transient_analysis.hpp)
# trestle study on threads and on MPI ranks: identical tables, a failing case, SIGTERM to one
# rank, SIGINT, --resume. Needs the MPI build (scripts/setup.sh installs Open MPI).
if(TRESTLE_HAVE_MPI)
  add_test(NAME "studies on threads and on MPI ranks write identical tables, and resume"
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_study_ranks.sh $<TARGET_FILE:trestle> ${PROJECT_SOURCE_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/study_ranks ${MPIEXEC_EXECUTABLE})
endif()
# One bridge operator shared by a study's crossings and threads.
# The DAF's static crawl by position, and the crawls a study's cases share.
trestle_test(test_static_crawls)
target_link_libraries(test_static_crawls PRIVATE trestle::vbi)
trestle_test(test_shared_bridge)
target_sources(test_shared_bridge PRIVATE ${PROJECT_SOURCE_DIR}/apps/trestle/study_runner.cpp
  ${PROJECT_SOURCE_DIR}/apps/trestle/study_results.cpp ${PROJECT_SOURCE_DIR}/apps/trestle/study_tables.cpp)
target_link_libraries(test_shared_bridge PRIVATE trestle::vbi)
target_link_libraries(test_shared_bridge PRIVATE trestle::vtk)  # the kernel's analysis (io/transient_analysis.hpp)
# Same deck and seed, byte-identical files (the wall time aside).
add_test(NAME "two runs of a rough-road crossing write identical files"
         COMMAND ${CMAKE_COMMAND} -DTRESTLE=$<TARGET_FILE:trestle> -DSOURCE=${PROJECT_SOURCE_DIR}
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/reproducible -P ${CMAKE_CURRENT_SOURCE_DIR}/check_reproducible.cmake)
# A long trestle transient run stopped by SIGINT and SIGTERM: exit status, summary, whole CSV rows.
add_test(NAME "an interrupted run writes what it has and exits 130 or 143"
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_interrupt.sh $<TARGET_FILE:trestle> ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/interrupt)
add_test(NAME "the committed seed-lab report is what the code makes now"
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_seed_lab_report.sh $<TARGET_FILE:trestle> ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/seed_lab_report)
add_test(NAME "a signal while a deck is read or built ends the process at once"
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_interrupt_reading.sh $<TARGET_FILE:trestle>
                 ${CMAKE_CURRENT_BINARY_DIR}/interrupt_reading)
# The output folder: concurrent runs refused, a killed rerun, a signal during the final writes,
# a second SIGINT; and a disk that fills (a tmpfs in a mount namespace, skipped without root).
add_test(NAME "an output folder holds one run, marked complete or partial"
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_output_folder.sh $<TARGET_FILE:trestle>
                 ${CMAKE_CURRENT_BINARY_DIR}/output_folder)
add_test(NAME "a full disk stops the run and keeps the histories and the summary"
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_full_disk.sh $<TARGET_FILE:trestle> ${CMAKE_CURRENT_BINARY_DIR}/full_disk)
set_tests_properties("a full disk stops the run and keeps the histories and the summary" PROPERTIES SKIP_REGULAR_EXPRESSION "skipped:")
trestle_test(test_output_writers)
target_link_libraries(test_output_writers PRIVATE trestle::vbi)
trestle_test(test_schema_binding)
target_link_libraries(test_schema_binding PRIVATE trestle::vbi)
# The analysis pipeline: the deck's analysis, and a study case's files from its writers.
trestle_test(test_analysis)
target_sources(test_analysis PRIVATE ${PROJECT_SOURCE_DIR}/apps/trestle/study_runner.cpp
  ${PROJECT_SOURCE_DIR}/apps/trestle/study_results.cpp)
target_link_libraries(test_analysis PRIVATE trestle::vbi trestle::vtk)
# The files of static and modal from their registered result writers.
trestle_test(test_result_writers)
target_sources(test_result_writers PRIVATE ${PROJECT_SOURCE_DIR}/apps/trestle/static_command.cpp
  ${PROJECT_SOURCE_DIR}/apps/trestle/modal_command.cpp ${PROJECT_SOURCE_DIR}/apps/trestle/paraview_options.cpp)
target_link_libraries(test_result_writers PRIVATE trestle::vtk)
