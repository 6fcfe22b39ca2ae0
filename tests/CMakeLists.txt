include(GoogleTest)

# Unit tests of library pieces: tests/unit/<concern>/*.cpp, one executable.
file(GLOB_RECURSE ISPH_UNIT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*.cpp)
add_executable(unitTests ${ISPH_UNIT_TESTS})
target_link_libraries(unitTests PRIVATE ISPH GTest::gtest GTest::gtest_main)
target_include_directories(unitTests PRIVATE ${PROJECT_SOURCE_DIR}/bench) # SpeedVsError.hpp
target_compile_definitions(unitTests PRIVATE
    ISPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    ISPH_TEST_INPUTS="${CMAKE_CURRENT_SOURCE_DIR}/inputs"
    ISPH_BINARY_DIR="${CMAKE_BINARY_DIR}")
gtest_discover_tests(unitTests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)

# Tutorial-based tests: they run the applications on (coarsened) tutorial cases.
file(GLOB_RECURSE ISPH_VERIFICATION_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/verification/*.cpp)
if(ISPH_VERIFICATION_TESTS)
    add_executable(verificationTests ${ISPH_VERIFICATION_TESTS})
    target_link_libraries(verificationTests PRIVATE ISPH GTest::gtest GTest::gtest_main)
    target_include_directories(verificationTests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
    target_compile_definitions(verificationTests PRIVATE
        ISPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
        ISPH_BINARY_DIR="${CMAKE_BINARY_DIR}")
    add_dependencies(verificationTests blockParticles ispHMudFoam isphDictionary waveProbes massTransport
                     waveMudTheory particleSnapshot)
    # One thread per solver run: ctest runs two tests at a time on the 2-core machines.
    gtest_discover_tests(verificationTests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS verification TIMEOUT 900
                         ENVIRONMENT "OMP_NUM_THREADS=1")
endif()
