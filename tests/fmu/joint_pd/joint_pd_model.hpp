// The controller-slot test FMUs' model: a joint PD controller that holds a nominal stance,
// per joint j (12 joints, leg-major FR, FL, RR, RL x abad, hip, knee):
//
//   tau_j = kp (q_nom[role(j)] - q_j) - kd qd_j,   role(j) = j mod 3 (abad, hip, knee)
//
// with parameters kp [N m/rad], kd [N m s/rad] and q_nom_abad, q_nom_hip, q_nom_knee [rad]
// (start values Cheetah 3's stand: 300, 8 and (0, -0.8, 1.6), those of footfall's `stand`,
// scenarios/src/stand.cpp, which adds a gravity feed-forward this FMU does not have).
// Direct feedthrough and no state: tau at a communication point is computed from the q, qd set
// at that point; doStep only advances time. Shared by the FMI 3.0 and FMI 2.0 binaries
// (joint_pd_fmi3.cpp, joint_pd_fmi2.cpp).
#pragma once

#include <array>
#include <cstddef>

namespace footfall::test_fmu {

inline constexpr std::size_t kJoints = 12;

struct JointPd {
  double kp = 300.0, kd = 8.0;
  std::array<double, 3> q_nom{0.0, -0.8, 1.6};
  std::array<double, kJoints> q{}, qd{};

  double tau(std::size_t j) const { return kp * (q_nom[j % 3] - q[j]) - kd * qd[j]; }
  void reset() { *this = JointPd{}; }
};

}  // namespace footfall::test_fmu
