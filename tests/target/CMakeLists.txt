# The images the emulated ECU (QEMU's MPS2 boards) runs: the core's self-test,
# the benchmark, the tick and the fixed-rate loop; a check of each linked image that it holds
# no allocation or exception machinery; and what the stack-usage report reads.
set(platform_dir ${PROJECT_SOURCE_DIR}/platform/cortex-m)

# The core's scalar on the target: float on the Cortex-M4F (its FPU), fixed point
# on the Cortex-M3 (none).
set(HALFTRUCK_TARGET_SCALAR "float" CACHE STRING "The core's scalar on the target: float or fixed")
set_property(CACHE HALFTRUCK_TARGET_SCALAR PROPERTY STRINGS float fixed)
if(NOT HALFTRUCK_TARGET_SCALAR STREQUAL "float" AND NOT HALFTRUCK_TARGET_SCALAR STREQUAL "fixed")
  message(FATAL_ERROR "HALFTRUCK_TARGET_SCALAR must be float or fixed, not '${HALFTRUCK_TARGET_SCALAR}'")
endif()
string(TOUPPER "${HALFTRUCK_TARGET_SCALAR}" scalar_upper)

if(HALFTRUCK_CPU STREQUAL "cortex-m4f")
  set(qemu_machine mps2-an386)
  set(cpu_name "Cortex-M4F")
else()
  set(qemu_machine mps2-an385)
  set(cpu_name "Cortex-M3")
endif()
set(qemu_run qemu-system-arm -M ${qemu_machine} -nographic -monitor none -serial none
             -semihosting-config enable=on,target=native)

# The same, with the console also written to target-logs/IMAGE.log (QEMU's chardev
# logfile): the figures check (target_figures, below) reads what the image tests
# printed instead of running them again.
set(target_logs ${CMAKE_BINARY_DIR}/target-logs)
file(MAKE_DIRECTORY ${target_logs})
function(qemu_run_logged var image)
  set(${var} qemu-system-arm -M ${qemu_machine} -nographic -monitor none -serial none
      -chardev stdio,id=console,logfile=${target_logs}/${image}.log
      -semihosting-config enable=on,target=native,chardev=console PARENT_SCOPE)
endfunction()

# One image: the sources, the startup code, the MPS2 linker script; per-function
# stack frames (.su) and call graphs (.ci) beside the objects for stack_usage.py.
function(halftruck_target_image name)
  add_executable(${name} ${ARGN} ${platform_dir}/startup.cpp)
  target_include_directories(${name} PRIVATE ${platform_dir} ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE halftruck_core halftruck_platform m)
  target_compile_definitions(${name} PRIVATE HALFTRUCK_TARGET_SCALAR_${scalar_upper}=1
                                             HALFTRUCK_TARGET_CPU_NAME="${cpu_name}")
  # The Cortex-M3 at -O2 (after CMake's -O3: the last wins): as fast per fixed-point
  # step (within 3 %) and a third less flash (the self-test: 45 KiB, 69 at -O3). The
  # M4F keeps -O3: its float step is 20 % faster there, and its images fit.
  target_compile_options(${name} PRIVATE $<$<STREQUAL:${HALFTRUCK_CPU},cortex-m3>:-O2> -fstack-usage
                                         -fcallgraph-info=su)
  target_link_options(${name} PRIVATE -T${platform_dir}/mps2.ld -Wl,-Map=$<TARGET_FILE:${name}>.map)
  set_target_properties(${name} PROPERTIES SUFFIX ".elf" LINK_DEPENDS ${platform_dir}/mps2.ld)
  add_test(NAME ${name}_has_no_heap_or_exceptions
    COMMAND ${CMAKE_COMMAND} -DNM=arm-none-eabi-nm -DIMAGE=$<TARGET_FILE:${name}>
            -P ${CMAKE_CURRENT_SOURCE_DIR}/check_no_heap.cmake)
endfunction()

