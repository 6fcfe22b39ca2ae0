# libFuzzer targets (configured by -DISPH_FUZZ=ON from the top level, clang only):
#   fuzzDictionary    the dictionary reader   (entry: DictionaryEntry.cpp)
#   fuzzParticleFile  the particles.vtp reader (entry: ParticleFileEntry.cpp)
# They and the library sources they reach are built with -fsanitize=fuzzer-no-link,address,
# undefined; fuzz/run-short configures build-fuzz/, builds and runs them. The same entry
# points are replayed without the fuzzer by the test fuzzReplay of the normal build.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "ISPH_FUZZ needs clang: cmake -DCMAKE_CXX_COMPILER=clang++ -DISPH_FUZZ=ON")
endif()
find_package(VTK REQUIRED COMPONENTS CommonCore CommonDataModel IOXML)

set(ISPH_FUZZ_SANITIZERS -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
set(ISPH_SRC ${PROJECT_SOURCE_DIR}/libsrc/ISPH)
file(GLOB ISPH_FUZZ_DICTIONARY_SOURCES CONFIGURE_DEPENDS ${ISPH_SRC}/dictionary/*.cpp)
add_library(isphFuzzCore STATIC
    ${ISPH_FUZZ_DICTIONARY_SOURCES}
    ${ISPH_SRC}/core/Error.cpp
    ${ISPH_SRC}/core/KillPoint.cpp
    ${ISPH_SRC}/io/AtomicFile.cpp
    ${ISPH_SRC}/io/ParticleIO.cpp
    ${ISPH_SRC}/case/TimeFolders.cpp
    ${ISPH_SRC}/particles/ParticleSet.cpp
    DictionaryEntry.cpp
    ParticleFileEntry.cpp)
target_include_directories(isphFuzzCore PUBLIC ${PROJECT_SOURCE_DIR}/libsrc ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(isphFuzzCore PUBLIC -g -O1 ${ISPH_FUZZ_SANITIZERS} -fsanitize=fuzzer-no-link)
target_link_options(isphFuzzCore PUBLIC ${ISPH_FUZZ_SANITIZERS})
target_link_libraries(isphFuzzCore PUBLIC ${VTK_LIBRARIES})
vtk_module_autoinit(TARGETS isphFuzzCore MODULES ${VTK_LIBRARIES})

foreach(target fuzzDictionary fuzzParticleFile)
    add_executable(${target} ${target}.cpp)
    target_link_libraries(${target} PRIVATE isphFuzzCore)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
