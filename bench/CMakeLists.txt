add_executable(bench_kernel bench_kernel.cpp)
target_link_libraries(bench_kernel PRIVATE trestle::elements trestle::solvers trestle_warnings)
