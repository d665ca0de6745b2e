# Two targets, so the dependency rule holds by construction:
#   footfall_model_core  (Eigen + urdfdom) URDF (urdfdom) -> RobotDescription, the estimator's
#                        rigid-body terms, terrain, the penalty contact law, sensors and their
#                        faults. The estimator FMU links only this: it cannot reach Simbody.
#   footfall_model       the plant: RobotDescription -> Simbody MultibodySystem with the
#                        terrain contact, CVODE integration between 1 kHz samples, the sampled
#                        plant unit and its state snapshots; the Eigen right-hand side.
find_package(Simbody 3.7 REQUIRED)
find_package(SUNDIALS 6 REQUIRED)
find_package(urdfdom REQUIRED)
# TinyXML (Debian libtinyxml-dev, a dependency of liburdfdom-dev) reads the URDF's
# <transmission> extension, which urdfdom ignores (robot_description.hpp).
find_path(TINYXML_INCLUDE_DIR tinyxml.h REQUIRED)
find_library(TINYXML_LIBRARY NAMES tinyxml REQUIRED)

# The core's sources: Simbody-free, and nothing in them calls the plant (the estimator FMU's
# link with --no-undefined fails otherwise).
set(FOOTFALL_MODEL_CORE_SOURCES src/robot_description.cpp src/urdf_transmission.cpp
    src/robot_variants.cpp src/rigid_body_terms.cpp
    src/terrain.cpp src/contact.cpp src/sensors.cpp src/sensor_faults.cpp src/data_paths.cpp
    src/plant_parameters.cpp src/terrain_text.cpp src/leg_map_text.cpp)
list(TRANSFORM FOOTFALL_MODEL_CORE_SOURCES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/)
file(GLOB FOOTFALL_MODEL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
list(REMOVE_ITEM FOOTFALL_MODEL_SOURCES ${FOOTFALL_MODEL_CORE_SOURCES})
# Only model/src/sim_*.cpp include Simbody, and they are compiled as C++17: Simbody 3.7's
# headers do not compile as C++20 with GCC 12 (SimTK index types' operator== is ambiguous
# with C++20's reversed candidates; GCC 13 implements the P2468 fix). Public headers are
# Simbody-free, so everything else stays C++20.
file(GLOB FOOTFALL_MODEL_SIMBODY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/sim_*.cpp)
# They are also compiled without NDEBUG: Debian's Simbody is built without it, and SimTK's
# StateImpl has debug-only members, so an NDEBUG build of inline SimTK code disagrees with
# the library about the layout (it crashed in ListOfDependents::notePrerequisiteChange).
set_source_files_properties(${FOOTFALL_MODEL_SIMBODY_SOURCES} PROPERTIES
  COMPILE_OPTIONS "-std=c++17;-UNDEBUG")

add_library(footfall_model_core STATIC ${FOOTFALL_MODEL_CORE_SOURCES})
add_library(footfall::model_core ALIAS footfall_model_core)
target_include_directories(footfall_model_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_include_directories(footfall_model_core SYSTEM PRIVATE ${urdfdom_INCLUDE_DIRS}
  ${TINYXML_INCLUDE_DIR})
target_link_libraries(footfall_model_core PUBLIC footfall::estimator Eigen3::Eigen
  PRIVATE ${urdfdom_LIBRARIES} ${TINYXML_LIBRARY} footfall_options)
set_target_properties(footfall_model_core PROPERTIES EXPORT_NAME model_core)
# The source tree's model/ (embedded URDF) for programs run from the build tree; an installed
# footfall finds <prefix>/share/footfall instead (data_paths.hpp).
target_compile_definitions(footfall_model_core PRIVATE
  FOOTFALL_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}")

add_library(footfall_model STATIC ${FOOTFALL_MODEL_SOURCES})
add_library(footfall::model ALIAS footfall_model)
set_target_properties(footfall_model PROPERTIES EXPORT_NAME model)
install(TARGETS footfall_model_core footfall_model EXPORT footfallTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES urdf/cheetah3.urdf DESTINATION ${CMAKE_INSTALL_DATADIR}/footfall/urdf)
# Link-order trap: libSimTKmath.so exports an old
# SUNDIALS (N_V*, Dense*). Linking SUNDIALS 6 *statically* binds CVODE's own calls inside the
# executable, so SimTK's copies can never interpose. Never use SimTK::CPodesIntegrator here.
# LinkOrder.CvodeDenseSolverWorksBesideSimTK (tests/model/pendulum_test.cpp) fails if this
# ever regresses.
target_link_libraries(footfall_model
  PUBLIC footfall_model_core
  PRIVATE SUNDIALS::cvode_static SimTKsimbody SimTKmath SimTKcommon footfall_options)
