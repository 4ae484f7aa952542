# libFuzzer targets (clang only, -DGRANPACK_FUZZ=ON): the text importer and the HDF5 packing reader, built
# from the few library sources they need (no CGAL), instrumented with ASan + UBSan. tests/fuzz/run.sh builds
# and runs them (ctest label slow).
set(GRANPACK_FUZZ_SOURCES
  ${PROJECT_SOURCE_DIR}/src/util/atomic_file.cpp ${PROJECT_SOURCE_DIR}/src/util/huge_pages.cpp
  ${PROJECT_SOURCE_DIR}/src/util/json.cpp ${PROJECT_SOURCE_DIR}/src/util/options.cpp
  ${PROJECT_SOURCE_DIR}/src/util/sha256.cpp ${PROJECT_SOURCE_DIR}/src/util/sha256_shani.cpp
  ${PROJECT_SOURCE_DIR}/src/geometry/cell_grid.cpp
  ${PROJECT_SOURCE_DIR}/src/io/attributes.cpp ${PROJECT_SOURCE_DIR}/src/io/hdf5_file.cpp
  ${PROJECT_SOURCE_DIR}/src/io/packing.cpp ${PROJECT_SOURCE_DIR}/src/io/text_packing.cpp)
add_library(granpack_fuzz_io STATIC ${GRANPACK_FUZZ_SOURCES})
target_include_directories(granpack_fuzz_io PUBLIC ${PROJECT_SOURCE_DIR}/src ${PROJECT_BINARY_DIR}/src/generated
  ${HDF5_INCLUDE_DIRS})
target_compile_definitions(granpack_fuzz_io PUBLIC ${HDF5_C_DEFINITIONS})
target_compile_options(granpack_fuzz_io PUBLIC -g -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined)
target_link_libraries(granpack_fuzz_io PUBLIC Eigen3::Eigen ${HDF5_C_LIBRARIES})
foreach(name fuzz_text_import fuzz_hdf5_read)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE granpack_fuzz_io)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/fuzz)
endforeach()
