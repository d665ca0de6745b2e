#include "footfall/scenarios/fmu_signals.hpp"

#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "footfall/fmu/sensor_estimator.hpp"
#include "footfall/fmu/signals.hpp"
#include "footfall/fmu/variables.hpp"
#include "footfall/model/robot_description.hpp"
#include "footfall/scenarios/output.hpp"
#include "text_format.hpp"

namespace footfall::scenarios {
namespace {

namespace fe = footfall::estimator;
namespace fm = footfall::model;


bool has_causality(const fmu::VariableDef& v, fmu::Causality c) { return v.causality == c; }

// FMI 2 scalar columns, or FMI 3 array columns, of the rows with causality c.
std::vector<std::string> columns(fmu::Causality c, bool fmi3) {
  std::vector<std::string> cols = {"time"};
  for (const auto& v : fmu::kVariables) {
    if (!has_causality(v, c)) continue;
    if (fmi3) {
      cols.emplace_back(v.name);
    } else {
      for (int e = 0; e < v.elements(); ++e) cols.push_back(fmu::scalar_name(v, e));
    }
  }
  return cols;
}

// A name with a comma (FMI 2's f_hat_W[leg,axis]) is quoted (RFC 4180).
void write_header(std::ostream& out, const std::vector<std::string>& cols) {
  for (std::size_t i = 0; i < cols.size(); ++i) {
    if (i > 0) out << ',';
    if (cols[i].find(',') != std::string::npos) {
      out << '"' << cols[i] << '"';
    } else {
      out << cols[i];
    }
  }
  out << "\n";
}

template <class ValueOf>
void write_row(std::ostream& out, double t, fmu::Causality c, bool fmi3, const ValueOf& value) {
  out << num17(t);
  for (const auto& v : fmu::kVariables) {
    if (!has_causality(v, c)) continue;
    for (int e = 0; e < v.elements(); ++e) {
      out << ((fmi3 && e > 0) ? " " : ",") << num17(value(v.id, e));
    }
  }
  out << "\n";
}

}  // namespace

std::string fmu_signals_unsupported(const SimulationConfig& cfg) {
  if (cfg.estimator_backend == EstimatorBackend::kExternalFmu) {
    return "its estimator is an external FMU (estimator.external_fmu); --fmu-inputs writes the "
           "signals and estimates of footfall's own FMU";
  }
  if (!cfg.urdf.empty()) {
    return "it uses the robot '" + cfg.urdf + "'; the FMU's model is the embedded Cheetah 3";
  }
  if (!cfg.mismatch.is_identity()) {
    return "its estimator model is mismatched (estimator.mismatch); the FMU's model is the "
           "embedded Cheetah 3 as it is";
  }
  return {};
}

std::vector<std::string> write_fmu_signals(const SimulationConfig& cfg, const SimulationResult& res,
                                           const std::string& dir, const std::string& stem) {
  if (res.estimator_inputs.empty()) {
    throw std::invalid_argument("run '" + cfg.name + "' recorded no estimator inputs");
  }
  // The in-process estimator as the master loop builds it (simulation.cpp): the estimator's
  // robot, its parameters, starting in stance.
  const std::string urdf = cfg.urdf.empty() ? fm::embedded_cheetah3_urdf() : cfg.urdf;
  fmu::InProcessEstimator est = loop_estimator(cfg, fm::load_quadruped(urdf, cfg.legs));
  const fe::EstimatorParams& params = est.estimator().params();

  const std::string base = (std::filesystem::path(dir) / stem).string();
  AtomicFile in2(base + ".fmi2.csv"), in3(base + ".fmi3.csv"), outs(base + ".outputs.csv"),
      pars(base + ".parameters.txt");
  write_header(in2.stream(), columns(fmu::Causality::kInput, false));
  write_header(in3.stream(), columns(fmu::Causality::kInput, true));
  write_header(outs.stream(), columns(fmu::Causality::kOutput, false));
  for (std::size_t k = 0; k < res.estimator_inputs.size(); ++k) {
    const double t = static_cast<double>(k) * cfg.dt;
    const fmu::SensorSample& s = res.estimator_inputs[k];
    const auto in_value = [&](fmu::Var id, int e) { return fmu::input_value(s, id, e); };
    write_row(in2.stream(), t, fmu::Causality::kInput, false, in_value);
    write_row(in3.stream(), t, fmu::Causality::kInput, true, in_value);
    const fe::EstimatorOutput& o = est.update(t, s);
    write_row(outs.stream(), t, fmu::Causality::kOutput, false,
              [&](fmu::Var id, int e) { return fmu::output_value(o, est.trunk_state(), id, e); });
  }
  pars.stream() << "# FMU parameters of run '" << cfg.name << "' (name = value)\n";
  for (const fmu::ParameterValue& p : fmu::parameter_values(params, fmu::kDefaultGravity, std::string(fmu::kDefaultUrdf),
                                                        cfg.estimator_rotors)) {
    const fmu::VariableDef& v = fmu::var(p.id);
    pars.stream() << v.name << " = "
                  << (v.type == fmu::VarType::kString ? p.text : num17(p.number)) << "\n";
  }
  std::vector<std::string> paths;
  for (AtomicFile* f : {&in2, &in3, &outs, &pars}) {
    f->commit();
    paths.push_back(f->path());
  }
  return paths;
}

}  // namespace footfall::scenarios
