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
target_link_libraries(halftruck_host PUBLIC halftruck_core halftruck_platform)
if(HALFTRUCK_STATIC_TOOL)
  # The static tool needs FFTW's archive (pkg-config's target names the shared
  # library). Debian builds it position-independent, so the dynamically linked
  # tests and benchmarks take it too.
  find_library(HALFTRUCK_FFTW3_STATIC NAMES libfftw3.a HINTS ${FFTW3_LIBRARY_DIRS} ${FFTW3_STATIC_LIBRARY_DIRS})
  if(NOT HALFTRUCK_FFTW3_STATIC)
    message(FATAL_ERROR "HALFTRUCK_STATIC_TOOL: FFTW's static library libfftw3.a was not found (Debian: "
                        "apt-get install libfftw3-dev); configure with -DHALFTRUCK_STATIC_TOOL=OFF for a "
                        "dynamically linked tool")
  endif()
  target_include_directories(halftruck_host PRIVATE ${FFTW3_INCLUDE_DIRS})
  target_link_libraries(halftruck_host PRIVATE ${HALFTRUCK_FFTW3_STATIC} m)
else()
  target_link_libraries(halftruck_host PRIVATE PkgConfig::FFTW3)
endif()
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
if(HALFTRUCK_STATIC_TOOL)
  # No dynamic loader at start (docs/performance.md, "the whole process"); the
  # tool calls nothing of glibc that needs shared objects at run time (no
  # getpwnam, dlopen or locales: the link would warn). -pthread for std::thread.
  target_link_options(halftruck PRIVATE -static -pthread)
endif()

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
