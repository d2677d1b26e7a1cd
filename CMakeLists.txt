cmake_minimum_required(VERSION 3.25)
project(halftruck VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(HALFTRUCK_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(HALFTRUCK_TESTS "Build the GoogleTest suites" ON)
option(HALFTRUCK_BENCHMARKS "Build the Google Benchmark programs" ON)
option(HALFTRUCK_FUZZ "Build the libFuzzer targets (clang only)" OFF)
option(HALFTRUCK_TSAN "Build the threaded code and its tests under ThreadSanitizer" OFF)
set(HALFTRUCK_SANITIZE_DEBUG_INFO "-g1" CACHE STRING
    "Debug information of the sanitizer builds: -g1 (line tables, what a report names) or -g (a debugger's)")
option(HALFTRUCK_UNITY_BUILD "Compile the host library and the test suites in batches of 8 sources (unity build)" ON)
# A static `halftruck` starts in about 1.7 ms of CPU, a dynamic one in about 10
# (the loader's relocations and page faults; docs/performance.md). The
# sanitizers' runtimes want a dynamic executable, so off under them.
if(HALFTRUCK_SANITIZE OR HALFTRUCK_TSAN OR HALFTRUCK_FUZZ)
  set(halftruck_static_default OFF)
else()
  set(halftruck_static_default ON)
endif()
option(HALFTRUCK_STATIC_TOOL "Link the halftruck tool statically (glibc, libstdc++, FFTW)" ${halftruck_static_default})
if(HALFTRUCK_STATIC_TOOL AND (HALFTRUCK_SANITIZE OR HALFTRUCK_TSAN OR HALFTRUCK_FUZZ))
  message(FATAL_ERROR "HALFTRUCK_STATIC_TOOL cannot be ON with a sanitizer (HALFTRUCK_SANITIZE, HALFTRUCK_TSAN, "
                      "HALFTRUCK_FUZZ): their runtimes need a dynamically linked tool")
endif()

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

add_compile_options(-Wall -Wextra -Werror -Wshadow -Wconversion -Wno-sign-conversion)
if(HALFTRUCK_FUZZ)
  # Everything instrumented for coverage; only the fuzz targets link libFuzzer's main.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
                      ${HALFTRUCK_SANITIZE_DEBUG_INFO})
  add_link_options(-fsanitize=address,undefined)
elseif(HALFTRUCK_TSAN)
  # The map's window searches run on threads (map_builder.cpp): every access
  # they share is checked; -O1 as the sanitizer build, for its speed.
  # GCC 12 warns falsely of a std::optional<double> "maybe used uninitialized"
  # under -fsanitize=thread (the GCC 80635 family); the other builds keep the warning.
  add_compile_options(-fsanitize=thread -O1 ${HALFTRUCK_SANITIZE_DEBUG_INFO}
                      $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)
  add_link_options(-fsanitize=thread)
elseif(HALFTRUCK_SANITIZE)
  # -O1: the sanitizers keep every check, and the parity runs (minutes at -O0) take one.
  # -g1 (after the build type's -g): line tables, which is all a sanitizer's
  # report names (function, file, line), for a quarter less compile time than
  # full debug information; -DHALFTRUCK_SANITIZE_DEBUG_INFO=-g for a debugger.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer -O1
                      ${HALFTRUCK_SANITIZE_DEBUG_INFO})
  add_link_options(-fsanitize=address,undefined)
endif()

include(GNUInstallDirs)

# The portable core: headers only, freestanding, no allocation.
add_library(halftruck_core INTERFACE)
target_include_directories(halftruck_core INTERFACE $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/core/include>
                                                    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(halftruck_core INTERFACE cxx_std_17)
set_target_properties(halftruck_core PROPERTIES EXPORT_NAME core)
add_library(halftruck::core ALIAS halftruck_core)

# The platform seam (ControllerPlatform, ControllerLoop): headers only, freestanding.
add_library(halftruck_platform INTERFACE)
target_include_directories(halftruck_platform INTERFACE $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/platform/include>
                                                        $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(halftruck_platform INTERFACE halftruck_core)
set_target_properties(halftruck_platform PROPERTIES EXPORT_NAME platform)
add_library(halftruck::platform ALIAS halftruck_platform)

# The C interface over the monitor (platform/c), for the host and the ECUs.
add_subdirectory(platform/c)
if(CMAKE_CROSSCOMPILING)
  add_subdirectory(platform/cortex-m)
endif()
# What `cmake --install` puts in place, and the package a project finds (docs/integration.md).
include(cmake/install.cmake)

# A cross build (toolchain/arm-none-eabi.cmake) makes the ECU images and their
# emulator tests, nothing of the host.
if(CMAKE_CROSSCOMPILING)
  enable_testing()
  add_subdirectory(tests/target)
  # The installed package in an integrator's firmware (tests/package), on QEMU.
  if(HALFTRUCK_CPU STREQUAL "cortex-m4f")
    set(package_machine mps2-an386)
  else()
    set(package_machine mps2-an385)
  endif()
  add_test(NAME package_consumer
    COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
            -DWORK=${PROJECT_BINARY_DIR}/package-test -DTOOLCHAIN=${CMAKE_TOOLCHAIN_FILE} -DCPU=${HALFTRUCK_CPU}
            -DQEMU_MACHINE=${package_machine} -P ${PROJECT_SOURCE_DIR}/tests/package/consumer_test.cmake)
  set_tests_properties(package_consumer PROPERTIES TIMEOUT 600)
  return()
endif()

# The host side in batches of sources: each batch parses GoogleTest and the
# core's templates once, and instantiates the monitor once, where 8 files did it
# 8 times (the test suites build in about a third of the time; docs/testing.md).
# Every source must therefore stand with others in one file: no two with the
# same name in an anonymous namespace. -DHALFTRUCK_UNITY_BUILD=OFF for a build
# that checks each file alone.
set(CMAKE_UNITY_BUILD ${HALFTRUCK_UNITY_BUILD})
set(CMAKE_UNITY_BUILD_BATCH_SIZE 8)
if(HALFTRUCK_UNITY_BUILD AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  # GCC takes the batch's included sources for headers and warns that their
  # templates use a type of the anonymous namespace: true of a header, not here.
  add_compile_options($<$<COMPILE_LANGUAGE:CXX>:-Wno-subobject-linkage>)
endif()

add_subdirectory(host-sim)
add_subdirectory(tests/static)
if(HALFTRUCK_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

if(HALFTRUCK_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
