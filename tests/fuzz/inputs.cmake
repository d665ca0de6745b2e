# Input surfaces: the scenario-file parser and the URDF -> RobotDescription loader.
# Included by tests/fuzz/CMakeLists.txt; seed corpora in corpus/<name>/, dictionaries <name>.dict.
footfall_add_fuzzer(scenario_file SOURCES scenario_file_fuzz.cpp LIBS footfall::scenarios)
footfall_add_fuzzer(urdf SOURCES urdf_fuzz.cpp LIBS footfall::model)

# footfall_scenarios depends on the built FMUs (footfall_fmus), whose shared libraries link
# with -Wl,--no-undefined. Under clang's static sanitizer runtimes and -fsanitize=fuzzer-no-link
# the __asan_* / __ubsan_* / __sanitizer_cov_* symbols are only defined by the executable that
# loads them, so in a fuzz build the FMU libraries must allow them undefined (-z undefs, given
# after --no-undefined, wins). The fuzzers never load these FMUs.
foreach(bin footfall_estimator_binary footfall_estimator_fmi3_binary footfall_plant_binary
            footfall_plant_fmi3_binary)
  if(TARGET ${bin})
    target_link_options(${bin} PRIVATE -Wl,-z,undefs)
  endif()
endforeach()
