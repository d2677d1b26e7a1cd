# The installed package, used as an integrator uses it (ctest package_consumer):
# install BUILD_DIR's build under WORK/prefix, configure and build the consumer
# project (tests/package) against it, with TOOLCHAIN for a Cortex-M install,
# and run what it built: on the host directly, on QEMU (QEMU_MACHINE) for an ECU.
# Also checks that <halftruck/halftruck.hpp> includes every installed core header.
cmake_minimum_required(VERSION 3.25)
foreach(var BUILD_DIR SOURCE_DIR WORK)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "consumer_test.cmake: -D${var}=... is missing")
  endif()
endforeach()

function(run what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} failed (${rc}):\n${out}\n${err}")
  endif()
  message(STATUS "${what}: ok")
  set(last_output "${out}${err}" PARENT_SCOPE)
endfunction()

file(REMOVE_RECURSE ${WORK})
set(prefix ${WORK}/prefix)
run("cmake --install" ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})

foreach(f include/halftruck/halftruck.h include/halftruck/halftruck_config.h include/halftruck/halftruck.hpp
          include/halftruck/platform/controller_platform.hpp lib/cmake/halftruck/halftruckConfig.cmake
          lib/cmake/halftruck/halftruckConfigVersion.cmake lib/cmake/halftruck/halftruckTargets.cmake
          lib/libhalftruck_c.a)
  if(NOT EXISTS ${prefix}/${f})
    message(FATAL_ERROR "the install has no ${f}")
  endif()
endforeach()

# The umbrella header names every header of the core.
file(READ ${prefix}/include/halftruck/halftruck.hpp umbrella)
file(GLOB_RECURSE core_headers RELATIVE ${SOURCE_DIR}/core/include ${SOURCE_DIR}/core/include/halftruck/*.hpp)
foreach(h ${core_headers})
  if(NOT h STREQUAL "halftruck/halftruck.hpp" AND NOT umbrella MATCHES "#include \"${h}\"")
    message(FATAL_ERROR "<halftruck/halftruck.hpp> does not include ${h}")
  endif()
endforeach()

set(configure ${CMAKE_COMMAND} -S ${SOURCE_DIR}/tests/package -B ${WORK}/build -DCMAKE_BUILD_TYPE=Release
    -DCMAKE_PREFIX_PATH=${prefix} -DCHECKS_DIR=${SOURCE_DIR}/tests/c)
if(TOOLCHAIN)
  list(APPEND configure -DCMAKE_TOOLCHAIN_FILE=${TOOLCHAIN} -DHALFTRUCK_CPU=${CPU})
endif()
run("configuring the consumer against the install" ${configure})
run("building the consumer" ${CMAKE_COMMAND} --build ${WORK}/build)

if(TOOLCHAIN)
  run("the consumer's firmware on QEMU ${QEMU_MACHINE}" qemu-system-arm -M ${QEMU_MACHINE} -nographic -monitor none
      -serial none -semihosting-config enable=on,target=native -kernel ${WORK}/build/c_firmware.elf)
  message(STATUS "${last_output}")
else()
  run("the consumer's C program" ${WORK}/build/c_consumer)
  message(STATUS "${last_output}")
  run("the consumer's C++ program" ${WORK}/build/cpp_consumer)
  message(STATUS "${last_output}")
endif()
