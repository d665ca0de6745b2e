# footfall_estimator: momentum observers, foot forces, contact-model fusion, event FSM, and the
# trunk state estimator (state_estimator.cpp: Kalman filter over trunk and foot positions).
# Links Eigen only (so it can be packaged as an FMU and tested without the plant).
file(GLOB FOOTFALL_ESTIMATOR_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(footfall_estimator STATIC ${FOOTFALL_ESTIMATOR_SOURCES})
add_library(footfall::estimator ALIAS footfall_estimator)
target_include_directories(footfall_estimator PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
set_target_properties(footfall_estimator PROPERTIES EXPORT_NAME estimator)
install(TARGETS footfall_estimator EXPORT footfallTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
target_link_libraries(footfall_estimator PUBLIC Eigen3::Eigen PRIVATE footfall_options)
