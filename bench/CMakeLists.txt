# Benchmarks (not tests: speed is measured here, never asserted).
add_executable(damBreakBench damBreakBench.cpp)
target_link_libraries(damBreakBench PRIVATE ISPH)
target_compile_definitions(damBreakBench PRIVATE ISPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
