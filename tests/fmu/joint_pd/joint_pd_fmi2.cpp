// The joint PD controller (joint_pd_model.hpp) as an FMI 2.0 co-simulation FMU, written
// against the C API of the standard as footfall declares it (footfall/fmu/footfall_fmi2.h)
// through the test FMUs' skeleton (../test_fmu_skeleton/fmi2_skeleton.hpp); the FMI 2 twin of
// joint_pd_fmi3.cpp.
//
// Variables (modelDescription_fmi2.xml), FMI 2 scalars: vr 0 time, vr 1..12 q_joint[0..11]
// and vr 13..24 qd_joint[0..11] (Real inputs), vr 25..36 tau_joint[0..11] (Real outputs),
// vr 37 kp, vr 38 kd, vr 39..41 q_nom_abad, q_nom_hip, q_nom_knee (Real parameters, fixed).
// Every function of the standard's co-simulation interface is exported; the FMU-state,
// derivative and asynchronous-status ones return fmi2Error.
#include <new>

#include "fmi2_skeleton.hpp"
#include "joint_pd_model.hpp"

namespace footfall::test_fmu::fmi2 {
namespace {

constexpr fmi2ValueReference kTime = 0, kQ0 = 1, kQd0 = 13, kTau0 = 25, kKp = 37, kKd = 38,
                             kQNom0 = 39;

class JointPdModel final : public Model {
 public:
  fmi2Status get_real(Instance& in, const fmi2ValueReference vr[], size_t nvr,
                      fmi2Real value[]) override {
    for (size_t i = 0; i < nvr; ++i) {
      if (vr[i] == kTime)
        value[i] = in.time;
      else if (in_range(vr[i], kQ0, kJoints))
        value[i] = model_.q[vr[i] - kQ0];
      else if (in_range(vr[i], kQd0, kJoints))
        value[i] = model_.qd[vr[i] - kQd0];
      else if (in_range(vr[i], kTau0, kJoints))
        value[i] = model_.tau(vr[i] - kTau0);
      else if (const double* p = parameter(vr[i]))
        value[i] = *p;
      else
        return fail(&in, "GetReal: no Real variable with this vr");
    }
    return fmi2OK;
  }

  fmi2Status set_real(Instance& in, const fmi2ValueReference vr[], size_t nvr,
                      const fmi2Real value[]) override {
    for (size_t i = 0; i < nvr; ++i) {
      if (in_range(vr[i], kQ0, kJoints)) {
        model_.q[vr[i] - kQ0] = value[i];
      } else if (in_range(vr[i], kQd0, kJoints)) {
        model_.qd[vr[i] - kQd0] = value[i];
      } else if (double* p = parameter(vr[i])) {
        if (!in.parameters_settable())
          return fail(&in, "SetReal: the parameters are fixed after initialization");
        *p = value[i];
      } else {
        return fail(&in, "SetReal: no settable Real variable with this vr");
      }
    }
    return fmi2OK;
  }

  void reset() override { model_.reset(); }

 private:
  // The parameter with this vr (nullptr: none).
  double* parameter(fmi2ValueReference vr) {
    if (vr == kKp) return &model_.kp;
    if (vr == kKd) return &model_.kd;
    if (in_range(vr, kQNom0, 3)) return &model_.q_nom[vr - kQNom0];
    return nullptr;
  }

  JointPd model_;
};

}  // namespace

const char* guid() { return "{8c2f4d1e-3a6b-4f0c-b1d7-jointpd2}"; }

std::unique_ptr<Model> make_model() {
  return std::unique_ptr<Model>(new (std::nothrow) JointPdModel);
}

}  // namespace footfall::test_fmu::fmi2
