footfall_add_folder(scenarios footfall::scenarios)

# The command line: a bad URDF ends the run with a non-zero exit and a message naming the file.
add_test(NAME scenarios/cli_bad_urdf
         COMMAND footfall stand --duration 0.01
                 --urdf ${FOOTFALL_SOURCE_DIR}/tests/model/data/zero_mass.urdf)
set_tests_properties(scenarios/cli_bad_urdf PROPERTIES WILL_FAIL TRUE LABELS scenarios)
add_test(NAME scenarios/cli_bad_urdf_message
         COMMAND sh -c "$<TARGET_FILE:footfall> stand --duration 0.01 --urdf ${FOOTFALL_SOURCE_DIR}/tests/model/data/zero_mass.urdf 2>&1; true")
set_tests_properties(scenarios/cli_bad_urdf_message PROPERTIES LABELS scenarios
  PASS_REGULAR_EXPRESSION "footfall: error: .*zero_mass.urdf: link 'FR_thigh': mass must be > 0")

# The fault-injection tests spawn the built command line.
foreach(t scenarios_fault_integration_test scenarios_fault_output_test scenarios_fault_interrupt_test
          scenarios_cli_reliability_test scenarios_failed_run_test scenarios_junit_test
          scenarios_compare_observers_test)
  if(TARGET ${t})
    target_compile_definitions(${t} PRIVATE FOOTFALL_CLI="$<TARGET_FILE:footfall>")
    add_dependencies(${t} footfall)
  endif()
endforeach()

# A robot that falls: `footfall stand` and `footfall run` exit non-zero, with the reason.
add_test(NAME scenarios/cli_stand_falls
         COMMAND footfall stand --no-progress --duration 1
                 --urdf ${FOOTFALL_SOURCE_DIR}/tests/model/urdf/weak_knees_falls.urdf)
set_tests_properties(scenarios/cli_stand_falls PROPERTIES WILL_FAIL TRUE LABELS scenarios)
add_test(NAME scenarios/cli_stand_falls_message
         COMMAND sh -c "$<TARGET_FILE:footfall> stand --no-progress --duration 1 --urdf ${FOOTFALL_SOURCE_DIR}/tests/model/urdf/weak_knees_falls.urdf 2>&1; true")
set_tests_properties(scenarios/cli_stand_falls_message PROPERTIES LABELS scenarios
  PASS_REGULAR_EXPRESSION "footfall: error: stand failed: the robot fell")
add_test(NAME scenarios/cli_run_falls
         COMMAND footfall run --no-progress
                 ${FOOTFALL_SOURCE_DIR}/tests/scenarios/data/robot_weak_knees_trot.yaml)
set_tests_properties(scenarios/cli_run_falls PROPERTIES WILL_FAIL TRUE LABELS scenarios)
# --restart, the one flag among the table options (it has no text: once failed with map::at),
# with and without a value.
add_test(NAME scenarios/cli_stand_restart_flag
         COMMAND footfall stand --no-progress --duration 1.5 --restart)
set_tests_properties(scenarios/cli_stand_restart_flag PROPERTIES LABELS scenarios)
add_test(NAME scenarios/cli_stand_restart_flag_false
         COMMAND footfall stand --no-progress --duration 1.5 --restart=false)
set_tests_properties(scenarios/cli_stand_restart_flag_false PROPERTIES LABELS scenarios)
# Outputs checked before anything runs (exit 2): an output that is an input of the command
# (it would be replaced), and an output in a directory that does not exist (the run went to its
# end and failed only there).
add_test(NAME scenarios/cli_output_is_an_input
         COMMAND sh -c "cp ${FOOTFALL_SOURCE_DIR}/model/urdf/cheetah3.urdf cli_out_in.urdf && $<TARGET_FILE:footfall> stand --no-progress --duration 0.1 --urdf cli_out_in.urdf --out cli_out_in.urdf; rc=$?; cmp -s cli_out_in.urdf ${FOOTFALL_SOURCE_DIR}/model/urdf/cheetah3.urdf && echo unchanged; echo rc=$rc")
set_tests_properties(scenarios/cli_output_is_an_input PROPERTIES LABELS scenarios
  PASS_REGULAR_EXPRESSION "--out: 'cli_out_in.urdf' is also the input --urdf .*unchanged.*rc=2")
