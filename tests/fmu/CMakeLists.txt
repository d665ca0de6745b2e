# FMU tests: every *_test.cpp -> fmu_<name> (ctest label fmu), fmu_bench.cpp -> fmu_bench.
# They use the .fmu files the build assembles (footfall_fmus), at FOOTFALL_FMU{2,3}_PATH.
add_library(footfall_fmu_tests INTERFACE)
# libzip: layout_test.cpp reads the archives itself (independently of the importer).
target_link_libraries(footfall_fmu_tests INTERFACE footfall::fmu footfall_fmu_pipeline footfall_fmu_plant_table
  footfall::model
  footfall_libzip ${CMAKE_DL_LIBS} Threads::Threads)
find_package(Threads REQUIRED)
include(${CMAKE_CURRENT_SOURCE_DIR}/test_fmu.cmake)
add_subdirectory(passthrough)
add_subdirectory(joint_pd)
add_subdirectory(echo)
footfall_add_folder(fmu footfall_fmu_tests)
file(GLOB fmu_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
foreach(src ${fmu_test_sources})
  get_filename_component(n ${src} NAME_WE)
  if(n MATCHES "_bench$")
    add_dependencies(${n} footfall_fmus)
  else()
    add_dependencies(fmu_${n} footfall_fmus)
  endif()
endforeach()

# The licenses folder's footfall.txt is the repository's LICENSE.
target_compile_definitions(fmu_self_contained_test PRIVATE
  FOOTFALL_LICENSE_FILE="${PROJECT_SOURCE_DIR}/LICENSE")
# The estimator slot's tests use the pass-through test FMUs (passthrough/).
foreach(t fmu_slot_test)
  target_compile_definitions(${t} PRIVATE
    FOOTFALL_PASSTHROUGH_FMU2="${FOOTFALL_PASSTHROUGH_FMU2_PATH}"
    FOOTFALL_PASSTHROUGH_FMU3="${FOOTFALL_PASSTHROUGH_FMU3_PATH}"
    FOOTFALL_PASSTHROUGH_FMU3_NOSTATE="${FOOTFALL_PASSTHROUGH_FMU3_NOSTATE_PATH}")
  add_dependencies(${t} footfall_test_fmus)
endforeach()
# The controller slot's tests use the joint PD test FMUs (joint_pd/).
target_compile_definitions(fmu_controller_slot_test PRIVATE
  FOOTFALL_JOINT_PD_FMU2="${FOOTFALL_JOINT_PD_FMU2_PATH}"
  FOOTFALL_JOINT_PD_FMU3="${FOOTFALL_JOINT_PD_FMU3_PATH}"
  FOOTFALL_PASSTHROUGH_FMU3="${FOOTFALL_PASSTHROUGH_FMU3_PATH}"
  FOOTFALL_ECHO_FMU3="${FOOTFALL_ECHO_FMU3_PATH}")
add_dependencies(fmu_controller_slot_test footfall_test_fmus)
# The generic slave with a toy model without feedthrough (compiled against fmu/src directly).
target_link_libraries(fmu_slave_test PRIVATE footfall_fmu_core)
target_include_directories(fmu_slave_test PRIVATE ${FOOTFALL_SOURCE_DIR}/fmu/src)
# keep_state_history on the plant's slave itself (compiled against fmu/src directly).
target_link_libraries(fmu_plant_history_test PRIVATE footfall_fmu_plant_core)
target_include_directories(fmu_plant_history_test PRIVATE ${FOOTFALL_SOURCE_DIR}/fmu/src)
