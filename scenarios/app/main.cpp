// footfall: command-line entry point.
//   footfall stand [--duration S] [--drop M] [--urdf FILE] [--out FILE.csv]
//   footfall main  [--out DIR]      the README's main job on the embedded Cheetah 3 model
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <filesystem>

#include "footfall/model/plant.hpp"
#include "footfall/model/robot_description.hpp"
#include "footfall/scenarios/stand.hpp"

namespace fs = footfall::scenarios;

namespace {

void print_stand(const fs::StandSummary& s, double duration) {
  std::printf("stand: %d samples, robot mass %.3f kg, m g = %.2f N\n", s.samples, s.total_mass,
              s.total_mass * 9.81);
  std::printf("  final total normal force %.2f N (%.3f %% of m g)\n", s.final_normal_force,
              100.0 * (s.final_normal_force / (s.total_mass * 9.81) - 1.0));
  std::printf("  trunk height %.4f m, drift over the second half: %.2e m vertical, %.2e m horizontal\n",
              s.final_trunk_height, s.height_drift, s.horizontal_drift);
  std::printf("  CVODE: %ld steps, %ld rhs evaluations, %ld Jacobians; wall %.2f s (%.1fx real time)\n",
              s.stats.steps, s.stats.rhs_evals, s.stats.jac_evals, s.wall_seconds,
              duration / s.wall_seconds);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"footfall: contact model fusion for event-based locomotion (MIT Cheetah 3)"};
  app.require_subcommand(1);

  fs::StandConfig stand;
  std::string stand_out;
  auto* cmd_stand = app.add_subcommand("stand", "drop the robot and hold a nominal pose with joint PD");
  cmd_stand->add_option("--duration", stand.duration, "simulated time [s]")->capture_default_str();
  cmd_stand->add_option("--drop", stand.drop_height, "initial foot clearance [m]")->capture_default_str();
  cmd_stand->add_option("--urdf", stand.urdf, "robot URDF (default: embedded Cheetah 3)");
  cmd_stand->add_option("--rtol", stand.integrator.rtol, "CVODE relative tolerance")->capture_default_str();
  cmd_stand->add_option("--atol-q", stand.integrator.atol_q, "CVODE absolute tolerance on q")->capture_default_str();
  cmd_stand->add_option("--atol-u", stand.integrator.atol_u, "CVODE absolute tolerance on u")->capture_default_str();
  cmd_stand->add_flag("--restart", stand.integrator.restart_at_samples,
                      "restart CVODE at every sample (reference runs)");
  cmd_stand->add_option("--out", stand_out, "CSV trace to write");
  cmd_stand->add_option("--slip-velocity", stand.contact.slip_velocity,
                        "friction regularization velocity [m/s]")->capture_default_str();
  cmd_stand->add_option("--joint-friction", stand.joint_friction, "URDF joint friction in the plant")
      ->capture_default_str();
  cmd_stand->add_option("--encoder-counts", stand.sensors.encoder_counts_per_motor_rev,
                        "encoder counts per motor revolution")->capture_default_str();
  cmd_stand->add_option("--kd", stand.kd, "joint PD damping [N m s/rad]")->capture_default_str();
  cmd_stand->add_option("--seed", stand.sensors.seed, "sensor noise seed")->capture_default_str();

  std::string main_out = "results";
  auto* cmd_main = app.add_subcommand("main", "the main job on the embedded Cheetah 3 model");
  cmd_main->add_option("--out", main_out, "output directory")->capture_default_str();

  CLI11_PARSE(app, argc, argv);
  try {
    if (*cmd_stand) {
      const auto s = fs::run_stand(stand, stand_out.empty() ? std::nullopt
                                                            : std::optional<std::string>(stand_out));
      print_stand(s, stand.duration);
      if (!stand_out.empty()) std::printf("  trace: %s\n", stand_out.c_str());
    } else if (*cmd_main) {
      std::filesystem::create_directories(main_out);
      const std::string trace = main_out + "/stand.csv";
      const auto s = fs::run_stand(stand, trace);
      print_stand(s, stand.duration);
      std::printf("  trace: %s\n", trace.c_str());
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "footfall: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
