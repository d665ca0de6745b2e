#include "footfall/scenarios/stand.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <numbers>
#include <ostream>
#include <stdexcept>
#include <utility>

#include "attitude.hpp"
#include "footfall/scenarios/build_info.hpp"
#include "footfall/scenarios/master.hpp"
#include "footfall/scenarios/output.hpp"
#include "footfall/scenarios/robot_defaults.hpp"
#include "footfall/scenarios/simulation.hpp"
#include "plant_unit.hpp"

namespace footfall::scenarios {
namespace {

namespace fm = footfall::model;

std::vector<std::string> trace_columns(const fm::RobotModel& model) {
  std::vector<std::string> c = {"t[s]"};
  for (const char* n : {"qw", "qx", "qy", "qz"}) c.push_back(std::string("q_") + n + "[-]");
  for (const char* n : {"px", "py", "pz"}) c.push_back(std::string("q_") + n + "[m]");
  std::vector<std::string> joints;
  for (int leg = 0; leg < fm::kNumLegs; ++leg)
    for (int r = 0; r < fm::kJointsPerLeg; ++r)
      joints.push_back(std::string(fm::kLegNames[leg]) + "_" + std::string(fm::kJointRoles[r]));
  for (const fm::ExtraJointDesc& e : model.description().extra_joints) joints.push_back(e.name);
  for (const auto& j : joints) c.push_back("q_" + j + "[rad]");
  for (const char* n : {"wx", "wy", "wz"}) c.push_back(std::string("u_") + n + "[rad/s]");
  for (const char* n : {"vx", "vy", "vz"}) c.push_back(std::string("u_") + n + "[m/s]");
  for (const auto& j : joints) c.push_back("u_" + j + "[rad/s]");
  for (const auto& j : joints) c.push_back("tau_" + j + "[N m]");
  for (int leg = 0; leg < fm::kNumLegs; ++leg) {
    const std::string L(fm::kLegNames[leg]);
    for (const char* a : {"x", "y", "z"}) c.push_back("p_W" + L + "_" + a + "[m]");
  }
  for (int leg = 0; leg < fm::kNumLegs; ++leg) {
    const std::string L(fm::kLegNames[leg]);
    c.push_back("contact_" + L + "[0/1]");
    for (const char* a : {"x", "y", "z"}) c.push_back("f_W" + L + "_" + a + "[N]");
    c.push_back("penetration_" + L + "[m]");
  }
  (void)model;
  return c;
}

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

// The pass/fail rules of stand.hpp, first failure first ("" when it stood).
std::string stand_failure(const StandSummary& s, const StandConfig& cfg, double fall_height) {
  const double height = s.final_trunk_height - s.ground_height;
  if (!(height >= fall_height) || !(s.max_tilt_deg <= cfg.max_tilt_deg))
    return "the robot fell: trunk " + num(height) + " m above the ground (fall height " +
           num(fall_height) + " m), tilted " + num(s.max_tilt_deg) + " deg (limit " +
           num(cfg.max_tilt_deg) + " deg)";
  if (s.feet_in_contact < fm::kNumLegs)
    return "the robot left the ground: " + std::to_string(s.feet_in_contact) +
           " of 4 feet in contact at the end";
  if (!(std::abs(s.force_error) <= cfg.force_tolerance))
    return "the normal force " + num(s.final_normal_force) + " N differs from m g = " +
           num(s.total_mass * 9.81) + " N by " + num(100 * s.force_error) +
           " %, more than the tolerance of " + num(100 * cfg.force_tolerance) + " %";
  return "";
}

// The stand's joint PD: tau = tau_ff + kp (q_nom - q) - kd qd on the measured joints (no D
// term before the first velocity), clipped to the URDF's effort limits.
class StandPd final : public Unit {
 public:
  StandPd(Eigen::VectorXd tau_ff, Eigen::VectorXd q_nom, double kp, double kd,
          Eigen::VectorXd effort, double h)
      : Unit("joint_pd", h),
        tau_ff_(std::move(tau_ff)),
        q_nom_(std::move(q_nom)),
        effort_(std::move(effort)),
        kp_(kp),
        kd_(kd),
        tau_(fm::kNumJoints) {
    add_input("measured", &meas_, {"MeasuredSample"}, /*feedthrough=*/true);
    add_output("tau", &tau_, detail::torque_port(fm::kNumJoints));
  }
  TickResult output(long long k) override {
    (void)k;
    const fm::MeasuredSample& m = *meas_;
    tau_ = tau_ff_ + kp_ * (q_nom_ - Eigen::VectorXd(m.q));
    if (m.qd_valid) tau_ -= kd_ * Eigen::VectorXd(m.qd);
    tau_ = tau_.cwiseMax(-effort_).cwiseMin(effort_);
    return TickResult::kContinue;
  }

