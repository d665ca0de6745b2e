# footfall_scenarios: the master loop, scenario runs, metrics and outputs; and the `footfall`
# command-line program.
find_package(CLI11 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(NLopt REQUIRED)  # footfall tune (Debian libnlopt-dev: target NLopt::nlopt)

file(GLOB FOOTFALL_SCENARIOS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
# build_info.cpp: version and git revision, regenerated at every build (written only when it
# changes; cmake/build_info.cmake).
set(FOOTFALL_BUILD_INFO ${CMAKE_CURRENT_BINARY_DIR}/build_info.cpp)
add_custom_target(footfall_build_info
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${FOOTFALL_SOURCE_DIR} -DVERSION=${PROJECT_VERSION}
          -DOUT=${FOOTFALL_BUILD_INFO} -P ${FOOTFALL_SOURCE_DIR}/cmake/build_info.cmake
  BYPRODUCTS ${FOOTFALL_BUILD_INFO}
  COMMENT "footfall build info (version, git revision)" VERBATIM)
add_library(footfall_scenarios STATIC ${FOOTFALL_SCENARIOS_SOURCES} ${FOOTFALL_BUILD_INFO})
add_dependencies(footfall_scenarios footfall_build_info)
add_library(footfall::scenarios ALIAS footfall_scenarios)
target_include_directories(footfall_scenarios PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(footfall_scenarios PUBLIC footfall::model footfall::control footfall::fmu
                      PRIVATE footfall_options)
add_dependencies(footfall_scenarios footfall_fmus)  # `estimator: fmu` loads the built FMUs
target_compile_definitions(footfall_scenarios PRIVATE
  FOOTFALL_SUITE_DIR="${FOOTFALL_SOURCE_DIR}/scenarios/suite")
target_link_libraries(footfall_scenarios PRIVATE yaml-cpp NLopt::nlopt footfall_libzip)  # libzip: fmu_check.cpp

add_executable(footfall app/main.cpp)
target_link_libraries(footfall PRIVATE footfall::scenarios CLI11::CLI11 footfall_options)
install(TARGETS footfall RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY suite sweeps DESTINATION ${CMAKE_INSTALL_DATADIR}/footfall
        FILES_MATCHING PATTERN "*.yaml")
