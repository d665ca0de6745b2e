#include "footfall/fmu/signals.hpp"

#include <stdexcept>

#include "footfall/model/leg_map_text.hpp"

namespace footfall::fmu {

double input_value(const SensorSample& s, Var id, int e) {
  switch (id) {
    case Var::kQJoint: return s.q_joint(e);
    case Var::kQdJoint: return s.qd_joint(e);
    case Var::kTauJoint: return s.tau_joint(e);
    case Var::kQuatWB: return s.quat_WB(e);
    case Var::kWB: return s.w_B(e);
    case Var::kPWB: return s.p_WB(e);
    case Var::kVWB: return s.v_WB(e);
    case Var::kSPhi: return s.s_phi[e] ? 1.0 : 0.0;
    case Var::kPhi: return s.phi[e];
    case Var::kFB: return s.f_B(e);
    default: break;
  }
  throw std::invalid_argument("input_value: '" + std::string(var(id).name) + "' is not an input");
}

double output_value(const estimator::EstimatorOutput& out, const TrunkState& trunk, Var id,
                    int e) {
  const auto b = [](bool x) { return x ? 1.0 : 0.0; };
  const auto& leg = out.legs[e < estimator::kNumLegs ? e : 0];
  switch (id) {
    case Var::kPContact: return leg.p_contact;
    case Var::kPPhase: return leg.p_phase;
    case Var::kPHeight: return leg.p_height;
    case Var::kPForce: return leg.p_force;
    case Var::kSHat: return b(leg.s_hat);
    case Var::kFHatW: return out.legs[e / 3].f_hat_W(e % 3);
    case Var::kMode: return static_cast<double>(static_cast<int>(leg.mode));
    case Var::kHoldFoot: return b(leg.hold_foot);
    case Var::kBalanceAvailable: return b(leg.balance_available);
    case Var::kExtendToGround: return b(leg.extend_to_ground);
    case Var::kForceRegularized: return b(leg.force_regularized);
    case Var::kSigmaMinJ: return leg.sigma_min_J_m;
    case Var::kTauD: return out.tau_d(e);
    case Var::kStatus: return static_cast<double>(static_cast<int>(out.status));
    case Var::kTransitions: return static_cast<double>(out.transitions);
    case Var::kForceValid: return b(leg.force_valid);
    case Var::kResynced: return b(out.resynced);
    case Var::kPHatWB: return trunk.p_WB(e);
    case Var::kVHatWB: return trunk.v_WB(e);
    default: break;
  }
  throw std::invalid_argument("output_value: '" + std::string(var(id).name) + "' is not an output");
}

std::vector<ParameterValue> parameter_values(const estimator::EstimatorParams& p, double gravity,
                                             const std::string& urdf, model::RotorModel rotors,
                                             const KalmanSetup* kalman,
                                             const model::LegMapConfig& legs) {
  std::vector<ParameterValue> v;
  const auto rows = estimator::estimator_parameters();
  for (std::size_t i = 0; i < rows.size(); ++i)
    v.push_back({kEstimatorParamVars[i], rows[i].get(p), {}});
  v.push_back({Var::kGravity, gravity, {}});
  v.push_back({Var::kUrdf, 0.0, urdf});
  v.push_back({Var::kRotorModel, static_cast<double>(static_cast<int>(rotors)), {}});

  const estimator::StateEstimatorParams se = kalman != nullptr ? kalman->params : estimator::StateEstimatorParams{};
  const Eigen::Vector3d p0 = kalman != nullptr ? kalman->p_WB0 : Eigen::Vector3d::Zero();
  const std::vector<ParameterValue> k = {
      {Var::kTrunkStateSource, kalman != nullptr ? 1.0 : 0.0, {}},
      {Var::kKalmanP0X, p0.x(), {}},
      {Var::kKalmanP0Y, p0.y(), {}},
      {Var::kKalmanP0Z, p0.z(), {}},
  };
  v.insert(v.end(), k.begin(), k.end());
  const auto kalman_rows = estimator::state_estimator_parameters();
  for (std::size_t i = 0; i < kalman_rows.size(); ++i)
    v.push_back({kStateParamVars[i], kalman_rows[i].get(se), {}});
  v.push_back({Var::kLegs, 0.0, model::leg_map_text(legs)});
  v.push_back({Var::kDefaultFootRadius, legs.default_foot_radius, {}});
  v.push_back({Var::kBalanceInertia, legs.balance_inertia ? 1.0 : 0.0, {}});
  return v;
}

}  // namespace footfall::fmu
