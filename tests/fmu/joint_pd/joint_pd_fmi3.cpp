// The joint PD controller (joint_pd_model.hpp) as an FMI 3.0 co-simulation FMU, written
// against the C API of the standard as footfall declares it (footfall/fmu/footfall_fmi3.h)
// through the test FMUs' skeleton (../test_fmu_skeleton/fmi3_skeleton.hpp). It stands in for
// a third-party controller FMU: it knows nothing of footfall beyond the standard and the
// controller slot's names (footfall/fmu/slot_controller.hpp).
//
// Variables (modelDescription_fmi3.xml): vr 0 time, vr 1 q_joint Float64[12] input, vr 2
// qd_joint Float64[12] input, vr 3 tau_joint Float64[12] output, vr 4 kp, vr 5 kd, vr 6..8
// q_nom_abad, q_nom_hip, q_nom_knee (Float64 parameters, fixed).
// Exports every function of the standard: the co-simulation ones work; FMU state, other
// variable types, derivatives, clocks, event mode and model exchange return fmi3Error
// (canGetAndSetFMUState="false", no such variables), the other interface types' instantiate
// functions NULL.
#include <new>

#include "fmi3_skeleton.hpp"
#include "joint_pd_model.hpp"

namespace footfall::test_fmu::fmi3 {
namespace {

constexpr fmi3ValueReference kTime = 0, kQ = 1, kQd = 2, kTau = 3, kKp = 4, kKd = 5, kQNom0 = 6;

class JointPdModel final : public Model {
 public:
  // Values: time and the parameters one each, q_joint, qd_joint and tau_joint 12 each, in the
  // order of the value references.
  fmi3Status get_float64(Instance& in, const fmi3ValueReference vrs[], size_t nvr,
                         fmi3Float64 values[], size_t n) override {
    size_t k = 0;
    for (size_t i = 0; i < nvr; ++i) {
      const fmi3ValueReference vr = vrs[i];
      const bool array = vr == kQ || vr == kQd || vr == kTau;
      if (k + (array ? kJoints : 1) > n) return fail(&in, "GetFloat64: nValues too small");
      if (vr == kTime) {
        values[k++] = in.time;
      } else if (const double* p = parameter(vr)) {
        values[k++] = *p;
      } else if (array) {
        for (size_t j = 0; j < kJoints; ++j)
          values[k++] = vr == kQ ? model_.q[j] : vr == kQd ? model_.qd[j] : model_.tau(j);
      } else {
        return fail(&in, "GetFloat64: no Float64 variable with this vr");
      }
    }
    return k == n ? fmi3OK : fail(&in, "GetFloat64: nValues does not match the variables");
  }

  fmi3Status set_float64(Instance& in, const fmi3ValueReference vrs[], size_t nvr,
                         const fmi3Float64 values[], size_t n) override {
    size_t k = 0;
    for (size_t i = 0; i < nvr; ++i) {
      const fmi3ValueReference vr = vrs[i];
      if (vr == kQ || vr == kQd) {
        if (k + kJoints > n) return fail(&in, "SetFloat64: nValues too small");
        for (size_t j = 0; j < kJoints; ++j) (vr == kQ ? model_.q : model_.qd)[j] = values[k++];
      } else if (double* p = parameter(vr)) {
        if (!in.parameters_settable())
          return fail(&in, "SetFloat64: the parameters are fixed after initialization");
        if (k + 1 > n) return fail(&in, "SetFloat64: nValues too small");
        *p = values[k++];
      } else {
        return fail(&in, "SetFloat64: no settable Float64 variable with this vr");
      }
    }
    return k == n ? fmi3OK : fail(&in, "SetFloat64: nValues does not match the variables");
  }

  void reset() override { model_.reset(); }

 private:
  // The parameter with this vr (nullptr: none).
  double* parameter(fmi3ValueReference vr) {
    if (vr == kKp) return &model_.kp;
    if (vr == kKd) return &model_.kd;
    if (vr >= kQNom0 && vr < kQNom0 + 3) return &model_.q_nom[vr - kQNom0];
    return nullptr;
  }

  JointPd model_;
};

}  // namespace

const char* instantiation_token() { return "{8c2f4d1e-3a6b-4f0c-b1d7-jointpd3}"; }

std::unique_ptr<Model> make_model() {
  return std::unique_ptr<Model>(new (std::nothrow) JointPdModel);
}

}  // namespace footfall::test_fmu::fmi3
