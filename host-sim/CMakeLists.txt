# Host-side readers, writers and commands, shared by the tool and its tests.
file(GLOB_RECURSE HOST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
list(REMOVE_ITEM HOST_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/src/cli/main.cpp)
# The host's implementation of the controller platform, for the replay harness.
file(GLOB HOST_PLATFORM_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/platform/host/*.cpp)
add_library(halftruck_host STATIC ${HOST_SOURCES} ${HOST_PLATFORM_SOURCES})
target_include_directories(halftruck_host PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/platform/host)
# FFTW (Debian's libfftw3-dev), found through pkg-config: ISO 8608 roads by one inverse FFT.
find_package(PkgConfig REQUIRED)
pkg_check_modules(FFTW3 REQUIRED IMPORTED_TARGET fftw3)
target_link_libraries(halftruck_host PUBLIC halftruck_core halftruck_platform PRIVATE PkgConfig::FFTW3)
# Where `halftruck parity` finds the bundled Belgian-block track by default.
target_compile_definitions(halftruck_host PRIVATE HALFTRUCK_DATA_DIR="${PROJECT_SOURCE_DIR}/data")

# The model in SIMD lanes: no fused multiply-add (the scalar build has none, so
# each lane is the core's run bit for bit), -O3 for the vectoriser; its AVX-512
# and AVX2 code is chosen at run time (lane_runs.cpp), the baseline stays x86-64
# (-fno-ipa-icf: identical code folding would merge the three, whatever their target).
# Compiled alone (out of the unity batches): its options must not reach other code.
# Under a sanitizer -O1 as the rest: the checks need no vectoriser, and the
# three targets' code at -O3 with the sanitizers' checks was the build's
# slowest file by far.
if(HALFTRUCK_SANITIZE OR HALFTRUCK_TSAN OR HALFTRUCK_FUZZ)
  set(lane_opt -O1)
else()
  set(lane_opt -O3)
endif()
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/src/lanes/lane_runs.cpp PROPERTIES
  COMPILE_OPTIONS "-ffp-contract=off;-fno-trapping-math;${lane_opt};$<$<CXX_COMPILER_ID:GNU>:-fno-ipa-icf>"
  SKIP_UNITY_BUILD_INCLUSION ON)
find_package(Threads REQUIRED)
target_link_libraries(halftruck_host PUBLIC Threads::Threads)

add_executable(halftruck src/cli/main.cpp)
target_link_libraries(halftruck PRIVATE halftruck_host)

if(HALFTRUCK_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(halftruck_bench bench/model_step_bench.cpp)
  target_link_libraries(halftruck_bench PRIVATE halftruck_host benchmark::benchmark)
  add_executable(halftruck_limit_bench bench/limit_bench.cpp)
  target_link_libraries(halftruck_limit_bench PRIVATE halftruck_host benchmark::benchmark)
  add_executable(halftruck_road_bench bench/road_bench.cpp)
  target_link_libraries(halftruck_road_bench PRIVATE halftruck_host benchmark::benchmark)
  add_executable(halftruck_lane_bench bench/lane_bench.cpp)
  target_link_libraries(halftruck_lane_bench PRIVATE halftruck_host benchmark::benchmark)
  add_executable(halftruck_replay_bench bench/replay_bench.cpp)
  target_link_libraries(halftruck_replay_bench PRIVATE halftruck_host benchmark::benchmark)
  target_compile_definitions(halftruck_replay_bench PRIVATE HALFTRUCK_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
endif()
