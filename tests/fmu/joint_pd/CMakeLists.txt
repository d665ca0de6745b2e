# The test FMUs of the controller slot (fmu/include/footfall/fmu/slot_controller.hpp): a joint
# PD controller holding a nominal stance (joint_pd_model.hpp) as an FMI 3.0 and an FMI 2.0
# co-simulation FMU, built like the estimator slot's pass-through FMUs (../test_fmu.cmake):
#   ${CMAKE_BINARY_DIR}/tests/joint_pd_fmi3.fmu, .../joint_pd_fmi2.fmu
set(FOOTFALL_TEST_FMUS "")
footfall_test_fmu(joint_pd joint_pd_fmi3 3)
footfall_test_fmu(joint_pd joint_pd_fmi2 2)
set(FOOTFALL_JOINT_PD_FMU3_PATH ${CMAKE_BINARY_DIR}/tests/joint_pd_fmi3.fmu
    CACHE INTERNAL "test FMU")
set(FOOTFALL_JOINT_PD_FMU2_PATH ${CMAKE_BINARY_DIR}/tests/joint_pd_fmi2.fmu
    CACHE INTERNAL "test FMU")
add_custom_target(footfall_controller_test_fmus ALL DEPENDS ${FOOTFALL_TEST_FMUS})
add_dependencies(footfall_test_fmus footfall_controller_test_fmus)
