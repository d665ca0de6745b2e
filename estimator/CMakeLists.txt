# footfall_estimator: momentum observers, foot forces, contact-model fusion, event FSM, and the
# trunk state estimator (state_estimator.cpp: Kalman filter over trunk and foot positions).
# Links Eigen only (so it can be packaged as an FMU and tested without the plant).
file(GLOB FOOTFALL_ESTIMATOR_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(footfall_estimator STATIC ${FOOTFALL_ESTIMATOR_SOURCES})
add_library(footfall::estimator ALIAS footfall_estimator)
target_include_directories(footfall_estimator PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(footfall_estimator PUBLIC Eigen3::Eigen PRIVATE footfall_options)
