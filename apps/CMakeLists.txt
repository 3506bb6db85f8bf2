add_executable(trestle trestle/main.cpp trestle/reports.cpp trestle/run_command.cpp trestle/transient_command.cpp)
target_link_libraries(trestle PRIVATE trestle::elements trestle::io trestle::solvers trestle::vbi CLI11::CLI11 trestle_warnings)
