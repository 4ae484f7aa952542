cmake_minimum_required(VERSION 3.18)
project(granpack VERSION 0.1.0 LANGUAGES C CXX)

# Release by default: every number this project reports is timed or tested on optimised code.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
# Before any find_package: a package's config must not decide whether tests are built.
include(CTest)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# -O2 rather than CMake's -O3: same speed here, and no -ffast-math anywhere (exact predicates, reproducible bytes).
set(CMAKE_CXX_FLAGS_RELEASE "-O2 -DNDEBUG")

find_package(CGAL 5.5 REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(GSL 2.7 REQUIRED)
find_package(HDF5 1.10 REQUIRED COMPONENTS C)
find_package(Catch2 2.13 REQUIRED)

add_compile_options(-Wall -Wextra -Wpedantic)

# AddressSanitizer + UndefinedBehaviorSanitizer on every target (.ci/run: the io, util and cli tests).
option(GRANPACK_SANITIZE "build everything with -fsanitize=address,undefined" OFF)
if(GRANPACK_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
# clang only: the libFuzzer targets of tests/fuzz (tests/fuzz/run.sh makes such a build of its own).
option(GRANPACK_FUZZ "build the libFuzzer targets (clang)" OFF)

add_subdirectory(src)

if(BUILD_TESTING)
  add_subdirectory(tests)
  add_subdirectory(tests/bench)
  add_test(NAME fuzz/text_and_hdf5 COMMAND bash ${PROJECT_SOURCE_DIR}/tests/fuzz/run.sh ${PROJECT_SOURCE_DIR}
           ${PROJECT_BINARY_DIR}/fuzz-build)
  set_tests_properties(fuzz/text_and_hdf5 PROPERTIES LABELS slow TIMEOUT 1800)
endif()
if(GRANPACK_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
