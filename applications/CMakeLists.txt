# One executable per application folder, OpenFOAM style: <folder>/<name>/<name>.cpp
file(GLOB_RECURSE ISPH_APPLICATION_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(source ${ISPH_APPLICATION_SOURCES})
    get_filename_component(name ${source} NAME_WE)
    add_executable(${name} ${source})
    target_link_libraries(${name} PRIVATE ISPH Boost::program_options)
endforeach()
