# The C interface (include/halftruck/halftruck.h): a static library over the
# core's comfort monitor in one scalar, for the host and the Cortex-M targets.
if(CMAKE_CROSSCOMPILING)
  set(c_scalar_default "${HALFTRUCK_TARGET_SCALAR}")
else()
  set(c_scalar_default "double")
endif()
set(HALFTRUCK_C_SCALAR "${c_scalar_default}" CACHE STRING "The C interface's scalar: double, float or fixed")
set_property(CACHE HALFTRUCK_C_SCALAR PROPERTY STRINGS double float fixed)
if(NOT HALFTRUCK_C_SCALAR MATCHES "^(double|float|fixed)$")
  message(FATAL_ERROR "HALFTRUCK_C_SCALAR must be double, float or fixed, not '${HALFTRUCK_C_SCALAR}'")
endif()
string(TOUPPER "${HALFTRUCK_C_SCALAR}" HALFTRUCK_C_SCALAR_UPPER)

# The monitor's size on this target, for the C program's static storage:
# measured by compiling (no run: it works for a cross build too), each
# configure, and a core header's change configures again.
include(CheckTypeSize)
unset(HALFTRUCK_MONITOR_BYTES CACHE)
unset(HAVE_HALFTRUCK_MONITOR_BYTES CACHE)
set(CMAKE_REQUIRED_INCLUDES ${PROJECT_SOURCE_DIR}/core/include ${CMAKE_CURRENT_SOURCE_DIR})
set(CMAKE_REQUIRED_FLAGS "-std=c++17")
set(CMAKE_REQUIRED_DEFINITIONS -DHALFTRUCK_C_SCALAR_${HALFTRUCK_C_SCALAR_UPPER})
set(CMAKE_EXTRA_INCLUDE_FILES c_api_instance.hpp)
set(CMAKE_REQUIRED_QUIET ON)
check_type_size("halftruck::c_api::Instance" HALFTRUCK_MONITOR_BYTES LANGUAGE CXX)
unset(CMAKE_EXTRA_INCLUDE_FILES)
unset(CMAKE_REQUIRED_FLAGS)
unset(CMAKE_REQUIRED_DEFINITIONS)
unset(CMAKE_REQUIRED_INCLUDES)
if(NOT HAVE_HALFTRUCK_MONITOR_BYTES)
  message(FATAL_ERROR "cannot measure the monitor's size for the C interface (see CMakeFiles/CMakeError.log)")
endif()
file(GLOB_RECURSE core_headers CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/core/include/halftruck/*.hpp
     ${CMAKE_CURRENT_SOURCE_DIR}/c_api_instance.hpp)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${core_headers})

set(config_dir ${CMAKE_CURRENT_BINARY_DIR}/include)
set(HALFTRUCK_C_CONFIG_HEADER ${config_dir}/halftruck/halftruck_config.h PARENT_SCOPE)
configure_file(halftruck_config.h.in ${config_dir}/halftruck/halftruck_config.h @ONLY)

add_library(halftruck_c STATIC halftruck_c.cpp)
target_include_directories(halftruck_c PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${config_dir}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_definitions(halftruck_c PRIVATE HALFTRUCK_C_SCALAR_${HALFTRUCK_C_SCALAR_UPPER})
target_link_libraries(halftruck_c PRIVATE halftruck_core)
set_target_properties(halftruck_c PROPERTIES EXPORT_NAME c)
# Its objects are C++ with C linkage: a C program links the C++ runtime's
# support it needs (none on the ECU: -fno-exceptions, no RTTI, no heap).
if(NOT CMAKE_CROSSCOMPILING)
  set_target_properties(halftruck_c PROPERTIES LINKER_LANGUAGE CXX)
endif()
add_library(halftruck::c ALIAS halftruck_c)
message(STATUS "halftruck C interface: ${HALFTRUCK_C_SCALAR}, monitor ${HALFTRUCK_MONITOR_BYTES} bytes")
