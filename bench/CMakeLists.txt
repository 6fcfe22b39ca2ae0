# Benchmarks (not tests: speed is measured here, never asserted). Each runs the suite's
# applications on copies of the tutorials (tests/support/TutorialCase.hpp).
function(isph_benchmark name)
    add_executable(${name} ${name}.cpp)
    target_link_libraries(${name} PRIVATE ISPH)
    target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
    target_compile_definitions(${name} PRIVATE
        ISPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
        ISPH_BINARY_DIR="${CMAKE_BINARY_DIR}")
    add_dependencies(${name} blockParticles ispHMudFoam)
endfunction()

isph_benchmark(damBreakBench)           # particle-steps/s, two pressure solvers
isph_benchmark(damBreakTimeToSolution)  # wall time to T = 8.86 and the front error
isph_benchmark(standingWaveAnalysis)     # period, decay and energy of the standing-wave tutorial
isph_benchmark(latticeStiffness)        # the pressure gradient's lattice stiffness per kernel and h/dp
isph_benchmark(speedVsError)            # error against wall time of the verification cases
isph_benchmark(stability)               # hard cases run long, judged by checks fixed beforehand
