# FMU call sequences: random orders of the FMI 2 and FMI 3 API with random values, on the
# estimator (fmi<v>_calls) and the plant (plant_fmi<v>_calls). Included by
# tests/fuzz/CMakeLists.txt. Each fuzzer compiles the version's C API for its model
# (fmu/src/<model>_fmi<v>.cpp: fmi<v>_api_impl.hpp) into the executable and links the generic
# slave and the model (footfall_fmu_core, footfall_fmu_plant_core): no FMU shared library, no
# dlopen. Both models share the harness fmi<v>_calls_fuzz.cpp (compiled with
# FOOTFALL_FUZZ_PLANT for the plant: tests/fmu/fmi_fuzz_model.hpp) and the byte-program reader
# tests/fmu/fmi_fuzz_program.hpp; seed corpora in corpus/<target>/ (written by
# tests/fmu/make_fmi_fuzz_seeds.py, plus every crash found, as regression cases).
#
# The instances' resource location: a staged folder holding only cheetah3.urdf, so that a fuzzed
# `urdf` parameter can name no other file.
set(FOOTFALL_FUZZ_FMU_RESOURCES ${CMAKE_CURRENT_BINARY_DIR}/fmu_resources)
configure_file(${FOOTFALL_SOURCE_DIR}/model/urdf/cheetah3.urdf
               ${FOOTFALL_FUZZ_FMU_RESOURCES}/cheetah3.urdf COPYONLY)
foreach(v 2 3)
  foreach(model estimator plant)
    if(model STREQUAL "plant")
      set(name plant_fmi${v}_calls)
      set(lib footfall_fmu_plant_core)
    else()
      set(name fmi${v}_calls)
      set(lib footfall_fmu_core)
    endif()
    footfall_add_fuzzer(${name}
      SOURCES fmi${v}_calls_fuzz.cpp ${FOOTFALL_SOURCE_DIR}/fmu/src/${model}_fmi${v}.cpp
      LIBS ${lib})
    target_include_directories(fuzz_${name} PRIVATE ${FOOTFALL_SOURCE_DIR}/tests/fmu)
    target_compile_definitions(fuzz_${name} PRIVATE
      FOOTFALL_FUZZ_FMU_RESOURCES="${FOOTFALL_FUZZ_FMU_RESOURCES}")
    if(model STREQUAL "plant")
      target_compile_definitions(fuzz_${name} PRIVATE FOOTFALL_FUZZ_PLANT)
    endif()
  endforeach()
endforeach()
