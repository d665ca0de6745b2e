# libFuzzer targets (clang only): configure with -DFOOTFALL_FUZZ=ON and the whole project
# compiled with -fsanitize=fuzzer-no-link,address,undefined; .ci/fuzz.sh does both.
# Every target <name> is tests/fuzz/<name>_fuzz.cpp with seed corpus tests/fuzz/corpus/<name>/
# (kept inputs include every crash found, as regression cases).
#
# footfall_add_fuzzer(NAME SOURCES a.cpp ... LIBS lib ...)  ->  executable fuzz_<NAME>
function(footfall_add_fuzzer name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(fuzz_${name} ${ARG_SOURCES})
  target_link_libraries(fuzz_${name} PRIVATE ${ARG_LIBS} footfall_options)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(fuzz_${name} PRIVATE FOOTFALL_SOURCE_DIR="${FOOTFALL_SOURCE_DIR}")
  set_property(GLOBAL APPEND PROPERTY FOOTFALL_FUZZERS fuzz_${name})
endfunction()

# Input surfaces: scenario files and URDF -> model.
include(${CMAKE_CURRENT_SOURCE_DIR}/inputs.cmake OPTIONAL)
# FMU call sequences (FMI 2 and FMI 3).
include(${CMAKE_CURRENT_SOURCE_DIR}/fmu.cmake OPTIONAL)

get_property(fuzzers GLOBAL PROPERTY FOOTFALL_FUZZERS)
add_custom_target(footfall_fuzzers DEPENDS ${fuzzers})