add_test(NAME scenarios/cli_output_dir_missing
         COMMAND sh -c "$<TARGET_FILE:footfall> trot --no-progress --duration 3 --out no_such_dir_42/x.csv 2>&1; echo rc=$?")
set_tests_properties(scenarios/cli_output_dir_missing PROPERTIES LABELS scenarios
  PASS_REGULAR_EXPRESSION "^footfall: error: --out: cannot write 'no_such_dir_42/x.csv': 'no_such_dir_42' does not exist\nrc=2")
add_test(NAME scenarios/cli_empty_output_path
         COMMAND sh -c "$<TARGET_FILE:footfall> run ${FOOTFALL_SOURCE_DIR}/scenarios/suite/paper_flat_trot.yaml --junit '' 2>&1; echo rc=$?")
set_tests_properties(scenarios/cli_empty_output_path PROPERTIES LABELS scenarios
  PASS_REGULAR_EXPRESSION "^footfall: error: --junit: empty path\nrc=2")
add_test(NAME scenarios/cli_trot_falls
         COMMAND footfall trot --no-progress --duration 3
                 --urdf ${FOOTFALL_SOURCE_DIR}/tests/model/urdf/weak_knees_falls.urdf)
set_tests_properties(scenarios/cli_trot_falls PROPERTIES WILL_FAIL TRUE LABELS scenarios)
add_test(NAME scenarios/cli_trot_falls_message
         COMMAND sh -c "$<TARGET_FILE:footfall> trot --no-progress --duration 3 --urdf ${FOOTFALL_SOURCE_DIR}/tests/model/urdf/weak_knees_falls.urdf 2>&1; true")
set_tests_properties(scenarios/cli_trot_falls_message PROPERTIES LABELS scenarios
  PASS_REGULAR_EXPRESSION "detection: not measured.*footfall: error: the robot fell at t = [0-9.]+ s: the trunk is [0-9.]+ m above the ground, below the fall height")

# Stance-leg foot damping (control/locomotion.hpp, ControllerParams::stance_damping): without
# it, rough_terrain's timed run fell at integrator rtol 0.95e-3 (an RR stance foot landed late
# on lower ground after accelerating freely under -J^T f_bal, hit with 1.7 kN, bounced and
# flew 21 cm while still commanded as stance) and rolled 2 deg at 0.97e-3; the suite passed
# only at the nominal 1e-3. Both perturbed runs must meet every bound of the file (falls 0).
foreach(rtol 0.95e-3 0.97e-3)
  add_test(NAME scenarios/rough_terrain_rtol_${rtol}
           COMMAND footfall run --no-progress --set integrator.rtol=${rtol}
                   ${FOOTFALL_SOURCE_DIR}/scenarios/suite/rough_terrain.yaml)
  set_tests_properties(scenarios/rough_terrain_rtol_${rtol} PROPERTIES LABELS scenarios)
endforeach()

# footfall stand --set KEY=VALUE: a bad key or value exits 2 naming the key; a value set acts
# as the key does in a scenario file (printed by the stand).
add_test(NAME scenarios/cli_stand_set_bad_key
         COMMAND sh -c "$<TARGET_FILE:footfall> stand --no-progress --duration 0.01 --set contact.stiffnes=1 2>&1; echo exit=$?")
set_tests_properties(scenarios/cli_stand_set_bad_key PROPERTIES LABELS scenarios
  PASS_REGULAR_EXPRESSION "footfall: error: --set contact.stiffnes: unknown key.*exit=2")
add_test(NAME scenarios/cli_stand_set_bad_value
         COMMAND sh -c "$<TARGET_FILE:footfall> stand --no-progress --duration 0.01 --set contact.stiffness=-5 2>&1; echo exit=$?")
set_tests_properties(scenarios/cli_stand_set_bad_value PROPERTIES LABELS scenarios
  PASS_REGULAR_EXPRESSION "footfall: error: --set contact.stiffness: must be in .*, got -5.*exit=2")
add_test(NAME scenarios/cli_stand_set_value
         COMMAND sh -c "$<TARGET_FILE:footfall> stand --no-progress --duration 3 --set contact.stiffness=54321 2>&1; echo exit=$?")
