// Bit-for-bit comparison of two traces (traces_identical), for the suite's determinism check.
#include <bit>
#include <cstdint>
#include <sstream>
#include <string>

#include "footfall/scenarios/suite.hpp"

namespace footfall::scenarios {

namespace fe = footfall::estimator;

namespace {

bool same_bits(double a, double b) {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}

bool same_vec(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return same_bits(a.x(), b.x()) && same_bits(a.y(), b.y()) && same_bits(a.z(), b.z());
}

}  // namespace

bool traces_identical(const SimulationResult& a, const SimulationResult& b, std::string* where) {
  auto diff = [&](size_t k, int leg, const char* field) {
    if (where) {
      std::ostringstream s;
      s << "sample " << k;
      if (k < a.trace.size()) s << " (t = " << a.trace[k].t << " s)";
      if (leg >= 0) s << ", leg " << model::kLegNames[leg];
      s << ": " << field << " differs";
      *where = s.str();
    }
    return false;
  };
  if (a.trace.size() != b.trace.size()) {
    if (where)
      *where = "trace lengths differ: " + std::to_string(a.trace.size()) + " vs " +
               std::to_string(b.trace.size());
    return false;
  }
  for (size_t k = 0; k < a.trace.size(); ++k) {
    const Sample& x = a.trace[k];
    const Sample& y = b.trace[k];
    if (!same_bits(x.t, y.t)) return diff(k, -1, "t");
    if (!same_vec(x.p_WB, y.p_WB)) return diff(k, -1, "p_WB");
    if (!same_vec(x.rpy, y.rpy)) return diff(k, -1, "rpy");
    if (!same_vec(x.v_WB, y.v_WB)) return diff(k, -1, "v_WB");
    if (!same_bits(x.ground_z, y.ground_z)) return diff(k, -1, "ground_z");
    if (x.sensor_fault != y.sensor_fault) return diff(k, -1, "sensor_fault");
    if (x.estimator_status != y.estimator_status) return diff(k, -1, "estimator_status");
    for (int leg = 0; leg < kNumLegs; ++leg) {
      const LegSample& p = x.legs[leg];
      const LegSample& q = y.legs[leg];
      if (p.s != q.s) return diff(k, leg, "s");
      if (!same_vec(p.f_true_W, q.f_true_W)) return diff(k, leg, "f_true_W");
      if (!same_bits(p.p_z_true, q.p_z_true)) return diff(k, leg, "p_z_true");
      if (p.s_phi != q.s_phi) return diff(k, leg, "s_phi");
      if (!same_bits(p.subphase, q.subphase)) return diff(k, leg, "subphase");
      if (!same_bits(p.p_z, q.p_z)) return diff(k, leg, "p_z");
      if (!same_bits(p.p_phase, q.p_phase)) return diff(k, leg, "p_phase");
      if (!same_bits(p.p_height, q.p_height)) return diff(k, leg, "p_height");
      if (!same_bits(p.p_force, q.p_force)) return diff(k, leg, "p_force");
      if (!same_bits(p.p_contact, q.p_contact)) return diff(k, leg, "p_contact");
      if (p.s_hat != q.s_hat) return diff(k, leg, "s_hat");
      if (p.mode != q.mode) return diff(k, leg, "mode");
      if (!same_vec(p.f_hat_W, q.f_hat_W)) return diff(k, leg, "f_hat_W");
      for (int o = 0; o < fe::kNumObserverKinds; ++o)
        if (!same_vec(p.f_obs_W[o], q.f_obs_W[o])) return diff(k, leg, "f_obs_W");
      if (p.action != q.action) return diff(k, leg, "action");
      if (p.force_valid != q.force_valid) return diff(k, leg, "force_valid");
    }
  }
  return true;
}

}  // namespace footfall::scenarios
