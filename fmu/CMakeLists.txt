# footfall fmu: the estimator + event FSM and the quadruped plant as FMI 2.0 and FMI 3.0
# co-simulation FMUs, and the framework's own importer (footfall_fmu).
#
#   footfall_fmu_table       the generic table machinery (fmi_table.hpp) and the estimator's
#                            variable table (single source of truth; Eigen only)
#   footfall_fmu_pipeline    SensorSample -> RigidBodyTerms -> Estimator (in-process path)
#   footfall_fmu_core        the generic slave's non-template part (slave.hpp: mode machine,
#                            logging, clock), the URDF parameter's loader, the estimator's hooks
#   footfall_fmu_plant_table the plant FMU's variable table; footfall_fmu_plant_core its hooks
#   <id>_binary              -> fmi<v>/<id>/binaries/<platform>/<id>.so for the ids
#                            footfall_estimator, footfall_estimator_fmi3, footfall_plant,
#                            footfall_plant_fmi3 (FMI 2: linux64, FMI 3: x86_64-linux)
#   footfall_fmu_generate    host tool: modelDescription.xml + documentation from a model's table
#   footfall_fmus            builds ${CMAKE_BINARY_DIR}/<id>.fmu for the four
#   footfall_fmu             the importer (libzip + dlopen), FmuEstimator and FmuPlant
# libzip: Debian's libzip-config.cmake fails unless libzip-tools is installed (its targets
# file checks for /usr/bin/zipcmp), so find the library and header directly.
find_path(FOOTFALL_LIBZIP_INCLUDE_DIR zip.h REQUIRED)
find_library(FOOTFALL_LIBZIP_LIBRARY NAMES zip REQUIRED)
add_library(footfall_libzip INTERFACE)
target_include_directories(footfall_libzip SYSTEM INTERFACE ${FOOTFALL_LIBZIP_INCLUDE_DIR})
target_link_libraries(footfall_libzip INTERFACE ${FOOTFALL_LIBZIP_LIBRARY})

