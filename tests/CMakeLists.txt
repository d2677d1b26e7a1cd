find_package(GTest REQUIRED)
include(GoogleTest)

# Under ThreadSanitizer (preset host-tsan) only the tests of the code that runs
# on threads: the map builder's window searches (host/map_builder_test.cpp),
# the limit search's lanes on 1 to 3 threads (host/batched_limit_test.cpp),
# the sweep's speeds on 1 to 3 threads (host/sweep_threads_test.cpp), and
# `halftruck map` and `halftruck sweep` run as a user runs them, on 1 to 3
# threads (cli/map_cli_test.cpp, cli/sweep_threads_cli_test.cpp).
if(HALFTRUCK_TSAN)
  add_executable(thread_tests ${CMAKE_CURRENT_SOURCE_DIR}/host/map_builder_test.cpp
                              ${CMAKE_CURRENT_SOURCE_DIR}/host/batched_limit_test.cpp
                              ${CMAKE_CURRENT_SOURCE_DIR}/host/sweep_threads_test.cpp
                              ${CMAKE_CURRENT_SOURCE_DIR}/host/spread_thread_test.cpp
                              ${CMAKE_CURRENT_SOURCE_DIR}/cli/map_cli_test.cpp
                              ${CMAKE_CURRENT_SOURCE_DIR}/cli/sweep_threads_cli_test.cpp
                              ${CMAKE_CURRENT_SOURCE_DIR}/cli/cli_runner.cpp)
  target_link_libraries(thread_tests PRIVATE halftruck_host GTest::gtest_main)
  target_include_directories(thread_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/cli)
  target_compile_definitions(thread_tests PRIVATE
    HALFTRUCK_BIN="$<TARGET_FILE:halftruck>"
    HALFTRUCK_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    HALFTRUCK_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
  add_dependencies(thread_tests halftruck)
  gtest_discover_tests(thread_tests DISCOVERY_TIMEOUT 60)
  return()
endif()

# The C interface, from C99 (tests/c).
add_subdirectory(c)

# The installed package, used by a project of its own (tests/package). Not in a
# sanitizer's build: its libraries would need the sanitizer's runtime.
if(NOT HALFTRUCK_SANITIZE)
  add_test(NAME package_consumer
    COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
            -DWORK=${PROJECT_BINARY_DIR}/package-test -P ${CMAKE_CURRENT_SOURCE_DIR}/package/consumer_test.cmake)
  set_tests_properties(package_consumer PROPERTIES TIMEOUT 600)
endif()

# Physics of the core, against the spec and against closed-form references.
file(GLOB CORE_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/core/*.cpp)
add_executable(core_tests ${CORE_TEST_SOURCES})
target_link_libraries(core_tests PRIVATE halftruck_core halftruck_platform GTest::gtest_main)
gtest_discover_tests(core_tests DISCOVERY_TIMEOUT 60)

# Host readers and parsers.
file(GLOB HOST_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/host/*.cpp)
add_executable(host_tests ${HOST_TEST_SOURCES})
target_link_libraries(host_tests PRIVATE halftruck_host GTest::gtest_main)
target_compile_definitions(host_tests PRIVATE HALFTRUCK_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
gtest_discover_tests(host_tests DISCOVERY_TIMEOUT 60)

# The command-line tool, run as a user runs it.
file(GLOB CLI_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_executable(cli_tests ${CLI_TEST_SOURCES})
target_link_libraries(cli_tests PRIVATE GTest::gtest_main)
target_compile_definitions(cli_tests PRIVATE
  HALFTRUCK_BIN="$<TARGET_FILE:halftruck>"
  HALFTRUCK_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  HALFTRUCK_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
add_dependencies(cli_tests halftruck)
gtest_discover_tests(cli_tests DISCOVERY_TIMEOUT 60)

# The golden vectors the emulated ECU compares against: generated from the same
# core on the host, committed, and checked here to be what the core computes now.
add_executable(halftruck_target_golden ${CMAKE_CURRENT_SOURCE_DIR}/target/target_golden.cpp)
# With the host's map builder: the firmware's route gets its comfort-limit map.
target_link_libraries(halftruck_target_golden PRIVATE halftruck_host)
add_test(NAME target_golden_vectors_up_to_date
  COMMAND ${CMAKE_COMMAND} -DGENERATOR=$<TARGET_FILE:halftruck_target_golden>
          -DCOMMITTED=${CMAKE_CURRENT_SOURCE_DIR}/target/golden_vectors.hpp
          -P ${CMAKE_CURRENT_SOURCE_DIR}/target/compare_golden.cmake)

# The core's folders layered as docs/architecture.md says (each stage includes
# only the numeric folders and the stages before it).
find_program(HALFTRUCK_PYTHON3 python3 REQUIRED)
add_test(NAME core_folders_are_layered
  COMMAND ${HALFTRUCK_PYTHON3} ${PROJECT_SOURCE_DIR}/scripts/lib/core_layers.py ${PROJECT_SOURCE_DIR}/core/include)

# The documentation's commands (docs/testing.md, "The documentation is tested"):
# every ```sh block of README.md and docs/*.md run against the tool in a scratch
# folder, one test per page. In the optimised build only: it runs the tool users
# run, and its longer examples (a map of the 2.6 km demo route) take minutes
# under the sanitizers, whose build runs every command of the CLI tests.
if(NOT HALFTRUCK_SANITIZE)
  add_executable(doc_commands ${CMAKE_CURRENT_SOURCE_DIR}/docs/doc_commands.cpp)
  add_dependencies(doc_commands halftruck)
  file(GLOB DOC_PAGES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/docs/*.md)
  foreach(page ${PROJECT_SOURCE_DIR}/README.md ${DOC_PAGES})
    file(RELATIVE_PATH page_name ${PROJECT_SOURCE_DIR} ${page})
    add_test(NAME doc_commands:${page_name}
      COMMAND doc_commands --tool $<TARGET_FILE:halftruck> --source ${PROJECT_SOURCE_DIR} ${page})
    set_tests_properties(doc_commands:${page_name} PROPERTIES TIMEOUT 600)
  endforeach()

  # The figures of docs/performance.md, ecu.md and monitor.md that the host gives
  # (docs/figures/host.json: the demo replay's work and windows, the stretch limits,
  # the limit searches' runs and steps, the monitor's size) against a run, and every
  # generated section is what docs/figures/*.json render (docs/testing.md).
  find_program(HALFTRUCK_PYTHON3 python3 REQUIRED)
  add_test(NAME docs_figures
    COMMAND ${HALFTRUCK_PYTHON3} ${PROJECT_SOURCE_DIR}/scripts/lib/doc_figures.py check-host
            --tool $<TARGET_FILE:halftruck> --core-tests $<TARGET_FILE:core_tests>)
  set_tests_properties(docs_figures PROPERTIES TIMEOUT 600)
endif()

# The monitor soaked for hours of ticks (./scripts/soak; ./scripts/test runs 20 minutes of them).
add_executable(halftruck_soak ${CMAKE_CURRENT_SOURCE_DIR}/soak/monitor_soak.cpp)
target_link_libraries(halftruck_soak PRIVATE halftruck_host)
