cmake_minimum_required(VERSION 3.25)
project(halftruck VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(HALFTRUCK_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(HALFTRUCK_TESTS "Build the GoogleTest suites" ON)
option(HALFTRUCK_BENCHMARKS "Build the Google Benchmark programs" ON)
option(HALFTRUCK_FUZZ "Build the libFuzzer targets (clang only)" OFF)
option(HALFTRUCK_TSAN "Build the threaded code and its tests under ThreadSanitizer" OFF)

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

add_compile_options(-Wall -Wextra -Werror -Wshadow -Wconversion -Wno-sign-conversion)
if(HALFTRUCK_FUZZ)
  # Everything instrumented for coverage; only the fuzz targets link libFuzzer's main.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
elseif(HALFTRUCK_TSAN)
  # The map's window searches run on threads (map_builder.cpp): every access
  # they share is checked; -O1 as the sanitizer build, for its speed.
  # GCC 12 warns falsely of a std::optional<double> "maybe used uninitialized"
  # under -fsanitize=thread (the GCC 80635 family); the other builds keep the warning.
  add_compile_options(-fsanitize=thread -O1 -g $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)
  add_link_options(-fsanitize=thread)
elseif(HALFTRUCK_SANITIZE)
  # -O1: the sanitizers keep every check, and the parity runs (minutes at -O0) take one.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer -O1)
  add_link_options(-fsanitize=address,undefined)
endif()

# The portable core: headers only, freestanding, no allocation.
add_library(halftruck_core INTERFACE)
target_include_directories(halftruck_core INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/core/include)

# The platform seam (ControllerPlatform, ControllerLoop): headers only, freestanding.
add_library(halftruck_platform INTERFACE)
target_include_directories(halftruck_platform INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/platform/include)
target_link_libraries(halftruck_platform INTERFACE halftruck_core)

# A cross build (toolchain/arm-none-eabi.cmake) makes the ECU images and their
# emulator tests, nothing of the host.
if(CMAKE_CROSSCOMPILING)
  enable_testing()
  add_subdirectory(tests/target)
  return()
endif()

add_subdirectory(host-sim)
if(HALFTRUCK_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

if(HALFTRUCK_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