# The core against the host's golden values; its stack high-water mark.
halftruck_target_image(core_selftest core_selftest.cpp)
qemu_run_logged(qemu_selftest core_selftest)
add_test(NAME target_core_selftest COMMAND ${qemu_selftest} -kernel $<TARGET_FILE:core_selftest>)
set_tests_properties(target_core_selftest PROPERTIES TIMEOUT 300)

# The firmware: the comfort monitor at 1 kHz over a route in flash, against the
# host's golden run; instructions per tick (virtual time under -icount shift=0).
halftruck_target_image(monitor_firmware monitor_firmware.cpp ${platform_dir}/systick.cpp
                       ${platform_dir}/cortex_m_platform.cpp)
# The firmware's code must fit 64 KiB of flash. The M4F at -Os: 56 KiB, for 0.3 %
# (with a map) to 3 % (searching) more instructions a tick than -O2 with little
# inlining (68 KiB once the speed band and the map came in). The M3 stays at -O2
# with little inlining (at -Os its fixed-point step is not inlined and a tick
# costs 1.6 times as much), its set-up compiled for size function by function
# (core/include/halftruck/base/setup_code.hpp): 62 KiB, 65 with all of it at -O2
# (docs/ecu.md, "The budget"). The product's images link with link-time
# optimisation: the M3's code 67.6 KiB without, 62.6 with (ISO 2631-1's filter
# and design came in), and 2 % fewer instructions a tick.
if(HALFTRUCK_CPU STREQUAL "cortex-m3")
  set(firmware_options -O2 -finline-limit=30)
else()
  set(firmware_options -Os)
endif()
include(CheckIPOSupported)
check_ipo_supported(RESULT firmware_lto OUTPUT firmware_lto_why LANGUAGES C CXX)
if(NOT firmware_lto)
  message(FATAL_ERROR "the firmware links with LTO, which this toolchain cannot: ${firmware_lto_why}")
endif()
# With LTO the code is generated at the link: its stack frames and call graph
# (what stack_usage.py reads) come from there, into IMAGE.dir/lto/, emptied
# before each link so that no older partition's graph is left in it.
function(halftruck_firmware_build target)
  target_compile_options(${target} PRIVATE ${firmware_options})
  set_property(TARGET ${target} PROPERTY INTERPROCEDURAL_OPTIMIZATION ON)
  set(dump ${CMAKE_CURRENT_BINARY_DIR}/CMakeFiles/${target}.dir/lto)
  target_link_options(${target} PRIVATE -fstack-usage -fcallgraph-info=su -dumpdir ${dump}/)
  add_custom_command(TARGET ${target} PRE_LINK COMMAND ${CMAKE_COMMAND} -E rm -rf ${dump}
                     COMMAND ${CMAKE_COMMAND} -E make_directory ${dump})
endfunction()
halftruck_firmware_build(monitor_firmware)
qemu_run_logged(qemu_firmware monitor_firmware)
add_test(NAME target_monitor_firmware
  COMMAND ${qemu_firmware} -icount shift=0,sleep=off -kernel $<TARGET_FILE:monitor_firmware>)
set_tests_properties(target_monitor_firmware PROPERTIES TIMEOUT 600)

# The monitor soaked in the part's scalar (issue 16): 200 000 ticks here,
# 20 million by ./scripts/soak (`-append ticks=N`), memory, RMS, position,
# saturations, faults and warnings each against its bound.
halftruck_target_image(monitor_soak monitor_soak.cpp)
halftruck_firmware_build(monitor_soak)
qemu_run_logged(qemu_soak monitor_soak)
add_test(NAME target_monitor_soak COMMAND ${qemu_soak} -kernel $<TARGET_FILE:monitor_soak>)
set_tests_properties(target_monitor_soak PROPERTIES TIMEOUT 300)

# Instructions per step (./scripts/bench runs it with -icount shift=0).
halftruck_target_image(core_bench core_bench.cpp)

