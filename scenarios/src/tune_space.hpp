// The contact-model tuner's search space (tune.cpp), shared with the tune command
// (tune_command.cpp): which estimator parameters are searched, within which bounds, and the
// options' checks. Private to scenarios/src.
#pragma once

#include <vector>

#include "footfall/estimator/parameters.hpp"
#include "footfall/scenarios/tune.hpp"

namespace footfall::scenarios::tune_detail {

namespace fe = footfall::estimator;

// A tuned value is a row of the estimator's parameter table (estimator/parameters.hpp) with
// the search's bounds, which must lie inside the row's valid range.
struct ParamSlot {
  TuneParameterInfo info;
  const fe::ParamDef* row;
  double get(const TunedParams& p) const { return row->get(as_estimator(p)); }
  void set(TunedParams& p, double v) const {
    fe::EstimatorParams e = as_estimator(p);
    row->set(e, v);
    p = {e.contact, e.hysteresis};
  }
  static fe::EstimatorParams as_estimator(const TunedParams& p) {
    fe::EstimatorParams e;
    e.contact = p.contact;
    e.hysteresis = p.hysteresis;
    return e;
  }
};

// The searched rows (the means only with TuneOptions::tune_means), each with its bounds.
std::vector<ParamSlot> slots(const TuneOptions& o);

// Throws std::invalid_argument naming the option that is out of range.
void check_options(const TuneOptions& o);

}  // namespace footfall::scenarios::tune_detail