add_library(footfall_fmu_table STATIC src/fmi_table.cpp src/variables.cpp)
target_include_directories(footfall_fmu_table PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(footfall_fmu_table PUBLIC footfall::estimator PRIVATE footfall_options)

add_library(footfall_fmu_pipeline STATIC src/sensor_estimator.cpp src/signals.cpp
            src/trunk_state_filter.cpp)
target_link_libraries(footfall_fmu_pipeline
  PUBLIC footfall_fmu_table footfall::model_core footfall::estimator PRIVATE footfall_options)

add_library(footfall_fmu_core STATIC src/slave.cpp src/robot_files.cpp src/estimator_model.cpp)
target_link_libraries(footfall_fmu_core PUBLIC footfall_fmu_pipeline ${CMAKE_DL_LIBS}
  PRIVATE footfall_options)
set_target_properties(footfall_fmu_core PROPERTIES CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)

# The plant FMU's table (Eigen and the model's Simbody-free headers only: the generator runs
# it) and its model hooks (the whole plant: Simbody, CVODE).
add_library(footfall_fmu_plant_table STATIC src/plant_variables.cpp)
target_include_directories(footfall_fmu_plant_table PUBLIC
  $<TARGET_PROPERTY:footfall_model_core,INTERFACE_INCLUDE_DIRECTORIES>)
target_link_libraries(footfall_fmu_plant_table PUBLIC footfall_fmu_table Eigen3::Eigen
  PRIVATE footfall_options)
add_library(footfall_fmu_plant_core STATIC src/plant_model.cpp)
target_link_libraries(footfall_fmu_plant_core PUBLIC footfall_fmu_core footfall_fmu_plant_table
  footfall::model PRIVATE footfall_options)
set_target_properties(footfall_fmu_plant_core PROPERTIES CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)

add_executable(footfall_fmu_generate tools/generate_fmu_files.cpp)
target_link_libraries(footfall_fmu_generate PRIVATE footfall_fmu_table footfall_fmu_plant_table
  footfall_options)

set(FOOTFALL_FMU_URDF ${FOOTFALL_SOURCE_DIR}/model/urdf/cheetah3.urdf)
set(FOOTFALL_FMU_FILES "")
# One FMU: model (estimator / plant, the generator's name), its FMI version v, the
# modelIdentifier id, the model's hooks library core. Sets FOOTFALL_<MODEL>_FMU<v>_PATH.
# Platform folders as the standards name them for 64-bit Linux: FMI 2.0.x section 2.3
# "linux64", FMI 3.0 section 2.5.1.4 the platform tuple "x86_64-linux".
# compiled_in: files owned by the packages whose code is compiled into the binary (a header of
# a header-only library, a static archive), "|"-separated, for the FMU's licenses folder.
function(footfall_add_fmu model v id core compiled_in)
  if(v EQUAL 2)
    set(platform linux64)
  else()
    set(platform x86_64-linux)
  endif()
  set(stage ${CMAKE_CURRENT_BINARY_DIR}/fmi${v}/${id})
  set(fmu_file ${CMAKE_BINARY_DIR}/${id}.fmu)
  set(bin ${id}_binary)
  add_library(${bin} SHARED src/${model}_fmi${v}.cpp)
  target_link_libraries(${bin} PRIVATE ${core} footfall_options)
  set_target_properties(${bin} PROPERTIES
    PREFIX "" OUTPUT_NAME ${id}
    LIBRARY_OUTPUT_DIRECTORY ${stage}/binaries/${platform}
    BUILD_WITH_INSTALL_RPATH ON INSTALL_RPATH "$ORIGIN"
    CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON
    LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/fmi${v}.map)
  # The estimator links only footfall_model_core (Eigen, urdfdom): with --no-undefined a call
  # into the Simbody plant would fail its link. The plant needs Simbody's shared libraries
  # (bundled next to it below); --as-needed records only the libraries a binary uses.
  # --exclude-libs ALL: every symbol from a static archive (CVODE, footfall's own) is local,
  # so CVODE's calls bind inside the binary and libSimTKmath's old SUNDIALS copies cannot
  # interpose; with the version script only the fmi2* / fmi3* functions are exported.
  # --disable-new-dtags: DT_RPATH $ORIGIN also serves the bundled libraries' dependencies.
  target_link_options(${bin} PRIVATE -Wl,--as-needed -Wl,--no-undefined -Wl,--exclude-libs,ALL
    -Wl,--disable-new-dtags -Wl,--version-script=${CMAKE_CURRENT_SOURCE_DIR}/src/fmi${v}.map)
  add_custom_command(OUTPUT ${fmu_file}
    COMMAND ${CMAKE_COMMAND} -E rm -rf ${stage}/resources ${stage}/documentation
            ${stage}/modelDescription.xml
    COMMAND footfall_fmu_generate ${v} ${id} ${stage} ${model}
    COMMAND ${CMAKE_COMMAND} -E copy ${FOOTFALL_FMU_URDF} ${stage}/resources/cheetah3.urdf
    COMMAND ${CMAKE_COMMAND} -DBINARY=$<TARGET_FILE:${bin}> -DDOC=${stage}/documentation
            -DPROJECT_LICENSE=${PROJECT_SOURCE_DIR}/LICENSE "-DCOMPILED_IN=${compiled_in}"
            -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/bundle_libs.cmake
    COMMAND ${CMAKE_COMMAND} -E rm -f ${fmu_file}
    COMMAND ${CMAKE_COMMAND} -E chdir ${stage} ${CMAKE_COMMAND} -E tar cf ${fmu_file}
            --format=zip modelDescription.xml binaries/${platform} resources documentation
    DEPENDS ${bin} footfall_fmu_generate ${FOOTFALL_FMU_URDF}
            ${CMAKE_CURRENT_SOURCE_DIR}/cmake/bundle_libs.cmake ${PROJECT_SOURCE_DIR}/LICENSE
    COMMENT "Assembling ${id}.fmu (FMI ${v}.0 co-simulation)"
    VERBATIM)
  set(FOOTFALL_FMU_FILES ${FOOTFALL_FMU_FILES} ${fmu_file} PARENT_SCOPE)
  string(TOUPPER ${model} M)
  set(FOOTFALL_${M}_FMU${v}_PATH ${fmu_file} PARENT_SCOPE)
endfunction()
# Compiled in: Eigen (header-only) in both; SUNDIALS CVODE (static) in the plant.
get_target_property(eigen_include Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
list(GET eigen_include 0 eigen_include)
set(eigen_file ${eigen_include}/Eigen/Core)
if(NOT EXISTS ${eigen_file})
  message(FATAL_ERROR "Eigen's header ${eigen_file} not found (for the FMUs' licenses)")
endif()
find_package(SUNDIALS 6 REQUIRED)  # its imported targets are local to model/
set(cvode_file $<TARGET_FILE:SUNDIALS::cvode_static>)
footfall_add_fmu(estimator 2 footfall_estimator footfall_fmu_core "${eigen_file}")
footfall_add_fmu(estimator 3 footfall_estimator_fmi3 footfall_fmu_core "${eigen_file}")
footfall_add_fmu(plant 2 footfall_plant footfall_fmu_plant_core "${eigen_file}|${cvode_file}")
footfall_add_fmu(plant 3 footfall_plant_fmi3 footfall_fmu_plant_core "${eigen_file}|${cvode_file}")
set(FOOTFALL_FMU2_PATH ${FOOTFALL_ESTIMATOR_FMU2_PATH})
set(FOOTFALL_FMU3_PATH ${FOOTFALL_ESTIMATOR_FMU3_PATH})
set(FOOTFALL_FMU2_PATH ${FOOTFALL_FMU2_PATH} PARENT_SCOPE)
set(FOOTFALL_FMU3_PATH ${FOOTFALL_FMU3_PATH} PARENT_SCOPE)
set(FOOTFALL_PLANT_FMU2_PATH ${FOOTFALL_PLANT_FMU2_PATH} PARENT_SCOPE)
set(FOOTFALL_PLANT_FMU3_PATH ${FOOTFALL_PLANT_FMU3_PATH} PARENT_SCOPE)
add_custom_target(footfall_fmus ALL DEPENDS ${FOOTFALL_FMU_FILES})
install(FILES ${FOOTFALL_FMU_FILES} DESTINATION ${CMAKE_INSTALL_DATADIR}/footfall/fmu)

# The importer.
add_library(footfall_fmu STATIC src/importer.cpp src/xml.cpp src/fmu_estimator.cpp
            src/fmu_plant.cpp src/slot.cpp src/slot_estimator.cpp src/slot_controller.cpp)
add_library(footfall::fmu ALIAS footfall_fmu)
target_link_libraries(footfall_fmu PUBLIC footfall_fmu_pipeline footfall_fmu_table
  PRIVATE footfall_fmu_plant_table footfall_libzip ${CMAKE_DL_LIBS} footfall_options)
# Where the build puts the FMUs (for tests and tools).
target_compile_definitions(footfall_fmu PUBLIC
  FOOTFALL_FMU2_PATH="${FOOTFALL_FMU2_PATH}" FOOTFALL_FMU3_PATH="${FOOTFALL_FMU3_PATH}"
  FOOTFALL_PLANT_FMU2_PATH="${FOOTFALL_PLANT_FMU2_PATH}"
  FOOTFALL_PLANT_FMU3_PATH="${FOOTFALL_PLANT_FMU3_PATH}")
