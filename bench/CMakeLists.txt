# Benchmarks (not tests: speed is measured here, never asserted).
add_executable(damBreakBench damBreakBench.cpp)
target_link_libraries(damBreakBench PRIVATE ISPH)
target_include_directories(damBreakBench PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_compile_definitions(damBreakBench PRIVATE
    ISPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    ISPH_BINARY_DIR="${CMAKE_BINARY_DIR}")
add_dependencies(damBreakBench blockParticles)

# Time to solution of the dam break (see the file's header).
add_executable(damBreakTimeToSolution damBreakTimeToSolution.cpp)
target_link_libraries(damBreakTimeToSolution PRIVATE ISPH)
target_include_directories(damBreakTimeToSolution PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_compile_definitions(damBreakTimeToSolution PRIVATE
    ISPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    ISPH_BINARY_DIR="${CMAKE_BINARY_DIR}")
add_dependencies(damBreakTimeToSolution blockParticles ispHMudFoam)
