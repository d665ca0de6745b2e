// footfall's plant and MuJoCo 2.2.2 side by side on the same URDF and the same joint-tracking
// trot in place, timed in one process by CPU time (optional: built only when CMake finds
// MuJoCo, Debian's libmujoco-dev; benchmark only, MuJoCo is never a dependency of footfall).
//
// The model: MuJoCo compiles model/urdf/cheetah3.urdf itself (mj_loadXML with a <mujoco>
// compiler element added: discardvisual, no fusestatic, inertias as given and none inferred
// from the foot spheres, i.e. the URDF's masses exactly); MuJoCo
// does not read footfall's <transmission> extension, so the rotors are added from footfall's
// own parse of it: each rotor a welded body on its carrier (its mass) and N^2 I_spin as the
// joint's armature (MuJoCo's approximation: no gyroscopic rotor terms, while footfall's plant
// spins exact rotor bodies). A free joint on the trunk and a ground plane are added to the
// saved MJCF in a temporary directory (nothing generated is kept). Joint damping, dry
// friction and limits come from the URDF in both. MuJoCo's contact is its default soft
// constraint, footfall's the penalty model; footfall's actuator (voltage) model is off so both
// get the same torques.
//
// The loop: 1 kHz samples; per sample each plant's own joint state gives
// tau = kp (q_ref(t) - q) - kd qd (kp 300 N m/rad, kd 8 N m s/rad, the stand's gains), held
// over the sample; q_ref is the nominal stance (0, -0.8, 1.6) for 0.5 s, then an in-place
// trot: diagonal pairs (FR+RL, FL+RR) lift in turn at 2 Hz (hip -0.3 rad, knee +0.6 rad at
// mid-swing, sin^2 profile). footfall: Plant::advance_to per sample at the default
// tolerances, once with Simbody's right-hand side (the default) and once with the Eigen one
// (IntegratorConfig::rhs = kEigen); MuJoCo: mj_step at 1 ms and 4 x 0.25 ms per sample.
//
// Outside fact checked: at the end of the stand phase (mean over 1.0-1.5 s) both plants carry
// the robot's weight, total normal force = m g (m from each model: footfall 45.40 kg; MuJoCo's
// mj_getTotalmass must give the same mass, which checks the rotor bodies added here); the
// program exits 1 when either differs from m g by more than 0.5 % or the masses by 2e-4 kg.
// Prints CPU seconds per simulated second for each, the ratios footfall / MuJoCo, footfall's
// CPU time per right-hand side (Plant::state_derivative at the final state) and CVODE's work
// per sample for both right-hand sides, and how far apart the two footfall runs end beside
// the floor: two Simbody runs at rtol 1e-3 and 1.1e-3.
#include <mujoco/mujoco.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <memory>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "footfall/model/plant.hpp"
#include "footfall/model/robot_description.hpp"
#include "footfall/model/terrain.hpp"

namespace fm = footfall::model;

