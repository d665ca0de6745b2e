# The ANYbotics-style test robot with an explicit leg map (robot.legs), the scenario-file twin of
#   footfall trot --urdf tests/model/urdf/anybotics_style_80kg.urdf \
#     --legs FR=RF_FOOT,FL=LF_FOOT,RR=RH_FOOT,RL=LH_FOOT --duration 1 --settle 0.5 --v 0.5
# (robot_test checks that both give byte-identical traces).
name: trot
duration: 1.0
settle: 0.5
robot:
  urdf: ../../model/urdf/anybotics_style_80kg.urdf
  legs:
    FR: {foot: RF_FOOT}
    FL: {foot: LF_FOOT}
    RR: {foot: RH_FOOT}
    RL: {foot: LH_FOOT}
command:
  v_forward: 0.5
