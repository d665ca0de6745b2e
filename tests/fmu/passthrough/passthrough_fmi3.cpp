// The schedule pass-through contact estimator (passthrough_model.hpp) as an FMI 3.0
// co-simulation FMU, written against the C API of the standard as footfall declares it
// (footfall/fmu/footfall_fmi3.h) through the test FMUs' skeleton
// (../test_fmu_skeleton/fmi3_skeleton.hpp). It stands in for a third-party estimator FMU: it
// knows nothing of footfall beyond the standard and the estimator slot's names
// (footfall/fmu/slot_estimator.hpp).
//
// Variables (modelDescription_fmi3.xml): vr 0 time, vr 1 s_phi Boolean[4] input, vr 2 s_hat
// Boolean[4] output, vr 3 lag_samples Int32 parameter (fixed, start 0, >= 0).
// Exports every function of the standard: the co-simulation ones and the FMU state (get, set,
// serialize: canGetAndSetFMUState and canSerializeFMUState "true", set by
// tests/fmu/test_fmu.cmake) work; other variable types, derivatives, clocks, event mode and
// model exchange return fmi3Error (no such variables), the other interface types' instantiate
// functions NULL.
#include <new>

#include "fmi3_skeleton.hpp"
#include "passthrough_model.hpp"

namespace footfall::test_fmu::fmi3 {
namespace {

constexpr fmi3ValueReference kTime = 0, kSPhi = 1, kSHat = 2, kLag = 3;

class PassthroughModel final : public Model {
 public:
  fmi3Status get_float64(Instance& in, const fmi3ValueReference vrs[], size_t nvr,
                         fmi3Float64 values[], size_t n) override {
    if (n != nvr) return fail(&in, "GetFloat64: nValues != nValueReferences");
    for (size_t i = 0; i < nvr; ++i) {
      if (vrs[i] != kTime) return fail(&in, "GetFloat64: no Float64 variable with this vr");
      values[i] = in.time;
    }
    return fmi3OK;
  }

  fmi3Status set_float64(Instance& in, const fmi3ValueReference[], size_t nvr, const fmi3Float64[],
                         size_t) override {
    return nvr == 0 ? fmi3OK : fail(&in, "SetFloat64: no settable Float64 variable");
  }

  fmi3Status get_int32(Instance& in, const fmi3ValueReference vrs[], size_t nvr, fmi3Int32 values[],
                       size_t n) override {
    if (n != nvr) return fail(&in, "GetInt32: nValues != nValueReferences");
    for (size_t i = 0; i < nvr; ++i) {
      if (vrs[i] != kLag) return fail(&in, "GetInt32: no Int32 variable with this vr");
      values[i] = model_.lag();
    }
    return fmi3OK;
  }

  fmi3Status set_int32(Instance& in, const fmi3ValueReference vrs[], size_t nvr,
                       const fmi3Int32 values[], size_t n) override {
    if (n != nvr) return fail(&in, "SetInt32: nValues != nValueReferences");
    for (size_t i = 0; i < nvr; ++i) {
      if (vrs[i] != kLag) return fail(&in, "SetInt32: no settable Int32 variable with this vr");
      if (!in.parameters_settable())
        return fail(&in, "SetInt32: lag_samples is fixed after initialization");
      if (values[i] < 0) return fail(&in, "SetInt32: lag_samples must be >= 0");
      model_.set_lag(values[i]);
    }
    return fmi3OK;
  }

  fmi3Status get_boolean(Instance& in, const fmi3ValueReference vrs[], size_t nvr,
                         fmi3Boolean values[], size_t n) override {
    if (n != kLegs * nvr) return fail(&in, "GetBoolean: nValues is not 4 per array");
    for (size_t i = 0; i < nvr; ++i) {
      if (vrs[i] != kSPhi && vrs[i] != kSHat)
        return fail(&in, "GetBoolean: no Boolean with this vr");
      const Legs v = vrs[i] == kSHat ? model_.s_hat() : model_.s_phi();
      for (size_t leg = 0; leg < kLegs; ++leg) values[kLegs * i + leg] = v[leg];
    }
    return fmi3OK;
  }

  fmi3Status set_boolean(Instance& in, const fmi3ValueReference vrs[], size_t nvr,
                         const fmi3Boolean values[], size_t n) override {
    if (n != kLegs * nvr) return fail(&in, "SetBoolean: nValues is not 4 per array");
    for (size_t i = 0; i < nvr; ++i) {
      if (vrs[i] != kSPhi) return fail(&in, "SetBoolean: only s_phi is settable");
      for (size_t leg = 0; leg < kLegs; ++leg) model_.s_phi()[leg] = values[kLegs * i + leg];
    }
    return fmi3OK;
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

const char* instantiation_token() { return "{5b1e0c4a-7d1f-4e8a-9c33-passthrough3}"; }

std::unique_ptr<Model> make_model() {
  return std::unique_ptr<Model>(new (std::nothrow) PassthroughModel);
}

}  // namespace footfall::test_fmu::fmi3