set_tests_properties(scenarios/cli_stand_set_value PROPERTIES LABELS scenarios
  PASS_REGULAR_EXPRESSION "contact stiffness 5.432e\\+04 N/m.*exit=0")

# A third-party estimator FMU in the loop (estimator.external_fmu): the pass-through test FMUs
# of tests/fmu/passthrough.
target_compile_definitions(scenarios_external_fmu_test PRIVATE
  FOOTFALL_PASSTHROUGH_FMU2="${FOOTFALL_PASSTHROUGH_FMU2_PATH}"
  FOOTFALL_PASSTHROUGH_FMU3="${FOOTFALL_PASSTHROUGH_FMU3_PATH}")
add_dependencies(scenarios_external_fmu_test footfall_test_fmus)
# The command line: an FMU parameter name the FMU does not have is a usage error (exit 2)
# naming the key and the FMU's parameters.
file(GENERATE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/external_fmu_bad_parameter.yaml
     CONTENT "name: bad\nduration: 0.1\nestimator:\n  external_fmu: ${FOOTFALL_PASSTHROUGH_FMU3_PATH}\n  parameters: {threshold: 30}\n")
add_test(NAME scenarios/cli_external_fmu_bad_parameter
         COMMAND sh -c "$<TARGET_FILE:footfall> run --no-progress ${CMAKE_CURRENT_BINARY_DIR}/external_fmu_bad_parameter.yaml 2>&1; echo exit=$?")
set_tests_properties(scenarios/cli_external_fmu_bad_parameter PROPERTIES LABELS scenarios
  PASS_REGULAR_EXPRESSION "estimator.parameters.threshold: the FMU has no parameter 'threshold' \\(its parameters: lag_samples\\).*exit=2")

# A third-party controller FMU in the loop (controller.external_fmu): the joint PD test FMUs
# of tests/fmu/joint_pd (and the pass-through one, which is no controller).
target_compile_definitions(scenarios_external_controller_test PRIVATE
  FOOTFALL_JOINT_PD_FMU2="${FOOTFALL_JOINT_PD_FMU2_PATH}"
  FOOTFALL_JOINT_PD_FMU3="${FOOTFALL_JOINT_PD_FMU3_PATH}"
  FOOTFALL_PASSTHROUGH_FMU3="${FOOTFALL_PASSTHROUGH_FMU3_PATH}")
add_dependencies(scenarios_external_controller_test footfall_test_fmus)
# The plant FMU in the loop with a controller FMU too (three FMUs): the joint PD test FMU.
target_compile_definitions(scenarios_plant_fmu_loop_test PRIVATE
  FOOTFALL_JOINT_PD_FMU3="${FOOTFALL_JOINT_PD_FMU3_PATH}")
add_dependencies(scenarios_plant_fmu_loop_test footfall_test_fmus)
# Save / restore of the loop: the pass-through estimator FMUs save their state, the joint PD
# controller FMU does not declare it (refused by name).
target_compile_definitions(scenarios_simulation_state_test PRIVATE
  FOOTFALL_JOINT_PD_FMU3="${FOOTFALL_JOINT_PD_FMU3_PATH}"
  FOOTFALL_PASSTHROUGH_FMU2="${FOOTFALL_PASSTHROUGH_FMU2_PATH}"
  FOOTFALL_PASSTHROUGH_FMU3="${FOOTFALL_PASSTHROUGH_FMU3_PATH}")
add_dependencies(scenarios_simulation_state_test footfall_test_fmus)
# The command line: an FMU without tau_joint in the controller slot is a usage error (exit 2)
# naming the key and the missing port.
file(GENERATE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/external_controller_no_tau.yaml
     CONTENT "name: bad\nduration: 0.1\ncontroller:\n  external_fmu: ${FOOTFALL_PASSTHROUGH_FMU3_PATH}\n")
add_test(NAME scenarios/cli_external_controller_no_tau
         COMMAND sh -c "$<TARGET_FILE:footfall> run --no-progress ${CMAKE_CURRENT_BINARY_DIR}/external_controller_no_tau.yaml 2>&1; echo exit=$?")
set_tests_properties(scenarios/cli_external_controller_no_tau PROPERTIES LABELS scenarios
  PASS_REGULAR_EXPRESSION "controller.external_fmu: .*the FMU has no output 'tau_joint', which the controller slot requires.*exit=2")
