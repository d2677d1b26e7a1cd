# Translation units for static analysis only (scripts/lib/static_analysis.sh):
# the core's templates used in double, float and fixed point (core_*.cpp), and
# the host's platform compiled alone (the tool's library takes it in a unity
# batch, whose command clang-tidy cannot map back to the file). Not built by
# default: clang-tidy reads their commands from compile_commands.json, and
# `cmake --build --preset host --target halftruck_static_analysis` compiles them.
add_library(halftruck_static_analysis OBJECT EXCLUDE_FROM_ALL core_double.cpp core_float.cpp core_fixed.cpp
            ${PROJECT_SOURCE_DIR}/platform/host/replay_platform.cpp)
target_link_libraries(halftruck_static_analysis PRIVATE halftruck_core halftruck_platform)
target_include_directories(halftruck_static_analysis PRIVATE ${PROJECT_SOURCE_DIR}/platform/host)
target_compile_options(halftruck_static_analysis PRIVATE -Wmissing-declarations)
set_target_properties(halftruck_static_analysis PROPERTIES UNITY_BUILD OFF)