 private:
  Eigen::VectorXd tau_ff_, q_nom_, effort_;
  double kp_, kd_;
  Eigen::VectorXd tau_;
  const fm::MeasuredSample* meas_ = nullptr;
};

// The stand's probe: the trace rows (the plant's q, u, the torques set at t_k, the feet), the
// joint-limit count, and at the end the summary's final state (stand.hpp).
class StandProbe final : public Unit {
 public:
  StandProbe(const fm::RobotModel& model, const fm::Terrain& terrain, long long n,
             std::ostream* trace, const StandConfig& cfg, StandSummary& summary)
      : Unit("probe", cfg.dt, /*probe=*/true),
        model_(model),
        terrain_(terrain),
        n_(n),
        trace_(trace),
        record_q_(cfg.record_q),
        summary_(summary) {
    add_input("state", &plant_, {"Plant"}, /*feedthrough=*/true);
    add_input("tau", &tau_, detail::torque_port(model.num_joints()), /*feedthrough=*/true);
  }
  double t_end() const { return t_end_; }

  TickResult output(long long k) override {
    const fm::Plant& plant = *plant_;
    // The contact truth realizes the sample state (a quarter of a stand sample): only for the
    // trace and the final summary.
    std::array<fm::FootContact, fm::kNumLegs> feet{};
    if (trace_ != nullptr || k == n_) feet = plant.contacts();
    if (trace_ != nullptr) write_row(plant, feet);
    if (record_q_) summary_.q_history.push_back(plant.q());
    count_limits(plant);
    if (k == n_ / 2) p_settle_ = plant.p_WB();
    if (k == n_) finish(plant, feet);
    return TickResult::kContinue;
  }

 private:
  void write_row(const fm::Plant& plant, const std::array<fm::FootContact, fm::kNumLegs>& feet) {
    row_.clear();
    row_.push_back(plant.time());
    for (int i = 0; i < plant.q().size(); ++i) row_.push_back(plant.q()[i]);
    for (int i = 0; i < plant.u().size(); ++i) row_.push_back(plant.u()[i]);
    for (int i = 0; i < tau_->size(); ++i) row_.push_back((*tau_)[i]);
    for (const auto& p : plant.foot_positions()) row_.insert(row_.end(), {p.x(), p.y(), p.z()});
    for (const auto& f : feet)
      row_.insert(row_.end(),
                  {f.in_contact ? 1.0 : 0.0, f.f_W.x(), f.f_W.y(), f.f_W.z(), f.penetration});
    write_csv_row(*trace_, row_);
  }
  void count_limits(const fm::Plant& plant) {
    const Eigen::VectorXd qj = model_.joint_angles(plant.q());
    bool out = false;
    for (int j = 0; j < fm::kNumJoints; ++j) {
      const fm::BodyDesc& b = model_.description().bodies[static_cast<std::size_t>(j) + 1];
      if (qj[j] < b.lower || qj[j] > b.upper) {
        if (summary_.first_limit_joint.empty()) summary_.first_limit_joint = b.joint;
        out = true;
      }
    }
    summary_.limit_samples += out ? 1 : 0;
  }
  void finish(const fm::Plant& plant, const std::array<fm::FootContact, fm::kNumLegs>& feet) {
    StandSummary& s = summary_;
    s.final_normal_force = 0;
    for (const auto& f : feet) {
      s.final_normal_force += f.f_W.z();
      s.feet_in_contact += f.f_W.z() > 0 ? 1 : 0;
    }
    s.ground_height = terrain_.height(plant.p_WB().x(), plant.p_WB().y());
    const Eigen::Vector3d rpy = roll_pitch_yaw(plant.quat_WB());
    s.max_tilt_deg = std::max(std::abs(rpy.x()), std::abs(rpy.y())) * 180.0 / std::numbers::pi;
    s.final_trunk_height = plant.p_WB().z();
    s.height_drift = std::abs(plant.p_WB().z() - p_settle_.z());
    s.horizontal_drift = (plant.p_WB() - p_settle_).head<2>().norm();
    t_end_ = plant.time();
  }

