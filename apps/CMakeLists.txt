add_executable(trestle trestle/main.cpp trestle/reports.cpp trestle/transient_command.cpp)
target_link_libraries(trestle PRIVATE trestle::elements trestle::io trestle::solvers CLI11::CLI11 trestle_warnings)
