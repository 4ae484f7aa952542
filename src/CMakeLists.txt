# The library, by stage. Each stage is a directory; its .cpp files are globbed so that a new file needs no
# edit here (CONFIGURE_DEPENDS re-runs the glob at build time).
configure_file(version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/granpack/version.hpp @ONLY)

file(GLOB_RECURSE GRANPACK_LIB_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/util/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/geometry/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/io/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/generate/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/analyze/*.cpp)
add_library(granpack_lib STATIC ${GRANPACK_LIB_SOURCES})
target_include_directories(granpack_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/generated
  ${HDF5_INCLUDE_DIRS})
target_link_libraries(granpack_lib PUBLIC CGAL::CGAL Eigen3::Eigen GSL::gsl ${HDF5_C_LIBRARIES})
target_compile_definitions(granpack_lib PUBLIC ${HDF5_C_DEFINITIONS})

file(GLOB GRANPACK_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_executable(granpack ${GRANPACK_CLI_SOURCES})
target_link_libraries(granpack PRIVATE granpack_lib)
# build/bin/granpack: the one executable the tests, the workflow and outside scripts call.
set_target_properties(granpack PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
# The clipping Voronoi engine's two files at -O3 (its short loops gain from it, the rest of the library does
# not: docs/decisions.md); -O3 changes no bit here (no -ffast-math, no FMA in the baseline instruction set).
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/analyze/voronoi_cell.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/analyze/voronoi_periodic_clip.cpp PROPERTIES COMPILE_OPTIONS "-O3")
# The LS engine's instantiations and its protocol at -O3 as well: faster, and the same bytes
# (docs/decisions-ls.md).
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/generate/ls/engine.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/generate/ls.cpp PROPERTIES COMPILE_OPTIONS "-O3")
