# The test FMUs of the estimator slot (fmu/include/footfall/fmu/slot_estimator.hpp): a
# schedule pass-through contact estimator as an FMI 3.0 and an FMI 2.0 co-simulation FMU,
# each a shared library built from the standard's C API (footfall's own declarations of it,
# fmu/include/footfall/fmu/footfall_fmi{2,3}.h) plus a hand-written modelDescription.xml,
# zipped the way fmu/ packages footfall's FMUs, with the binary in the standard's platform
# folder (FMI 2: binaries/linux64, FMI 3: binaries/x86_64-linux):
#   ${CMAKE_BINARY_DIR}/tests/passthrough_contact_fmi3.fmu, .../passthrough_contact_fmi2.fmu
# and the FMI 3 one without the six FMU-state functions (passthrough_contact_fmi3_nostate.fmu:
# the standard requires them, but exporters leave them out when canGetAndSetFMUState is false,
# and the importer must still load such an FMU).
set(FOOTFALL_TEST_FMUS "")

# footfall_test_fmu(ID VERSION [DEFINE]): builds passthrough_fmi<VERSION>.cpp as ID (with the
# compile definition DEFINE if given) and assembles ${CMAKE_BINARY_DIR}/tests/ID.fmu with
# modelDescription_fmi<VERSION>.xml, its modelIdentifier set to ID.
function(footfall_test_fmu id v)
  if(v EQUAL 2)
    set(platform linux64)
  else()
    set(platform x86_64-linux)
  endif()
  set(stage ${CMAKE_CURRENT_BINARY_DIR}/${id})
  set(fmu_file ${CMAKE_BINARY_DIR}/tests/${id}.fmu)
  add_library(${id} SHARED passthrough_fmi${v}.cpp)
  if(ARGC GREATER 2)
    target_compile_definitions(${id} PRIVATE ${ARGV2})
  endif()
  target_include_directories(${id} PRIVATE ${FOOTFALL_SOURCE_DIR}/fmu/include)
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
  string(REPLACE "modelIdentifier=\"passthrough_contact_fmi${v}\"" "modelIdentifier=\"${id}\""
         md "${md}")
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

footfall_test_fmu(passthrough_contact_fmi3 3)
footfall_test_fmu(passthrough_contact_fmi2 2)
footfall_test_fmu(passthrough_contact_fmi3_nostate 3 FOOTFALL_PASSTHROUGH_WITHOUT_STATE_FUNCTIONS)
set(FOOTFALL_PASSTHROUGH_FMU3_PATH ${CMAKE_BINARY_DIR}/tests/passthrough_contact_fmi3.fmu
    CACHE INTERNAL "test FMU")
set(FOOTFALL_PASSTHROUGH_FMU2_PATH ${CMAKE_BINARY_DIR}/tests/passthrough_contact_fmi2.fmu
    CACHE INTERNAL "test FMU")
set(FOOTFALL_PASSTHROUGH_FMU3_NOSTATE_PATH
    ${CMAKE_BINARY_DIR}/tests/passthrough_contact_fmi3_nostate.fmu CACHE INTERNAL "test FMU")
add_custom_target(footfall_test_fmus ALL DEPENDS ${FOOTFALL_TEST_FMUS})