  const fm::RobotModel& model_;
  const fm::Terrain& terrain_;
  long long n_;
  std::ostream* trace_;
  bool record_q_;
  StandSummary& summary_;
  Eigen::Vector3d p_settle_ = Eigen::Vector3d::Zero();
  double t_end_ = 0;
  std::vector<double> row_;
  const fm::Plant* plant_ = nullptr;
  const Eigen::VectorXd* tau_ = nullptr;
};

}  // namespace

void StandConfig::validate() const {
  auto bad = [](const std::string& what) { throw std::invalid_argument("stand: " + what); };
  if (!(duration > 0)) bad("duration must be > 0 s");
  if (!(dt > 0 && dt <= 0.1)) bad("dt must be in (0, 0.1] s");
  if (!(drop_height >= 0 && drop_height < 1)) bad("drop_height must be in [0, 1) m");
  try {
    (void)run_sample_count(duration, dt);
  } catch (const std::invalid_argument& e) {
    bad(e.what());
  }
  if ((kp && !(*kp >= 0)) || (kd && !(*kd >= 0))) bad("kp and kd must be >= 0");
  if (!(force_tolerance > 0 && force_tolerance < 1)) bad("force_tolerance must be in (0, 1)");
  if (!(max_tilt_deg > 0 && max_tilt_deg <= 180)) bad("max_tilt_deg must be in (0, 180] deg");
  plant.integrator.validate();
  plant.contact.validate();
  plant.sensors.validate();
  if (std::abs(plant.sensors.dt - dt) > 1e-12) bad("sensors.dt must equal dt");
}

StandSummary run_stand(const StandConfig& cfg_in, const std::optional<std::string>& trace_path,
                       std::atomic<long long>* samples_done) {
  cfg_in.validate();
  const auto wall0 = std::chrono::steady_clock::now();
  const std::string urdf = cfg_in.urdf.empty() ? fm::embedded_cheetah3_urdf() : cfg_in.urdf;
  const fm::RobotDescription robot = fm::load_quadruped(urdf, cfg_in.legs);
  // Defaults: Cheetah 3's hand-set values, or derived from another robot (robot_defaults.hpp).
  StandConfig cfg = cfg_in;
  Eigen::Matrix<double, 12, 1> nominal;
  for (int leg = 0; leg < fm::kNumLegs; ++leg) nominal.segment<3>(3 * leg) = Eigen::Vector3d(0, -0.8, 1.6);
  double kp = 300.0, kd = 8.0, fall_height = 0.25;
  if (!cfg_in.urdf.empty()) {
    const RobotDefaults d = derive_robot_defaults(robot);
    nominal = d.nominal_joints;
    kp = d.stand_kp;
    kd = d.stand_kd;
    fall_height = d.fall_height;
    if (!cfg.contact_stiffness_given) cfg.plant.contact.stiffness = d.contact_stiffness;
    cfg.plant.use_stated_encoder_counts(d.encoder_counts);
  }
  if (cfg.nominal_joints) nominal = *cfg.nominal_joints;
  if (cfg.kp) kp = *cfg.kp;
  if (cfg.kd) kd = *cfg.kd;
  if (cfg.fall_height) fall_height = *cfg.fall_height;
  if (const auto bad = fm::leg_joint_outside_limits(robot, nominal, cfg.plant.joint_limit_scale))
    throw std::invalid_argument("stand: robot.nominal_joints: " + *bad);
  auto terrain = fm::make_terrain(cfg.terrain);
  const fm::RobotModel model(robot, cfg.plant.model_options(fm::ModelOptions{}.gravity), terrain,
                             cfg.plant.contact);

  // Initial pose: nominal joints, trunk level, lowest foot sphere drop_height above ground.
  const Eigen::VectorXd joints = nominal;
  const control::JointHold extra_hold(extra_joint_hold(robot, cfg.extra_joints, cfg.dt));
  const int n_extra = extra_hold.params().size();
  const Eigen::VectorXd q0 = standing_q(model, nominal, *terrain, cfg.drop_height,
                                        extra_joint_nominal(robot, cfg.extra_joints));

  // Feed-forward: each foot pushes m g / 4 up; tau = -J_leg^T f (f acts on the robot).
  Eigen::VectorXd tau_ff(fm::kNumJoints);
  const Eigen::Vector3d f_foot(0, 0, model.total_mass() * 9.81 / fm::kNumLegs);
  for (int leg = 0; leg < fm::kNumLegs; ++leg) {
    const Eigen::MatrixXd J = model.foot_jacobian(q0, leg);
    tau_ff.segment<3>(3 * leg) = -J.block<3, 3>(0, fm::leg_dof_start(leg)).transpose() * f_foot;
  }
  Eigen::VectorXd effort(fm::kNumJoints);
  for (int k = 0; k < fm::kNumJoints; ++k) effort[k] = model.description().bodies[1 + k].effort;

  // The stand's wiring (master.hpp): plant -> joint PD and the arm's hold (none without an
  // arm) -> torques -> plant, and the probe that records the trace and the summary.
  fm::SampledPlantOptions unit_options;
  unit_options.snapshots = false;
  unit_options.acceleration = false;  // the stand's sensors' accelerometer is not read
  unit_options.contacts = false;      // the probe asks the plant when it needs them
  detail::PlantUnit plant(
      std::make_unique<detail::InProcessPlant>(model, q0, cfg.plant.integrator, cfg.plant.sensors, unit_options),
      model, fm::extra_joint_encoders(cfg.plant.sensors, robot), cfg.dt);
  StandPd pd(tau_ff, joints, kp, kd, effort, cfg.dt);
  detail::JointHoldUnit hold(extra_hold, cfg.dt);
  detail::TorqueMux torques(n_extra, cfg.dt);
  std::optional<AtomicFile> file;
  if (trace_path) {
    file.emplace(*trace_path);
    write_csv_header(file->stream(), trace_columns(model));
  }
  StandSummary summary;
  summary.total_mass = model.total_mass();
  // validate() bounded it (kMaxRunSamples, 10^9: fits an int).
  const int n = static_cast<int>(run_sample_count(cfg.duration, cfg.dt) - 1);
  StandProbe probe(model, *terrain, n, file ? &file->stream() : nullptr, cfg, summary);
  static const Wiring wiring = {{"plant.measured", "joint_pd.measured"},
                                {"plant.arm", "arm_hold.arm"},
                                {"joint_pd.tau", "torques.legs"},
                                {"arm_hold.tau", "torques.arm"},
                                {"torques.tau", "plant.tau"},
                                {"plant.state", "probe.state"},
                                {"torques.tau", "probe.tau"}};
  const std::vector<Unit*> units = {&plant, &pd, &hold, &torques, &probe};
  Master master(units, wiring);
  (void)master.run(n, nullptr, samples_done);  // an integration failure throws
  summary.samples = n;
  summary.stats = plant.stats();
  summary.step_limits = plant.step_limits();
  summary.nominal_joints = nominal;
  summary.kp = kp;
  summary.kd = kd;
  summary.extra_hold = extra_hold.params();
  summary.contact_stiffness = cfg.plant.contact.stiffness;
  summary.encoder_counts = cfg.plant.sensors.encoder_counts_per_motor_rev;
  summary.encoder_counts_source = encoder_counts_source(cfg.plant.encoder_counts_given, robot);
  summary.leg_naming = robot.leg_naming;
  summary.warnings = robot.warnings;
  summary.force_error = summary.final_normal_force / (summary.total_mass * 9.81) - 1.0;
  summary.failure = stand_failure(summary, cfg, fall_height);
  if (file) {
    // The same trailer as the closed-loop traces (write_trace_csv): a consumer checks the
    // last line. A stand trace is only ever written complete: an integration failure throws
    // and leaves no trace (nor its temporary).
    char t_end[64];
    std::snprintf(t_end, sizeof t_end, "%.17g", probe.t_end());
    file->stream() << "# footfall-trace: complete=1 samples=" << summary.samples + 1
                   << " t_end=" << t_end << " outcome=completed build=" << build_id() << "\n";
    file->commit();
  }
  summary.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return summary;
}

}  // namespace footfall::scenarios
