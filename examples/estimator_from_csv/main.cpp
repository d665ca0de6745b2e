// Runs footfall's contact estimator, linked as a library, on a recorded input and prints the
// contact states; checks them against the outputs footfall itself recorded for the same run.
//
// Input: the CSVs `footfall run SCENARIO --fmu-inputs DIR` writes (DIR/<run>.fmi2.csv (FMI 2 scalar columns): one row
// per 1 kHz sample, columns time, q_joint[12], qd_joint[12], tau_joint[12], quat_WB[4], w_B[3],
// p_WB[3], v_WB[3], s_phi[4], phi[4]; DIR/<run>.outputs.csv: the estimator's outputs, among
// them s_hat[4] and p_contact[4]). The run must use the default estimator parameters (the
// scenario file sets no estimator keys).
//
// State and frames as the FMU takes them: q = (quat_WB (w, x, y, z), p_WB [m], joint angles
// [rad]), u = (R_WB w_B (angular velocity in World) [rad/s], v_WB [m/s], joint rates [rad/s]).
#include <footfall/estimator/estimator.hpp>
#include <footfall/model/rigid_body_terms.hpp>
#include <footfall/model/robot_description.hpp>

#include <Eigen/Geometry>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

struct Csv {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;
  int column(const std::string& name) const {
    for (std::size_t i = 0; i < header.size(); ++i)
      if (header[i] == name || header[i] == "\"" + name + "\"") return static_cast<int>(i);
    throw std::runtime_error("no column '" + name + "'");
  }
};

Csv read_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open " + path);
  Csv csv;
  std::string line;
  auto split = [](const std::string& l) {
    std::vector<std::string> cells;
    std::string cell;
    bool quoted = false;
    for (const char c : l) {
      if (c == '"') quoted = !quoted;
      if (c == ',' && !quoted) {
        cells.push_back(cell);
        cell.clear();
      } else {
        cell += c;
      }
    }
    cells.push_back(cell);
    return cells;
  };
  std::getline(in, line);
  csv.header = split(line);
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<double> row;
    for (const std::string& c : split(line)) row.push_back(std::stod(c));
    csv.rows.push_back(std::move(row));
  }
  return csv;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: %s ROBOT.urdf INPUTS.fmi2.csv OUTPUTS.csv\n", argv[0]);
    return 2;
  }
  try {
    namespace fe = footfall::estimator;
    namespace fm = footfall::model;
    const fm::RobotDescription robot = fm::load_quadruped(argv[1]);
    fm::RigidBodyTerms terms(robot, 9.81, fm::RotorModel::kArmature);
    fe::Estimator estimator{fe::EstimatorParams{}};
    const Csv in = read_csv(argv[2]), out = read_csv(argv[3]);
    if (in.rows.size() != out.rows.size()) throw std::runtime_error("row counts differ");
    auto col = [&](const char* base, int i) { return in.column(std::string(base) + "[" + std::to_string(i) + "]"); };
    Eigen::VectorXd q(19), u(18), tau(12);
    fe::DynamicsTerms dyn;
    long mismatches = 0;
    int last[4] = {-1, -1, -1, -1};
    for (std::size_t k = 0; k < in.rows.size(); ++k) {
      const std::vector<double>& r = in.rows[k];
      Eigen::Vector4d quat;
      for (int i = 0; i < 4; ++i) quat(i) = r[col("quat_WB", i)];
      quat /= quat.norm();
      const Eigen::Quaterniond quat_WB(quat(0), quat(1), quat(2), quat(3));
      Eigen::Vector3d w_B, p_WB, v_WB;
      for (int i = 0; i < 3; ++i) {
        w_B(i) = r[col("w_B", i)];
        p_WB(i) = r[col("p_WB", i)];
        v_WB(i) = r[col("v_WB", i)];
      }
      q.head<4>() = quat;
      q.segment<3>(4) = p_WB;
      u.head<3>() = quat_WB * w_B;
      u.segment<3>(3) = v_WB;
      for (int j = 0; j < 12; ++j) {
        q(7 + j) = r[col("q_joint", j)];
        u(6 + j) = r[col("qd_joint", j)];
        tau(j) = r[col("tau_joint", j)];
      }
      std::array<bool, fe::kNumLegs> s_phi;
      std::array<double, fe::kNumLegs> phi;
      for (int leg = 0; leg < fe::kNumLegs; ++leg) {
        s_phi[leg] = r[col("s_phi", leg)] != 0.0;
        phi[leg] = r[col("phi", leg)];
      }
      terms.compute(q, u, tau, dyn);
      const fe::EstimatorOutput& o = estimator.update(r[in.column("time")], dyn, s_phi, phi);
      for (int leg = 0; leg < fe::kNumLegs; ++leg) {
        const int s = o.legs[leg].s_hat ? 1 : 0;
        const double recorded = out.rows[k][out.column("s_hat[" + std::to_string(leg) + "]")];
        if (s != static_cast<int>(recorded)) ++mismatches;
        if (s != last[leg]) {
          std::printf("t = %.3f s  leg %d %s  (P(c) = %.3f)\n", r[in.column("time")], leg,
                      s ? "contact" : "swing", o.legs[leg].p_contact);
          last[leg] = s;
        }
      }
    }
    std::printf("%zu samples; s_hat differs from footfall's recorded outputs in %ld leg-samples\n",
                in.rows.size(), mismatches);
    return mismatches == 0 ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "estimator_from_csv: %s\n", e.what());
    return 1;
  }
}
