// The estimator FMU's table-derived data: its instantiation token and the texts the
// generator writes around the table.
#include "footfall/fmu/variables.hpp"

namespace footfall::fmu {

std::string instantiation_token() {
  static const std::string token =
      table_token(kVariables, "footfall-estimator-fmu/1");  // a function of the table
  return token;
}

const ModelInfo& estimator_model_info() {
  static const ModelInfo info{
      .title = "footfall estimator FMU",
      .description =
          "footfall contact-model-fusion estimator and event FSM (Bledt et al., ICRA 2018): "
          "momentum observer, foot forces, phase/height/force contact models with Kalman "
          "fusion, per-leg event-based contact FSM. Inputs set at the communication point t "
          "are the sample at t; the outputs at t are its estimate (direct feedthrough); "
          "doStep(t, h) commits it and advances to t + h.",
      .conventions =
          "Time convention (the standard co-simulation model): inputs set at the communication\n"
          "point t are the sample at t (tau_joint = the torque that acted over (t - h, t]); the\n"
          "outputs read at t are the estimate for that sample (direct feedthrough: computed on\n"
          "the first read after the inputs were set; setting them again at t recomputes it).\n"
          "The inputs set in initialization mode are the sample at startTime. doStep(t, h)\n"
          "commits the sample at t and advances to t + h. h must equal the parameter\n"
          "sample_period (fixed step) and t the previous point plus its step; otherwise an\n"
          "error with a message. The k-th sample's time is startTime + k * sample_period.\n",
      .table_source = "fmu/include/footfall/fmu/variables.hpp",
      .variables = kVariables,
      .log_descriptions = {"Event-FSM transitions (time, leg, from, to)",
                           "Every FMI call on an instance, by function name", "Warnings",
                           "Discarded steps (sample refused by the estimator)",
                           "Errors: refused calls, bad arguments, failed initialization",
                           "Fatal errors"},
      .instantiation_token = &instantiation_token,
      .default_step = var(Var::kSamplePeriod).start,
      .direct_feedthrough = true,
  };
  return info;
}

}  // namespace footfall::fmu
