cmake_minimum_required(VERSION 3.20)
project(ISPH VERSION 0.1 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
    set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -march=x86-64-v2 -DNDEBUG")
add_compile_options(-Wall -Wextra -Wpedantic)

# ./Alltest --sanitize configures build-sanitize/ with this: everything (library, applications,
# tests) built with AddressSanitizer + UndefinedBehaviorSanitizer, any UB report fatal.
option(ISPH_SANITIZE "Build with -fsanitize=address,undefined" OFF)
if(ISPH_SANITIZE)
    add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
    add_link_options(-fsanitize=address,undefined)
endif()

# Rebuilds of other checkouts (and CI reruns) reuse objects when ccache is installed.
find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
    set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

# -DISPH_FUZZ=ON (with clang) configures only the libFuzzer targets of fuzz/ and the few
# library sources they reach (README, "Tests and CI"); off by default.
option(ISPH_FUZZ "Build only the libFuzzer targets in fuzz/ (clang)" OFF)
if(ISPH_FUZZ)
    add_subdirectory(fuzz)
    return()
endif()

find_package(OpenMP REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Boost REQUIRED COMPONENTS program_options)
find_package(VTK REQUIRED COMPONENTS CommonCore CommonDataModel IOXML)
find_package(GTest REQUIRED)
find_package(MPI REQUIRED COMPONENTS CXX)
find_path(HYPRE_INCLUDE_DIR HYPRE.h PATH_SUFFIXES hypre REQUIRED)
find_library(HYPRE_LIBRARY HYPRE REQUIRED)

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

add_subdirectory(libsrc)
add_subdirectory(applications)

enable_testing()
add_subdirectory(tests)
add_subdirectory(bench)
