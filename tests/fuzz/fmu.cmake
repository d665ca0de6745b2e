# FMU call sequences: random orders of the FMI 2 and FMI 3 API with random values.
# Included by tests/fuzz/CMakeLists.txt. Each fuzzer compiles the version's C API
# (fmu/src/estimator_fmi<v>.cpp: fmi<v>_api_impl.hpp for the estimator) into the executable and
# links the generic slave and the estimator model
# (footfall_fmu_core): no FMU shared library, no dlopen. The byte-program reader shared by both
# is tests/fmu/fmi_fuzz_program.hpp; seed corpora in corpus/fmi<v>_calls/ (written by
# tests/fmu/make_fmi_fuzz_seeds.py, plus every crash found, as regression cases).
#
# The instances' resource location: a staged folder holding only cheetah3.urdf, so that a fuzzed
# `urdf` parameter can name no other file.
set(FOOTFALL_FUZZ_FMU_RESOURCES ${CMAKE_CURRENT_BINARY_DIR}/fmu_resources)
configure_file(${FOOTFALL_SOURCE_DIR}/model/urdf/cheetah3.urdf
               ${FOOTFALL_FUZZ_FMU_RESOURCES}/cheetah3.urdf COPYONLY)
foreach(v 2 3)
  footfall_add_fuzzer(fmi${v}_calls
    SOURCES fmi${v}_calls_fuzz.cpp ${FOOTFALL_SOURCE_DIR}/fmu/src/estimator_fmi${v}.cpp
    LIBS footfall_fmu_core)
  target_include_directories(fuzz_fmi${v}_calls PRIVATE ${FOOTFALL_SOURCE_DIR}/tests/fmu)
  target_compile_definitions(fuzz_fmi${v}_calls PRIVATE
    FOOTFALL_FUZZ_FMU_RESOURCES="${FOOTFALL_FUZZ_FMU_RESOURCES}")
endforeach()
