// The schedule pass-through contact estimator (passthrough_model.hpp) as an FMI 2.0
// co-simulation FMU, written against the C API of the standard as footfall declares it
// (footfall/fmu/footfall_fmi2.h) through the test FMUs' skeleton
// (../test_fmu_skeleton/fmi2_skeleton.hpp); the FMI 2 twin of passthrough_fmi3.cpp.
//
// Variables (modelDescription_fmi2.xml), FMI 2 scalars: vr 0 time, vr 1..4 s_phi[0..3]
// (Boolean inputs), vr 5..8 s_hat[0..3] (Boolean outputs), vr 9 lag_samples (Integer
// parameter, fixed, start 0, >= 0). Every function of the standard's co-simulation interface
// is exported; the FMU-state, derivative and asynchronous-status ones return fmi2Error.
#include <new>

#include "fmi2_skeleton.hpp"
#include "passthrough_model.hpp"

namespace footfall::test_fmu::fmi2 {
namespace {

constexpr fmi2ValueReference kTime = 0, kSPhi0 = 1, kSHat0 = 5, kLag = 9;

class PassthroughModel final : public Model {
 public:
  fmi2Status get_real(Instance& in, const fmi2ValueReference vr[], size_t nvr,
                      fmi2Real value[]) override {
    for (size_t i = 0; i < nvr; ++i) {
      if (vr[i] != kTime) return fail(&in, "GetReal: no Real variable with this vr");
      value[i] = in.time;
    }
    return fmi2OK;
  }

  fmi2Status set_real(Instance& in, const fmi2ValueReference[], size_t nvr,
                      const fmi2Real[]) override {
    return nvr == 0 ? fmi2OK : fail(&in, "SetReal: no settable Real variable");
  }

  fmi2Status get_integer(Instance& in, const fmi2ValueReference vr[], size_t nvr,
                         fmi2Integer value[]) override {
    for (size_t i = 0; i < nvr; ++i) {
      if (vr[i] != kLag) return fail(&in, "GetInteger: no Integer variable with this vr");
      value[i] = model_.lag();
    }
    return fmi2OK;
  }

  fmi2Status set_integer(Instance& in, const fmi2ValueReference vr[], size_t nvr,
                         const fmi2Integer value[]) override {
    for (size_t i = 0; i < nvr; ++i) {
      if (vr[i] != kLag) return fail(&in, "SetInteger: no settable Integer variable with this vr");
      if (!in.parameters_settable())
        return fail(&in, "SetInteger: lag_samples is fixed after initialization");
      if (value[i] < 0) return fail(&in, "SetInteger: lag_samples must be >= 0");
      model_.set_lag(value[i]);
    }
    return fmi2OK;
  }

  fmi2Status get_boolean(Instance& in, const fmi2ValueReference vr[], size_t nvr,
                         fmi2Boolean value[]) override {
    const Legs s_hat = model_.s_hat();
    for (size_t i = 0; i < nvr; ++i) {
      if (in_range(vr[i], kSHat0, kLegs))
        value[i] = s_hat[vr[i] - kSHat0] ? fmi2True : fmi2False;
      else if (in_range(vr[i], kSPhi0, kLegs))
        value[i] = model_.s_phi()[vr[i] - kSPhi0] ? fmi2True : fmi2False;
      else
        return fail(&in, "GetBoolean: no Boolean variable with this vr");
    }
    return fmi2OK;
  }

  fmi2Status set_boolean(Instance& in, const fmi2ValueReference vr[], size_t nvr,
                         const fmi2Boolean value[]) override {
    for (size_t i = 0; i < nvr; ++i) {
      if (!in_range(vr[i], kSPhi0, kLegs))
        return fail(&in, "SetBoolean: only s_phi[0..3] are settable");
      model_.s_phi()[vr[i] - kSPhi0] = value[i] != fmi2False;
    }
    return fmi2OK;
  }

  void step() override { model_.commit(); }
  void reset() override { model_.reset(); }
  bool save(std::vector<unsigned char>& bytes) const override {
    bytes = model_.bytes();
    return true;
  }
  bool load(const std::vector<unsigned char>& bytes) override { return model_.from_bytes(bytes); }

 private:
  Passthrough model_;
};

}  // namespace

const char* guid() { return "{5b1e0c4a-7d1f-4e8a-9c33-passthrough2}"; }

std::unique_ptr<Model> make_model() {
  return std::unique_ptr<Model>(new (std::nothrow) PassthroughModel);
}

}  // namespace footfall::test_fmu::fmi2
