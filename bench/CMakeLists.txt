find_package(benchmark REQUIRED)

add_executable(core_bench core_bench.cpp)
target_link_libraries(core_bench PRIVATE apfield::core benchmark::benchmark apfield::warnings
                                         apfield::determinism)

add_executable(figure_bench figure_bench.cpp)
target_link_libraries(figure_bench PRIVATE apfield::report benchmark::benchmark apfield::warnings)
target_compile_definitions(figure_bench PRIVATE APFIELD_BENCH_DIR="${CMAKE_CURRENT_SOURCE_DIR}")

add_executable(batch_bench batch_bench.cpp)
target_link_libraries(batch_bench PRIVATE apfield::core benchmark::benchmark apfield::warnings)

add_executable(map_bench map_bench.cpp)
target_link_libraries(map_bench PRIVATE apfield::core apfield::io benchmark::benchmark
                                        apfield::warnings)
target_compile_definitions(map_bench PRIVATE
                           APFIELD_BENCH_MAP_DIR="${PROJECT_SOURCE_DIR}/figures/maps")
