file(GLOB_RECURSE ISPH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/ISPH/*.cpp)
add_library(ISPH SHARED ${ISPH_SOURCES})
target_include_directories(ISPH PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ISPH PUBLIC OpenMP::OpenMP_CXX Eigen3::Eigen Boost::program_options ${VTK_LIBRARIES})
# hypre (BoomerAMG) and the MPI its Debian build uses.
target_include_directories(ISPH PRIVATE ${HYPRE_INCLUDE_DIR})
target_link_libraries(ISPH PRIVATE ${HYPRE_LIBRARY} MPI::MPI_CXX)
target_link_options(ISPH PRIVATE -Wl,--no-undefined)
# The build's commit, for the log banner (read at configure time; "unknown" outside git).
execute_process(COMMAND git -C ${PROJECT_SOURCE_DIR} describe --always --dirty
                OUTPUT_VARIABLE ISPH_BUILD OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT ISPH_BUILD)
    set(ISPH_BUILD unknown)
endif()
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/ISPH/case/Arguments.cpp PROPERTIES
                            COMPILE_DEFINITIONS "ISPH_BUILD=\"${ISPH_BUILD}\"")
vtk_module_autoinit(TARGETS ISPH MODULES ${VTK_LIBRARIES})
