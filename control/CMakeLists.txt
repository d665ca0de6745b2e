# footfall_control: gait scheduler, swing impedance, QP balance controller, timed and
# event-based leg logic. Links Eigen and the estimator's interface types only (never the
# plant), so the controller can run against any plant or the real robot.
file(GLOB FOOTFALL_CONTROL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(footfall_control STATIC ${FOOTFALL_CONTROL_SOURCES})
add_library(footfall::control ALIAS footfall_control)
target_include_directories(footfall_control PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
set_target_properties(footfall_control PROPERTIES EXPORT_NAME control)
install(TARGETS footfall_control EXPORT footfallTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
target_link_libraries(footfall_control PUBLIC Eigen3::Eigen footfall::estimator
  PRIVATE footfall_options)