namespace {

constexpr double kKp = 300, kKd = 8, kDt = 1e-3;  // [N m/rad], [N m s/rad], [s]
constexpr double kStand = 1.5, kTrot = 4.0;      // [s]

double cpu_seconds() {
  timespec ts;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

// Joint targets (12, leg order FR FL RR RL, each abad hip knee) at time t.
Eigen::VectorXd q_ref(double t) {
  Eigen::VectorXd q(12);
  for (int leg = 0; leg < 4; ++leg) q.segment<3>(3 * leg) << 0, -0.8, 1.6;
  if (t < kStand) return q;
  const double phase = std::fmod((t - kStand) * 2.0, 1.0);  // 2 Hz gait
  const bool first_pair = phase < 0.5;                       // FR + RL swing first
  const double lift = std::pow(std::sin(2 * std::numbers::pi * phase), 2);
  for (int leg = 0; leg < 4; ++leg) {
    const bool pair_a = leg == 0 || leg == 3;
    if (pair_a != first_pair) continue;
    q[3 * leg + 1] -= 0.3 * lift;
    q[3 * leg + 2] += 0.6 * lift;
  }
  return q;
}

std::string slurp(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw std::runtime_error("cannot read " + path);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}
void write(const std::string& path, const std::string& text) {
  std::ofstream f(path);
  f << text;
  if (!f) throw std::runtime_error("cannot write " + path);
}
void replace_once(std::string& s, const std::string& what, const std::string& with) {
  const auto at = s.find(what);
  if (at == std::string::npos) throw std::runtime_error("MJCF: no '" + what + "'");
  s.replace(at, what.size(), with);
}
std::string num(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}

mjModel* load_mujoco(const std::string& urdf, const fm::RobotDescription& robot, double z0) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("footfall_mujoco_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  std::string text = slurp(urdf);
  const auto robot_tag = text.find("<robot ");
  const auto tag_end = text.find('>', robot_tag);
  text.insert(tag_end + 1, "<mujoco><compiler discardvisual=\"true\" fusestatic=\"false\" "
                           "balanceinertia=\"false\" inertiafromgeom=\"false\"/></mujoco>");
  write((dir / "robot.urdf").string(), text);
  char err[1000] = "";
  mjModel* m = mj_loadXML((dir / "robot.urdf").c_str(), nullptr, err, sizeof err);
  if (!m) throw std::runtime_error(std::string("MuJoCo URDF: ") + err);
  if (!mj_saveLastXML((dir / "robot.xml").c_str(), m, err, sizeof err))
    throw std::runtime_error(std::string("MuJoCo save: ") + err);
  mj_deleteModel(m);
  std::string x = slurp((dir / "robot.xml").string());
  replace_once(x, "<body name=\"trunk\" pos=\"0 0 0\">",
               "<body name=\"trunk\" pos=\"0 0 " + num(z0) + "\"><freejoint/>");
  // The saved MJCF would infer the foot spheres' masses again (density 1000: 0.034 kg each).
  replace_once(x, "<compiler ", "<compiler inertiafromgeom=\"false\" ");
  replace_once(x, "<worldbody>", "<worldbody><geom name=\"floor\" type=\"plane\" size=\"0 0 1\"/>");
  for (const fm::BodyDesc& b : robot.bodies) {
    const fm::RotorDesc* r = b.rotor();
    if (!r) continue;
    const double N = b.transmission->gear_ratio;
    replace_once(x, "<joint name=\"" + b.joint + "\" ",
                 "<joint name=\"" + b.joint + "\" armature=\"" + num(N * N * r->spin_inertia()) +
                     "\" ");
    const std::string carrier = robot.bodies[static_cast<size_t>(b.parent)].name;
    const auto at = x.find("<body name=\"" + carrier + "\"");
    if (at == std::string::npos) throw std::runtime_error("MJCF: no body " + carrier);
    const Eigen::Quaterniond R(r->X_PR.linear());
    const Eigen::Vector3d p = r->X_PR.translation();
    const Eigen::Matrix3d& I = r->I_Rcom;
    const std::string rotor =
        "<body name=\"" + b.name + "_rotor\" pos=\"" + num(p.x()) + " " + num(p.y()) + " " +
        num(p.z()) + "\" quat=\"" + num(R.w()) + " " + num(R.x()) + " " + num(R.y()) + " " +
        num(R.z()) + "\"><inertial pos=\"" + num(r->p_RCom.x()) + " " + num(r->p_RCom.y()) +
        " " + num(r->p_RCom.z()) + "\" mass=\"" + num(r->mass) + "\" fullinertia=\"" +
        num(I(0, 0)) + " " + num(I(1, 1)) + " " + num(I(2, 2)) + " " + num(I(0, 1)) + " " +
        num(I(0, 2)) + " " + num(I(1, 2)) + "\"/></body>";
    x.insert(x.find('>', at) + 1, rotor);
  }
  write((dir / "robot.xml").string(), x);
  m = mj_loadXML((dir / "robot.xml").c_str(), nullptr, err, sizeof err);
  std::filesystem::remove_all(dir);
  if (!m) throw std::runtime_error(std::string("MuJoCo MJCF: ") + err);
  return m;
}

struct Timing {
  double cpu_per_sim_s = 0;  // CPU seconds per simulated second
  double stand_fz = 0;       // mean total normal force over the stand's last 0.5 s [N]
  double z_min = 1e9;        // lowest trunk height during the trot [m] (did it fall?)
  double rhs_us = 0;         // footfall: CPU microseconds per right-hand side at the last state
  double steps_per_sample = 0, rhs_per_sample = 0;  // footfall: CVODE's work per 1 ms sample
  Eigen::VectorXd q_end;                            // footfall: the final q
};

// CPU time per Plant::state_derivative at the plant's current sample [us].
double rhs_cost_us(const fm::Plant& plant) {
  Eigen::VectorXd y(plant.q().size() + plant.u().size());
  y << plant.q(), plant.u();
  const int n = 20000;
  double sink = 0;
  const double c0 = cpu_seconds();
  for (int i = 0; i < n; ++i) sink += plant.state_derivative(y)[0];
  const double us = (cpu_seconds() - c0) / n * 1e6;
  return std::isfinite(sink) ? us : std::nan("");
}

Timing run_footfall(const fm::RobotModel& model, const Eigen::VectorXd& q0,
                    fm::IntegratorConfig::Rhs rhs, double rtol = fm::IntegratorConfig{}.rtol) {
  fm::IntegratorConfig config;
  config.rhs = rhs;
  config.rtol = rtol;
  fm::Plant plant(model, q0, Eigen::VectorXd::Zero(model.nu()), config);
  Timing out;
  int n_avg = 0;
  const int samples = static_cast<int>(std::lround((kStand + kTrot) / kDt));
  const double c0 = cpu_seconds();
  for (int i = 0; i < samples; ++i) {
    const double t = i * kDt;
    const Eigen::VectorXd q = model.joint_angles(plant.q()), qd = model.joint_rates(plant.u());
    plant.set_joint_torques(kKp * (q_ref(t) - q) - kKd * qd);
    plant.advance_to(t + kDt);
    if (t >= kStand) out.z_min = std::min(out.z_min, plant.p_WB().z());
    if (t + kDt > kStand - 0.5 && t + kDt <= kStand) {
      for (const fm::FootContact& c : plant.contacts()) out.stand_fz += c.f_W.z();
      ++n_avg;
    }
  }
  out.cpu_per_sim_s = (cpu_seconds() - c0) / (kStand + kTrot);
  out.stand_fz /= n_avg;
  out.rhs_us = rhs_cost_us(plant);
  const fm::IntegratorStats st = plant.stats();
  out.steps_per_sample = double(st.steps) / samples;
  out.rhs_per_sample = double(st.rhs_evals) / samples;
  out.q_end = plant.q();
  return out;
}

Timing run_mujoco(const mjModel* m, const fm::RobotDescription& robot, int substeps) {
  mjData* d = mj_makeData(m);
  std::vector<int> qadr, dadr;  // per footfall joint k
  for (const fm::BodyDesc& b : robot.bodies) {
    if (b.type != fm::JointType::kRevolute) continue;
    const int j = mj_name2id(m, mjOBJ_JOINT, b.joint.c_str());
    if (j < 0) throw std::runtime_error("MuJoCo: no joint " + b.joint);
    qadr.push_back(m->jnt_qposadr[j]);
    dadr.push_back(m->jnt_dofadr[j]);
  }
  const Eigen::VectorXd q_nom = q_ref(0);
  for (int k = 0; k < 12; ++k) d->qpos[qadr[k]] = q_nom[k];
  mj_forward(m, d);
  Timing out;
  int n_avg = 0;
  const int samples = static_cast<int>(std::lround((kStand + kTrot) / kDt));
  const double c0 = cpu_seconds();
  for (int i = 0; i < samples; ++i) {
    const double t = i * kDt;
    const Eigen::VectorXd ref = q_ref(t);
    for (int k = 0; k < 12; ++k)
      d->qfrc_applied[dadr[k]] = kKp * (ref[k] - d->qpos[qadr[k]]) - kKd * d->qvel[dadr[k]];
    for (int s = 0; s < substeps; ++s) mj_step(m, d);
    if (t >= kStand) out.z_min = std::min(out.z_min, d->qpos[2]);
    if (t + kDt > kStand - 0.5 && t + kDt <= kStand) {
      for (int c = 0; c < d->ncon; ++c) {
        mjtNum f[6];
        mj_contactForce(m, d, c, f);
        out.stand_fz += f[0] * d->contact[c].frame[2];  // normal component, World z
      }
      ++n_avg;
    }
  }
  out.cpu_per_sim_s = (cpu_seconds() - c0) / (kStand + kTrot);
  out.stand_fz /= n_avg;
  mj_deleteData(d);
  return out;
}

}  // namespace

int run() {
  const std::string urdf = std::string(FOOTFALL_SOURCE_DIR) + "/model/urdf/cheetah3.urdf";
  const fm::RobotDescription robot = fm::load_quadruped(urdf);
  fm::ModelOptions options;
  options.joint_friction = true;
  options.actuator = false;  // the same torques in both plants
  const auto terrain = std::make_shared<fm::FlatTerrain>(fm::FlatParams{0.0});
  const fm::ContactParams contact;
  const fm::RobotModel model(robot, options, terrain, contact);
  const Eigen::VectorXd q0 = model.standing_q(Eigen::Vector3d(0, -0.8, 1.6), *terrain, 1e-3);
  mjModel* mj = load_mujoco(urdf, robot, q0[6]);
  const double g = model.gravity(), m_ff = model.total_mass(), m_mj = mj_getTotalmass(mj);
  mj->opt.gravity[2] = -g;

  const Timing ff = run_footfall(model, q0, fm::IntegratorConfig::Rhs::kSimbody);
  const Timing fe = run_footfall(model, q0, fm::IntegratorConfig::Rhs::kEigen);
  const Timing ff2 = run_footfall(model, q0, fm::IntegratorConfig::Rhs::kSimbody, 1.1e-3);
  mj->opt.timestep = 1e-3;
  const Timing mj1 = run_mujoco(mj, robot, 1);
  mj->opt.timestep = 2.5e-4;
  const Timing mj4 = run_mujoco(mj, robot, 4);
  mj_deleteModel(mj);

  const double e_ff = ff.stand_fz / (m_ff * g) - 1, e_fe = fe.stand_fz / (m_ff * g) - 1,
               e1 = mj1.stand_fz / (m_mj * g) - 1, e4 = mj4.stand_fz / (m_mj * g) - 1;
  std::printf("mass: footfall %.6f kg, MuJoCo %.6f kg\n", m_ff, m_mj);
  std::printf(
      "stand normal force / m g - 1: footfall simbody %+.3e, eigen %+.3e, MuJoCo 1 ms "
      "%+.3e, 0.25 ms %+.3e\n",
      e_ff, e_fe, e1, e4);
  std::printf(
      "CPU s per simulated s (%.1f s stand + trot): footfall simbody %.4f, eigen %.4f, "
      "MuJoCo 1 ms %.4f, 0.25 ms %.4f\n",
      kStand + kTrot, ff.cpu_per_sim_s, fe.cpu_per_sim_s, mj1.cpu_per_sim_s, mj4.cpu_per_sim_s);
  std::printf("footfall simbody / MuJoCo: %.2fx (1 ms), %.2fx (0.25 ms)\n",
              ff.cpu_per_sim_s / mj1.cpu_per_sim_s, ff.cpu_per_sim_s / mj4.cpu_per_sim_s);
  std::printf("footfall eigen / MuJoCo: %.2fx (1 ms), %.2fx (0.25 ms)\n",
              fe.cpu_per_sim_s / mj1.cpu_per_sim_s, fe.cpu_per_sim_s / mj4.cpu_per_sim_s);
  std::printf(
      "footfall right-hand side: simbody %.2f us, eigen %.2f us; per 1 ms sample: "
      "simbody %.2f steps %.2f RHS, eigen %.2f steps %.2f RHS\n",
      ff.rhs_us, fe.rhs_us, ff.steps_per_sample, ff.rhs_per_sample, fe.steps_per_sample,
      fe.rhs_per_sample);
  auto apart = [](const Timing& a, const Timing& b) {
    return std::make_pair((a.q_end.segment<3>(4) - b.q_end.segment<3>(4)).norm(),
                          (a.q_end.tail(12) - b.q_end.tail(12)).cwiseAbs().maxCoeff());
  };
  const auto d_rhs = apart(fe, ff), d_rtol = apart(ff2, ff);
  std::printf(
      "footfall after %.1f s, eigen - simbody: trunk %.3g m, joints %.3g rad (max); "
      "floor, simbody at rtol 1.1e-3 - 1e-3: trunk %.3g m, joints %.3g rad\n",
      kStand + kTrot, d_rhs.first, d_rhs.second, d_rtol.first, d_rtol.second);
  std::printf(
      "lowest trunk height in the trot: footfall simbody %.4f m, eigen %.4f m, MuJoCo "
      "1 ms %.4f m, 0.25 ms %.4f m\n",
      ff.z_min, fe.z_min, mj1.z_min, mj4.z_min);
  // Forces: measured 3e-4 (footfall) and 1.5e-3 (MuJoCo) after 1 s of settling; the bound
  // 0.5 % is about 3x the worst (the trunk still sways slowly under joint PD alone). Masses:
  // MuJoCo's saved MJCF keeps 6 significant digits (measured 4e-5 kg); bound 2e-4 kg.
  const bool ok = std::abs(m_ff - m_mj) < 2e-4 && std::abs(e_ff) < 5e-3 && std::abs(e_fe) < 5e-3 &&
                  std::abs(e1) < 5e-3 && std::abs(e4) < 5e-3;
  if (!ok) std::printf("FAILED: masses or stand forces differ beyond the stated bounds\n");
  return ok ? 0 : 1;
}

int main() {
  try {
    return run();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "mujoco_side_by_side: %s\n", e.what());
    return 1;
  }
}
