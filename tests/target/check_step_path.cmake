# Fails when the object file of the model's step (step_path.cpp) needs a
# double-precision routine or a libm function: the ECUs have no double-precision
# hardware, and a libm call per evaluation is a call and a range reduction.
execute_process(COMMAND ${NM} -u ${OBJECT} OUTPUT_VARIABLE symbols RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${NM} failed on ${OBJECT}")
endif()
set(found "")
string(REPLACE "\n" ";" lines "${symbols}")
foreach(line IN LISTS lines)
  string(REGEX REPLACE "^[ \t]*U[ \t]+" "" name "${line}")
  if(name STREQUAL "")
    continue()
  endif()
  # Soft double: __aeabi_dadd, __aeabi_dmul, __aeabi_ddiv, __aeabi_dcmp*, __aeabi_d2*,
  # conversions to double (__aeabi_i2d, __aeabi_f2d, __aeabi_l2d, ...) and the
  # libgcc names (__adddf3, __muldf3, __floatsidf, ...).
  if(name MATCHES "^__aeabi_d" OR name MATCHES "^__aeabi_[a-z0-9]*2d$" OR name MATCHES "^__[a-z0-9]*df[0-9a-z]*$")
    list(APPEND found "${name}")
  endif()
  # libm, single and double precision, and newlib's kernels.
  if(name MATCHES "^(sin|cos|tan|asin|acos|atan|atan2|sqrt|exp|exp2|log|log2|log10|pow|fmod|floor|ceil|round|lround|hypot|sincos)f?$"
     OR name MATCHES "^__(ieee754|kernel)_")
    list(APPEND found "${name}")
  endif()
endforeach()
if(found)
  message(FATAL_ERROR "${OBJECT}: the model's step needs ${found}")
endif()
message(STATUS "${OBJECT}: no double-precision routine and no libm function in the model's step")
