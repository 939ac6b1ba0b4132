# Benchmarks (Google Benchmark): `agewalk-bench`, run by `make bench`. Not tests.
find_package(benchmark REQUIRED)
find_package(Threads REQUIRED)
add_executable(agewalk-bench bench_walker.cpp)
target_link_libraries(agewalk-bench PRIVATE agewalk_engine benchmark::benchmark Threads::Threads agewalk_warnings)
