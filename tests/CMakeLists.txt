# Unit tests (Catch2 v2) mirror src/: tests/<stage>/test_<stage>_<thing>.cpp. Test cases tagged [slow]
# get the ctest label "slow" (make test-long); all others "fast" (make test, CI).
include(Catch)
file(GLOB_RECURSE GRANPACK_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/test_*.cpp)
add_executable(granpack_tests main.cpp ${GRANPACK_TEST_SOURCES})
target_link_libraries(granpack_tests PRIVATE granpack_lib Catch2::Catch2)
target_compile_definitions(granpack_tests PRIVATE
  GRANPACK_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  GRANPACK_BINARY="$<TARGET_FILE:granpack>")
add_dependencies(granpack_tests granpack)
catch_discover_tests(granpack_tests TEST_SPEC "~[slow]" TEST_PREFIX "unit/" PROPERTIES LABELS fast)
catch_discover_tests(granpack_tests TEST_SPEC "[slow]" TEST_PREFIX "unit/" PROPERTIES LABELS slow)

# Command-line tests: shell scripts that run the installed executable as a user would (bad input, exit codes,
# determinism). tests/cli/<name>.sh (fast) and tests/cli/slow/<name>.sh (slow).
file(GLOB GRANPACK_CLI_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.sh)
foreach(script ${GRANPACK_CLI_TESTS})
  get_filename_component(name ${script} NAME_WE)
  add_test(NAME cli/${name} COMMAND bash ${script} $<TARGET_FILE:granpack> ${PROJECT_SOURCE_DIR})
  set_tests_properties(cli/${name} PROPERTIES LABELS fast)
endforeach()
file(GLOB GRANPACK_CLI_SLOW_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/slow/*.sh)
foreach(script ${GRANPACK_CLI_SLOW_TESTS})
  get_filename_component(name ${script} NAME_WE)
  add_test(NAME cli-slow/${name} COMMAND bash ${script} $<TARGET_FILE:granpack> ${PROJECT_SOURCE_DIR})
  set_tests_properties(cli-slow/${name} PROPERTIES LABELS slow)
endforeach()

# The documents against the code: links, granpack options, make and workflow targets (tests/docs/).
add_test(NAME docs/check_docs COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_docs.py
         --root ${PROJECT_SOURCE_DIR} --granpack $<TARGET_FILE:granpack>)
add_test(NAME docs/check_docs_finds COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/docs/test_check_docs.py
         $<TARGET_FILE:granpack>)
set_tests_properties(docs/check_docs docs/check_docs_finds PROPERTIES LABELS fast)

# The statistics of the LS equivalence harness (tests/generate/ls_equivalence.py; no granpack runs).
add_test(NAME generate/ls_equivalence_stats COMMAND /usr/bin/python3
         ${CMAKE_CURRENT_SOURCE_DIR}/generate/test_ls_equivalence.py)
set_tests_properties(generate/ls_equivalence_stats PROPERTIES LABELS fast)

# The SLURM profile against a private single-node SLURM on this machine (needs root; installs
# environment/cluster-packages.txt; a clean clone, the smoke profile and a killed job: docs/cluster.md).
add_test(NAME cluster/slurm_local COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cluster/slurm_local.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(cluster/slurm_local PROPERTIES LABELS slow)
