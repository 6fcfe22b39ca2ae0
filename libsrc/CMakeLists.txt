file(GLOB_RECURSE ISPH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/ISPH/*.cpp)
add_library(ISPH SHARED ${ISPH_SOURCES})
target_include_directories(ISPH PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ISPH PUBLIC OpenMP::OpenMP_CXX Eigen3::Eigen Boost::program_options ${VTK_LIBRARIES})
# hypre (BoomerAMG) and the MPI its Debian build uses.
target_include_directories(ISPH PRIVATE ${HYPRE_INCLUDE_DIR})
target_link_libraries(ISPH PRIVATE ${HYPRE_LIBRARY} MPI::MPI_CXX)
target_link_options(ISPH PRIVATE -Wl,--no-undefined)
vtk_module_autoinit(TARGETS ISPH MODULES ${VTK_LIBRARIES})
