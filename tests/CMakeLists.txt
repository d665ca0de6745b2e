# Tests mirror the source folders: tests/<folder>/*_test.cpp, one ctest entry per gtest case
# group; benchmarks are tests/<folder>/*_bench.cpp (built, not run by ctest).
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
include(GoogleTest)

# footfall_add_test(NAME SOURCES a.cpp b.cpp LIBS lib1 lib2 [LABELS l])
function(footfall_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest_main footfall_options)
  target_compile_definitions(${name} PRIVATE FOOTFALL_SOURCE_DIR="${FOOTFALL_SOURCE_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 TEST_PREFIX "${ARG_LABELS}/"
                       PROPERTIES LABELS "${ARG_LABELS}")
endfunction()

# footfall_add_bench(NAME SOURCES a.cpp LIBS lib1)
function(footfall_add_bench name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} benchmark::benchmark footfall_options)
  target_compile_definitions(${name} PRIVATE FOOTFALL_SOURCE_DIR="${FOOTFALL_SOURCE_DIR}")
endfunction()

# footfall_add_folder(PREFIX LIB): every *_test.cpp in the calling folder becomes the gtest
# executable PREFIX_<name>, every *_bench.cpp the benchmark executable <name>, linked to LIB.
function(footfall_add_folder prefix lib)
  file(GLOB tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
  foreach(src ${tests})
    get_filename_component(n ${src} NAME_WE)
    footfall_add_test(${prefix}_${n} SOURCES ${src} LIBS ${lib} LABELS ${prefix})
  endforeach()
  file(GLOB benches CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
  foreach(src ${benches})
    get_filename_component(n ${src} NAME_WE)
    footfall_add_bench(${n} SOURCES ${src} LIBS ${lib})
  endforeach()
endfunction()

foreach(dir estimator model control fmu scenarios)
  add_subdirectory(${dir})
endforeach()

# Sweeps on a real single-node Slurm (tests/slurm/sweep_test.sh starts munged, slurmctld and
# slurmd under a temporary directory and stops them by their pid files). Skipped (exit 77,
# with the reason) unless run as root with slurm-wlm and munge installed; .ci/run installs them.
add_test(NAME slurm/sweep
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm/sweep_test.sh $<TARGET_FILE:footfall>)
set_tests_properties(slurm/sweep PROPERTIES LABELS slurm SKIP_RETURN_CODE 77 TIMEOUT 1200)

# The installed tree (cmake --install to a temporary prefix, moved elsewhere): data found next
# to the program, the suite and the FMU backend run, the consumer example builds against the
# CMake package, pkg-config works (tests/install/install_test.sh).
add_test(NAME install/prefix
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install/install_test.sh ${FOOTFALL_SOURCE_DIR}
                 ${CMAKE_BINARY_DIR})
set_tests_properties(install/prefix PROPERTIES LABELS install TIMEOUT 900)
