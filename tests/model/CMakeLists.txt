footfall_add_folder(model footfall::model)

# footfall's plant beside MuJoCo (mujoco_side_by_side.cpp): benchmark only, optional. Header
# and library looked up directly: Debian 12's mujocoConfig.cmake names a non-existent
# /usr/include/libqhull_r/ and makes any target using it fail to configure.
find_path(MUJOCO_INCLUDE_DIR mujoco/mujoco.h)
find_library(MUJOCO_LIBRARY mujoco)
if(MUJOCO_INCLUDE_DIR AND MUJOCO_LIBRARY)
  add_executable(mujoco_side_by_side mujoco_side_by_side.cpp)
  target_include_directories(mujoco_side_by_side SYSTEM PRIVATE ${MUJOCO_INCLUDE_DIR})
  target_link_libraries(mujoco_side_by_side PRIVATE footfall::model ${MUJOCO_LIBRARY} footfall_options)
  target_compile_definitions(mujoco_side_by_side PRIVATE FOOTFALL_SOURCE_DIR="${FOOTFALL_SOURCE_DIR}")
else()
  message(STATUS "MuJoCo not found (Debian: libmujoco-dev): mujoco_side_by_side is not built")
endif()
