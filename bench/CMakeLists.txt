add_executable(bench_kernel bench_kernel.cpp)
target_link_libraries(bench_kernel PRIVATE trestle::elements trestle::solvers trestle_warnings)
add_executable(bench_transient bench_transient.cpp)
target_link_libraries(bench_transient PRIVATE trestle::elements trestle::solvers trestle_warnings)
