include(GoogleTest)

# Unit tests of library pieces: tests/unit/<concern>/*.cpp, one executable.
file(GLOB_RECURSE ISPH_UNIT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*.cpp)
add_executable(unitTests ${ISPH_UNIT_TESTS})
target_link_libraries(unitTests PRIVATE ISPH GTest::gtest GTest::gtest_main)
target_include_directories(unitTests PRIVATE ${PROJECT_SOURCE_DIR}/bench # SpeedVsError.hpp, BenchSupport.hpp
                           ${CMAKE_CURRENT_SOURCE_DIR}/support)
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

# The fuzz targets' entry points (fuzz/*Entry.cpp) without libFuzzer: every input of the
# regression corpus fuzz/regression/<target>/ (minimised inputs that once crashed a fuzzer)
# and of the seed corpora is run through the same code as under the fuzzer; a crash, an abort
# or an exception other than FatalError fails the test. The particle-file regression inputs
# must be refused (FatalError), the seeds (tutorials' dictionaries, particle files) accepted.
add_executable(fuzzReplay ${PROJECT_SOURCE_DIR}/fuzz/replay.cpp ${PROJECT_SOURCE_DIR}/fuzz/DictionaryEntry.cpp
                          ${PROJECT_SOURCE_DIR}/fuzz/ParticleFileEntry.cpp)
target_link_libraries(fuzzReplay PRIVATE ISPH)
file(GLOB ISPH_TUTORIAL_DICTIONARY_FOLDERS LIST_DIRECTORIES true ${PROJECT_SOURCE_DIR}/tutorials/*/*/system
     ${PROJECT_SOURCE_DIR}/tutorials/*/*/constant)
add_test(NAME fuzzReplay.dictionary.regression
         COMMAND fuzzReplay dictionary ${PROJECT_SOURCE_DIR}/fuzz/regression/dictionary)
add_test(NAME fuzzReplay.dictionary.tutorialSeeds
         COMMAND fuzzReplay dictionary --accepted ${ISPH_TUTORIAL_DICTIONARY_FOLDERS})
add_test(NAME fuzzReplay.particleFile.regression
         COMMAND fuzzReplay particleFile --refused ${PROJECT_SOURCE_DIR}/fuzz/regression/particleFile)
add_test(NAME fuzzReplay.particleFile.seeds
         COMMAND fuzzReplay particleFile --accepted ${PROJECT_SOURCE_DIR}/fuzz/seeds/particleFile)
set_tests_properties(fuzzReplay.dictionary.regression fuzzReplay.dictionary.tutorialSeeds
                     fuzzReplay.particleFile.regression fuzzReplay.particleFile.seeds
                     PROPERTIES LABELS "unit;fuzz" TIMEOUT 300)

# Every tutorial's ParaView view (pvView.py) on its start state; skipped (exit 77) when no
# ParaView is found (etc/paraview/installParaView).
add_test(NAME paraview.tutorialViews COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/paraview/pvViews.sh)
set_tests_properties(paraview.tutorialViews PROPERTIES LABELS paraview SKIP_RETURN_CODE 77 TIMEOUT 900)
