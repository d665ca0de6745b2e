// libFuzzer target: URDF text -> RobotDescription (urdfdom, then our builder: fixed-link
// merging, mass properties, tree and limit checks) and the quadruped leg map, i.e. everything
// load_urdf / load_quadruped do, from memory; then, for what loads, the Simbody system
// (RobotModel: 0.11 ms for the Cheetah 3 in a Release build, against 0.54 ms for
// load_quadruped) and its mass matrix at q = 0. No simulation is run.
//
// The only acceptable failure is a ModelError whose message starts with the source name.
// Whatever the loader accepts must be physically usable: finite numbers everywhere, moving
// bodies with mass > 0 and a positive-definite inertia, unit joint axes, a tree layout, for a
// quadruped four legs of three revolute bodies with a finite foot point and radius, and a
// Simbody system whose mass matrix is finite and symmetric. Anything else (another exception
// type, a crash, a sanitizer report, a hang, unbounded memory) is a bug.
#include <Eigen/Eigenvalues>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <typeinfo>

#include "footfall/model/plant.hpp"
#include "footfall/model/robot_description.hpp"
#include "footfall/model/terrain.hpp"

namespace fm = footfall::model;

namespace {

const std::string kSource = "fuzz.urdf";
// FOOTFALL_FUZZ_VERBOSE=1: print every expected error (to read what an input does).
const bool kVerbose = std::getenv("FOOTFALL_FUZZ_VERBOSE") != nullptr;

[[noreturn]] void bug(const std::string& what) {
  std::fprintf(stderr, "urdf fuzz: %s\n", what.c_str());
  std::abort();
}

void check_description(const fm::RobotDescription& robot) {
  if (robot.bodies.empty()) bug("accepted a robot without bodies");
  if (robot.source != kSource) bug("source not kept");
  for (std::size_t i = 0; i < robot.bodies.size(); ++i) {
    const fm::BodyDesc& b = robot.bodies[i];
    const std::string at = "body " + std::to_string(i) + " '" + b.name + "': ";
    if ((i == 0) != (b.parent < 0) || b.parent >= static_cast<int>(i))
      bug(at + "parent index out of order");
    if (!std::isfinite(b.mass) || b.mass < 0) bug(at + "mass not finite or negative");
    const bool grounded = b.type == fm::JointType::kWeld && b.parent < 0;
    if (!grounded && !(b.mass > 0)) bug(at + "moving body without mass");
    if (!b.p_BCom.allFinite() || !b.I_Bcom.allFinite()) bug(at + "mass properties not finite");
    if (b.mass > 0) {
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(b.I_Bcom);
      const Eigen::Vector3d& d = es.eigenvalues();
      if (!(d(0) >= -1e-9 * d.cwiseAbs().sum())) bug(at + "inertia not positive semi-definite");
      // Simbody's Inertia rule (SimTK::Inertia::errChk, compiled only without NDEBUG): the
      // moments obey the triangle inequality. Checked here so a Release build catches it too.
      if (!(d(0) + d(1) >= d(2) - 1e-9 * d.sum())) bug(at + "inertia breaks the triangle inequality");
    }
    if (!b.X_PJ.matrix().allFinite()) bug(at + "joint frame not finite");
    if (!b.axis_J.allFinite() || std::abs(b.axis_J.norm() - 1) > 1e-9) bug(at + "axis not unit");
    if (std::isnan(b.lower) || std::isnan(b.upper) || !(b.lower <= b.upper))
      bug(at + "joint limits not ordered");
    if (!std::isfinite(b.effort) || !std::isfinite(b.velocity) || !std::isfinite(b.damping) ||
        !std::isfinite(b.friction) || b.damping < 0 || b.friction < 0)
      bug(at + "joint data not finite or negative");
  }
  if (!std::isfinite(robot.total_mass()) || !robot.com_root().allFinite())
    bug("total mass or COM not finite");
  // A mismatch applied to an accepted robot stays finite.
  fm::ModelMismatch mm;
  mm.mass_scale = 1.1;
  mm.inertia_scale = 0.9;
  mm.com_offset_B = Eigen::Vector3d(0.01, -0.01, 0.02);
  mm.added_damping = 0.1;
  const fm::RobotDescription off = fm::apply_mismatch(robot, mm);
  if (!std::isfinite(off.total_mass()) || !off.com_root().allFinite()) bug("mismatch not finite");
}

// The Simbody system of an accepted robot builds, and M(q = 0) is finite, symmetric and the
// integrator's own M.
void check_simbody(const fm::RobotDescription& robot, bool quadruped) {
  std::shared_ptr<const fm::Terrain> terrain;
  fm::ModelOptions options;
  if (quadruped) {  // the plant as a run builds it: joint friction, flat ground contact
    options.joint_friction = true;
    terrain = fm::make_terrain(fm::TerrainSpec{});
  }
  const fm::RobotModel model(robot, options, terrain);
  const int joints = robot.num_revolute();
  if (model.num_joints() != joints || model.nu() != joints + (robot.floating() ? 6 : 0))
    bug("Simbody layout differs from the description");
  const Eigen::VectorXd q = model.make_q(Eigen::Quaterniond::Identity(), Eigen::Vector3d::Zero(),
                                         Eigen::VectorXd::Zero(joints));
  const Eigen::MatrixXd M = model.mass_matrix(q);
  if (!M.allFinite()) bug("mass matrix not finite");
  if (M.size() == 0) return;  // no degrees of freedom: maxCoeff of an empty matrix is undefined
  const double scale = M.cwiseAbs().maxCoeff();
  if ((M - M.transpose()).cwiseAbs().maxCoeff() > 1e-9 * (1 + scale)) bug("mass matrix asymmetric");
  // The integrator's composite-rigid-body M (sim_mass_matrix.cpp) is the same matrix as
  // Simbody's calcM on every tree it accepts (rounding only: measured 1e-17 to 3e-16 relative
  // on the test robots).
  const Eigen::MatrixXd A = model.integrator_mass_matrix(q);
  if (A.rows() != M.rows() || (A - M).cwiseAbs().maxCoeff() > 1e-9 * (1 + scale))
    bug("integrator mass matrix differs from calcM");
}

void check_quadruped(const fm::RobotDescription& robot) {
  check_description(robot);
  if (!robot.floating()) bug("quadruped without a floating root");
  if (!robot.legs) bug("quadruped without a leg map");
  if (robot.num_revolute() != fm::kNumJoints) bug("quadruped without 12 revolute joints");
  for (int leg = 0; leg < fm::kNumLegs; ++leg) {
    const fm::LegDesc& l = (*robot.legs)[leg];
    for (int r = 0; r < fm::kJointsPerLeg; ++r) {
      if (l.body[r] != 1 + leg * fm::kJointsPerLeg + r) bug("leg body out of layout");
      if (robot.bodies[l.body[r]].type != fm::JointType::kRevolute) bug("leg body not revolute");
    }
    if (!l.p_KF.allFinite() || !(l.foot_radius > 0) || !std::isfinite(l.foot_radius))
      bug("foot point or radius not finite");
  }
}

template <class F>
bool expect_model_error(F&& f) {
  try {
    f();
    return true;
  } catch (const fm::ModelError& e) {
    const std::string what = e.what();
    if (kVerbose) std::fprintf(stderr, "ModelError: %s\n", what.c_str());
    if (what.rfind(kSource + ": ", 0) != 0) bug("ModelError without the source name: " + what);
  } catch (const std::exception& e) {
    bug(std::string("unexpected exception ") + typeid(e).name() + ": " + e.what());
  } catch (...) {
    bug("unexpected non-std exception");
  }
  return false;
}

}  // namespace

// urdfdom 3.0.1 leaks its half-built model when it rejects a file after joints already formed
// a cycle (Link::child_links are shared_ptrs; e.g. a self-loop joint plus a missing child
// link): urdfdom's bug, in a model it never hands out. Every model urdfdom does return has
// its cycles broken by the loader (ParsedUrdf in robot_description.cpp; the seed cycle.urdf
// replays leak-free without this suppression).
extern "C" const char* __lsan_default_suppressions() { return "leak:urdf::parseURDF\n"; }

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const bool generic = expect_model_error([&] {
    const fm::RobotDescription robot = fm::parse_urdf(text, kSource);
    check_description(robot);
    check_simbody(robot, false);
  });
  const bool quadruped = expect_model_error([&] {
    const fm::RobotDescription robot = fm::parse_quadruped(text, kSource);
    check_quadruped(robot);
    check_simbody(robot, true);
  });
  if (quadruped && !generic) bug("loads as a quadruped but not as a generic robot");
  return 0;
}
