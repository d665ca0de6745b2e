# A robot that falls (tests/model/urdf/weak_knees_falls.urdf): `footfall run` must exit 1
# (an unexpected fall fails the run; no `falls` bound here).
name: robot_weak_knees_trot
duration: 1.5
settle: 0.5
robot:
  urdf: ../../model/urdf/weak_knees_falls.urdf
command:
  v_forward: 0.5
