# The test FMUs' build rule (passthrough/, joint_pd/).
# footfall_test_fmu(STEM ID VERSION [DEFINE]): in the calling directory, builds
# STEM_fmi<VERSION>.cpp (the model) with the test FMUs' skeleton
# test_fmu_skeleton/fmi<VERSION>_skeleton.cpp (the standard's C API) as ID (with the compile
# definition DEFINE if given) and assembles
# ${CMAKE_BINARY_DIR}/tests/ID.fmu with modelDescription_fmi<VERSION>.xml, its
# modelIdentifier set to ID; appends the .fmu to FOOTFALL_TEST_FMUS there. With
# FOOTFALL_TEST_FMU_STATES set in the calling directory (a model that saves, Model::save) and
# no DEFINE FOOTFALL_TEST_FMU_WITHOUT_STATE_FUNCTIONS, the modelDescription's
# canGetAndSetFMUState and canSerializeFMUState become "true".
set(FOOTFALL_TEST_FMU_SKELETON_DIR ${CMAKE_CURRENT_LIST_DIR}/test_fmu_skeleton)
function(footfall_test_fmu stem id v)
  if(v EQUAL 2)
    set(platform linux64)
  else()
    set(platform x86_64-linux)
  endif()
  set(stage ${CMAKE_CURRENT_BINARY_DIR}/${id})
  set(fmu_file ${CMAKE_BINARY_DIR}/tests/${id}.fmu)
  add_library(${id} SHARED ${stem}_fmi${v}.cpp
              ${FOOTFALL_TEST_FMU_SKELETON_DIR}/fmi${v}_skeleton.cpp)
  set(define "")
  if(ARGC GREATER 3)
    set(define ${ARGV3})
    target_compile_definitions(${id} PRIVATE ${define})
  endif()
  target_include_directories(${id} PRIVATE ${FOOTFALL_SOURCE_DIR}/fmu/include
                             ${FOOTFALL_TEST_FMU_SKELETON_DIR})
  target_link_libraries(${id} PRIVATE footfall_options)
  set_target_properties(${id} PROPERTIES PREFIX "" OUTPUT_NAME ${id}
    LIBRARY_OUTPUT_DIRECTORY ${stage}/binaries/${platform}
    CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
  # Only the fmi2* / fmi3* functions are exported (fmu/'s version scripts).
  target_link_options(${id} PRIVATE -Wl,--no-undefined
    -Wl,--version-script=${FOOTFALL_SOURCE_DIR}/fmu/src/fmi${v}.map)
  set_property(TARGET ${id} APPEND PROPERTY LINK_DEPENDS ${FOOTFALL_SOURCE_DIR}/fmu/src/fmi${v}.map)
  set(md_in ${CMAKE_CURRENT_SOURCE_DIR}/modelDescription_fmi${v}.xml)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${md_in})
  file(READ ${md_in} md)
  string(REGEX REPLACE "modelIdentifier=\"[^\"]*\"" "modelIdentifier=\"${id}\""
         md "${md}")
  if(FOOTFALL_TEST_FMU_STATES AND NOT define STREQUAL "FOOTFALL_TEST_FMU_WITHOUT_STATE_FUNCTIONS")
    string(REGEX REPLACE "(canGetAndSetFMU[sS]tate|canSerializeFMU[sS]tate)=\"false\"" "\\1=\"true\""
           md "${md}")
  endif()
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/${id}_modelDescription.xml "${md}")
  add_custom_command(OUTPUT ${fmu_file}
    COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_BINARY_DIR}/${id}_modelDescription.xml
            ${stage}/modelDescription.xml
    COMMAND ${CMAKE_COMMAND} -E rm -f ${fmu_file}
    COMMAND ${CMAKE_COMMAND} -E chdir ${stage} ${CMAKE_COMMAND} -E tar cf ${fmu_file}
            --format=zip modelDescription.xml binaries/${platform}
    DEPENDS ${id} ${CMAKE_CURRENT_BINARY_DIR}/${id}_modelDescription.xml
    COMMENT "Assembling ${id}.fmu (test FMU, FMI ${v}.0 co-simulation)"
    VERBATIM)
  set(FOOTFALL_TEST_FMUS ${FOOTFALL_TEST_FMUS} ${fmu_file} PARENT_SCOPE)
endfunction()
