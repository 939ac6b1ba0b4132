# Benchmarks (Google Benchmark): `agewalk-bench` (engine and analysis), run by `make bench`. Not tests.
find_package(benchmark REQUIRED)
find_package(Threads REQUIRED)
# The naive reference walker the engine's throughput is compared with, built -O2 as a first implementation
# would be (the same compiler; the project's Release flags are -O3).
add_library(agewalk_naive_reference STATIC naive_reference.cpp)
target_include_directories(agewalk_naive_reference PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(agewalk_naive_reference PUBLIC glm::glm PRIVATE agewalk_warnings)
target_compile_options(agewalk_naive_reference PRIVATE -O2)
target_compile_definitions(agewalk_naive_reference PUBLIC GLM_FORCE_XYZW_ONLY)

add_executable(agewalk-bench bench_walker.cpp bench_analysis.cpp)
target_link_libraries(agewalk-bench PRIVATE agewalk_analysis agewalk_naive_reference benchmark::benchmark Threads::Threads
                      agewalk_warnings)

# Rendering and export: `agewalk-bench-render`, run under xvfb-run by `make bench`.
add_executable(agewalk-bench-render bench_render.cpp)
target_link_libraries(agewalk-bench-render PRIVATE agewalk_viz benchmark::benchmark agewalk_warnings)
target_compile_definitions(agewalk-bench-render PRIVATE AGEWALK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
vtk_module_autoinit(TARGETS agewalk-bench-render MODULES ${AGEWALK_VTK})
