# Self-tests of the core on the emulated ECU (QEMU's MPS2 boards), and a check
# that the linked image holds no allocation or exception machinery.
set(platform_dir ${PROJECT_SOURCE_DIR}/platform/cortex-m)

add_executable(core_selftest core_selftest.cpp ${platform_dir}/startup.cpp)
target_include_directories(core_selftest PRIVATE ${platform_dir} ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(core_selftest PRIVATE halftruck_core m)
target_link_options(core_selftest PRIVATE -T${platform_dir}/mps2.ld -Wl,-Map=$<TARGET_FILE:core_selftest>.map)
set_target_properties(core_selftest PROPERTIES SUFFIX ".elf")

if(HALFTRUCK_CPU STREQUAL "cortex-m4f")
  set(qemu_machine mps2-an386)
else()
  set(qemu_machine mps2-an385)
endif()

add_test(NAME target_core_selftest
  COMMAND qemu-system-arm -M ${qemu_machine} -nographic -monitor none -serial none
          -semihosting-config enable=on,target=native -kernel $<TARGET_FILE:core_selftest>)
set_tests_properties(target_core_selftest PROPERTIES TIMEOUT 300)

add_test(NAME target_image_has_no_heap_or_exceptions
  COMMAND ${CMAKE_COMMAND} -DNM=arm-none-eabi-nm -DIMAGE=$<TARGET_FILE:core_selftest>
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_no_heap.cmake)

# Instructions per step, measured on the emulator (./scripts/bench runs it with -icount).
add_executable(core_bench core_bench.cpp ${platform_dir}/startup.cpp)
target_include_directories(core_bench PRIVATE ${platform_dir} ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(core_bench PRIVATE halftruck_core m)
target_link_options(core_bench PRIVATE -T${platform_dir}/mps2.ld)
set_target_properties(core_bench PROPERTIES SUFFIX ".elf")
