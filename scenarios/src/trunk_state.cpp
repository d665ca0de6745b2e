#include "trunk_state.hpp"

namespace footfall::scenarios::detail {

void TrunkStateFilter::apply(double t_s, model::MeasuredSample& meas) {
  const Eigen::Quaterniond& R = meas.quat_WB;
  sample_.quat_WB << R.w(), R.x(), R.y(), R.z();
  sample_.w_B = meas.w_B;
  sample_.f_B = meas.f_B;
  sample_.p_WB = meas.p_WB;
  sample_.v_WB = meas.v_WB;
  sample_.q_joint = meas.q;
  sample_.qd_joint = meas.qd;
  sample_.tau_joint = meas.tau;
  filter_.apply(t_s, sample_);
  meas.p_WB = sample_.p_WB;
  meas.v_WB = sample_.v_WB;
}

}  // namespace footfall::scenarios::detail
