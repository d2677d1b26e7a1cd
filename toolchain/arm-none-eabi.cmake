# Cross build for Cortex-M ECUs with Debian's gcc-arm-none-eabi (newlib).
# The CPU comes from HALFTRUCK_CPU: cortex-m4f (hard float, single-precision FPU)
# or cortex-m3 (no FPU).
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR arm)
set(CMAKE_C_COMPILER arm-none-eabi-gcc)
set(CMAKE_CXX_COMPILER arm-none-eabi-g++)
set(CMAKE_ASM_COMPILER arm-none-eabi-gcc)
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)  # no startup code for try-compiles

set(HALFTRUCK_CPU "cortex-m4f" CACHE STRING "cortex-m4f or cortex-m3")
if(HALFTRUCK_CPU STREQUAL "cortex-m4f")
  set(cpu_flags "-mcpu=cortex-m4 -mthumb -mfpu=fpv4-sp-d16 -mfloat-abi=hard")
elseif(HALFTRUCK_CPU STREQUAL "cortex-m3")
  set(cpu_flags "-mcpu=cortex-m3 -mthumb -mfloat-abi=soft")
else()
  message(FATAL_ERROR "HALFTRUCK_CPU must be cortex-m4f or cortex-m3, not '${HALFTRUCK_CPU}'")
endif()

set(CMAKE_C_FLAGS_INIT "${cpu_flags} -ffunction-sections -fdata-sections")
set(CMAKE_CXX_FLAGS_INIT "${cpu_flags} -ffunction-sections -fdata-sections -fno-exceptions -fno-rtti -fno-threadsafe-statics -fno-use-cxa-atexit")
set(CMAKE_EXE_LINKER_FLAGS_INIT "${cpu_flags} -nostartfiles -Wl,--gc-sections --specs=nano.specs --specs=nosys.specs")

set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