# The model's step over a route, as an object file: it must need no soft-float
# double routine and no libm function (issue 11: cheap steps).
add_library(step_path OBJECT step_path.cpp)
target_include_directories(step_path PRIVATE ${platform_dir} ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(step_path PRIVATE halftruck_core)
target_compile_definitions(step_path PRIVATE HALFTRUCK_TARGET_SCALAR_${scalar_upper}=1
                                             HALFTRUCK_TARGET_CPU_NAME="${cpu_name}")
target_compile_options(step_path PRIVATE $<$<STREQUAL:${HALFTRUCK_CPU},cortex-m3>:-O2>)
add_custom_target(step_path_object ALL DEPENDS step_path)
add_test(NAME step_path_needs_no_double_or_libm
  COMMAND ${CMAKE_COMMAND} -DNM=arm-none-eabi-nm "-DOBJECT=$<TARGET_OBJECTS:step_path>"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_step_path.cmake)

# The 1 kHz tick, and the fixed-rate loop on it, in virtual time.
halftruck_target_image(systick_test systick_test.cpp ${platform_dir}/systick.cpp)
qemu_run_logged(qemu_systick systick_test)
add_test(NAME target_systick COMMAND ${qemu_systick} -icount shift=0,sleep=off -kernel $<TARGET_FILE:systick_test>)
set_tests_properties(target_systick PROPERTIES TIMEOUT 120)

halftruck_target_image(fixed_rate_loop_test fixed_rate_loop_test.cpp ${platform_dir}/systick.cpp)
qemu_run_logged(qemu_loop fixed_rate_loop_test)
add_test(NAME target_fixed_rate_loop
  COMMAND ${qemu_loop} -icount shift=0,sleep=off -kernel $<TARGET_FILE:fixed_rate_loop_test>)
set_tests_properties(target_fixed_rate_loop PROPERTIES TIMEOUT 120)

# The ECU benchmark over the bundled route and its map, linked from C arrays
# that ./scripts/bench ecu generates with `halftruck map` into
# HALFTRUCK_BENCH_DATA (bench_route.c, bench_map.c). Not a test: it measures.
set(HALFTRUCK_BENCH_DATA "" CACHE PATH "Directory with bench_route.c and bench_map.c (./scripts/bench ecu)")
if(HALFTRUCK_BENCH_DATA AND EXISTS ${HALFTRUCK_BENCH_DATA}/bench_route.c
   AND EXISTS ${HALFTRUCK_BENCH_DATA}/bench_map.c)
  enable_language(C)  # the data are C99, as an integrator's would be
  halftruck_target_image(monitor_bench monitor_bench.cpp ${platform_dir}/systick.cpp
                         ${platform_dir}/cortex_m_platform.cpp
                         ${HALFTRUCK_BENCH_DATA}/bench_route.c ${HALFTRUCK_BENCH_DATA}/bench_map.c)
  # As the firmware is built: its flash figure is the product's.
  halftruck_firmware_build(monitor_bench)
endif()
# The figures of docs/performance.md, ecu.md and monitor.md that this target gives
# (docs/figures/${HALFTRUCK_CPU}.json): instructions per step (core_bench, run here
# under -icount) and per monitor tick, flash, RAM, painted and static stack, the
# no-heap checks' count, against a run. Fails, naming each figure that moved, until
# ./scripts/figures writes them again (docs/testing.md).
set_tests_properties(target_core_selftest target_monitor_firmware target_systick target_fixed_rate_loop
                     PROPERTIES FIXTURES_SETUP target_logs)
find_program(HALFTRUCK_PYTHON3 python3 REQUIRED)
add_test(NAME target_figures
  COMMAND ${HALFTRUCK_PYTHON3} ${PROJECT_SOURCE_DIR}/scripts/lib/doc_figures.py check-ecu
          --build ${CMAKE_BINARY_DIR} --board ${qemu_machine} --cpu ${HALFTRUCK_CPU} --logs ${target_logs})
set_tests_properties(target_figures PROPERTIES FIXTURES_REQUIRED target_logs TIMEOUT 600)
