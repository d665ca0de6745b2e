#include "footfall/estimator/event_fsm.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "validate.hpp"

namespace footfall::estimator {
namespace {

constexpr double kTimeTolerance_s = 1e-9;

// Durations are differences of absolute sample times, each rounded to the spacing of doubles
// at t (2.4e-7 s at t = 1.7e9 s): allow 1e-9 s plus 8 rounding steps of t, so a wait of n
// samples ends on the same sample at any start time (tests/estimator/start_time_test.cpp).
bool elapsed(double t_s, double since_s, double duration_s) {
  const double tol =
      kTimeTolerance_s + 8.0 * std::numeric_limits<double>::epsilon() * std::abs(t_s);
  return t_s - since_s >= duration_s - tol;
}

LegMode mode_from_int(std::int64_t v) {
  if (v < 0 || v >= kNumLegModes) {
    throw std::invalid_argument("footfall::estimator: state snapshot holds leg mode " +
                                std::to_string(v) + ", valid are 0.." +
                                std::to_string(kNumLegModes - 1));
  }
  return static_cast<LegMode>(v);
}

}  // namespace

std::string_view leg_mode_name(LegMode mode) {
  switch (mode) {
    case LegMode::kSwing: return "Swing";
    case LegMode::kStance: return "Stance";
    case LegMode::kEarlyContact: return "EarlyContact";
    case LegMode::kLateContact: return "LateContact";
    case LegMode::kContactLost: return "ContactLost";
    case LegMode::kContactTimeout: return "ContactTimeout";
    case LegMode::kTouchdown: return "Touchdown";
  }
  return "unknown";
}

LegFlags leg_mode_flags(LegMode mode) {
  switch (mode) {
    case LegMode::kSwing: return {false, false, false};
    case LegMode::kStance: return {false, true, false};
    case LegMode::kEarlyContact: return {true, false, false};
    case LegMode::kLateContact:
    case LegMode::kContactLost: return {false, false, true};
    case LegMode::kContactTimeout:
    case LegMode::kTouchdown: return {true, false, false};
  }
  return {};
}

void validate(const FsmParams& params) {
  EstimatorParams e;
  e.fsm = params;
  detail::check_group(e, ParamGroup::kFsm);
}

// ---------------------------------------------------------------------------------------------
TransitionLog::TransitionLog(int capacity) {
  detail::require(capacity >= 1 && capacity <= (1 << 20), "log_capacity", capacity,
                  "a whole number in [1, 1048576]");
  ring_.resize(static_cast<std::size_t>(capacity));
}

void TransitionLog::push(const Transition& tr) {
  const std::size_t cap = ring_.size();
  if (count_ < cap) {
    ring_[(head_ + count_) % cap] = tr;
    ++count_;
  } else {
    ring_[head_] = tr;  // overwrite the oldest
    head_ = (head_ + 1) % cap;
  }
  ++total_;
}

const Transition& TransitionLog::operator[](int i) const {
  assert(i >= 0 && static_cast<std::size_t>(i) < count_);
  return ring_[(head_ + static_cast<std::size_t>(i)) % ring_.size()];
}

void TransitionLog::clear() {
  head_ = 0;
  count_ = 0;
  total_ = 0;
}

void TransitionLog::mark(Mark& m) const {
  m.head = head_;
  m.count = count_;
  m.total = total_;
  const std::size_t cap = ring_.size();
  // Pushes fill the free slots first, then overwrite from head_ on: save what may be lost.
  if (count_ + kMaxUndo > cap) {
    // (head_ < cap: one conditional subtraction wraps the index; no division per tick.)
    for (std::size_t k = 0, i = head_; k < std::min<std::size_t>(kMaxUndo, cap); ++k) {
      m.overwritten[k] = ring_[i];
      if (++i == cap) i = 0;
    }
  }
}

void TransitionLog::undo_to(const Mark& m) {
  if (total_ < m.total || total_ - m.total > kMaxUndo) {
    throw std::logic_error("footfall::estimator: transition log cannot be rolled back over " +
                           std::to_string(total_ - m.total) + " pushes");
  }
  const std::size_t cap = ring_.size();
  if (m.count + kMaxUndo > cap) {
    for (std::size_t k = 0, i = m.head; k < std::min<std::size_t>(kMaxUndo, cap); ++k) {
      ring_[i] = m.overwritten[k];
      if (++i == cap) i = 0;
    }
  }
  head_ = m.head;
  count_ = m.count;
  total_ = m.total;
}

void TransitionLog::save_state(StateWriter& out) const {
  out.put_int(static_cast<std::int64_t>(ring_.size()));
  out.put_int(static_cast<std::int64_t>(count_));
  out.put_int(static_cast<std::int64_t>(total_));
  for (int i = 0; i < size(); ++i) {
    const Transition& tr = (*this)[i];
    out.put(tr.time_s);
    out.put_int(tr.leg);
    out.put_int(static_cast<int>(tr.from));
    out.put_int(static_cast<int>(tr.to));
  }
}

void TransitionLog::load_state(StateReader& in) {
  const std::int64_t cap = in.get_int();
  if (cap != static_cast<std::int64_t>(ring_.size())) {
    throw std::invalid_argument("footfall::estimator: state snapshot has a transition log of "
                                "capacity " + std::to_string(cap) + ", this one has " +
                                std::to_string(ring_.size()));
  }
  const std::int64_t count = in.get_int();
  const std::int64_t total = in.get_int();
  if (count < 0 || count > cap || total < count) {
    throw std::invalid_argument("footfall::estimator: state snapshot has an inconsistent "
                                "transition log (count " + std::to_string(count) + ", total " +
                                std::to_string(total) + ")");
  }
  head_ = 0;
  count_ = static_cast<std::size_t>(count);
  total_ = static_cast<std::uint64_t>(total);
  for (std::size_t i = 0; i < count_; ++i) {
    Transition& tr = ring_[i];
    tr.time_s = in.get();
    const std::int64_t leg = in.get_int();
    if (leg < 0 || leg >= kNumLegs) {
      throw std::invalid_argument("footfall::estimator: state snapshot holds leg index " +
                                  std::to_string(leg));
    }
    tr.leg = static_cast<int>(leg);
    tr.from = mode_from_int(in.get_int());
    tr.to = mode_from_int(in.get_int());
  }
}

// ---------------------------------------------------------------------------------------------
EventFsm::EventFsm(const FsmParams& params) : params_(params), log_(params.log_capacity) {
  validate(params);
  reset();
}

void EventFsm::reset() {
  for (auto& leg : legs_) {
    leg = LegFsmState{};
    leg.mode = params_.start_in_stance ? LegMode::kStance : LegMode::kSwing;
    leg.prev_s_phi = params_.start_in_stance;
  }
  log_.clear();
}

LegMode EventFsm::scheduled_contact() const {
  return params_.hold_every_contact && params_.t_delay_s > 0 ? LegMode::kTouchdown
                                                              : LegMode::kStance;
}

LegMode EventFsm::next_mode(const LegFsmState& leg, double t_s, bool s_phi, bool s_hat) const {
  const bool fell = leg.prev_s_phi && !s_phi;
  switch (leg.mode) {
    case LegMode::kSwing:
      if (s_phi) return s_hat ? scheduled_contact() : LegMode::kLateContact;
      if (s_hat && leg.armed) return LegMode::kEarlyContact;
      return LegMode::kSwing;
    case LegMode::kEarlyContact:
      if (!s_hat) return s_phi ? LegMode::kLateContact : LegMode::kSwing;
      if (s_phi && !params_.hold_every_contact) return LegMode::kStance;
      if (elapsed(t_s, leg.t_entered_s, params_.t_delay_s)) return LegMode::kStance;
      return LegMode::kEarlyContact;
    case LegMode::kTouchdown:
      if (fell) return LegMode::kSwing;
      if (!s_hat) return s_phi ? LegMode::kLateContact : LegMode::kSwing;
      if (elapsed(t_s, leg.t_entered_s, params_.t_delay_s)) return LegMode::kStance;
      return LegMode::kTouchdown;
    case LegMode::kStance:
      if (fell) return LegMode::kSwing;
      if (!s_hat) return s_phi ? LegMode::kContactLost : LegMode::kSwing;
      return LegMode::kStance;
    case LegMode::kLateContact:
    case LegMode::kContactLost:
      if (!s_phi) return LegMode::kSwing;
      if (s_hat) return leg.mode == LegMode::kLateContact ? scheduled_contact() : LegMode::kStance;
      if (elapsed(t_s, leg.t_entered_s, params_.search_timeout_s)) return LegMode::kContactTimeout;
      return leg.mode;
    case LegMode::kContactTimeout:
      if (!s_phi) return LegMode::kSwing;
      if (s_hat) return LegMode::kStance;
      return LegMode::kContactTimeout;
  }
  return leg.mode;
}

int EventFsm::update(double t_s, const std::array<bool, kNumLegs>& s_phi,
                     const std::array<bool, kNumLegs>& s_hat) {
  int transitions = 0;
  for (int i = 0; i < kNumLegs; ++i) {
    LegFsmState& leg = legs_[i];
    if (!leg.started) {
      leg.t_entered_s = t_s;  // the initial mode counts as entered at the first tick
      leg.started = true;
    }
    if (leg.mode == LegMode::kSwing && !s_hat[i]) leg.armed = true;
    const LegMode next = next_mode(leg, t_s, s_phi[i], s_hat[i]);
    if (next != leg.mode) {
      log_.push({t_s, i, leg.mode, next});
      leg.mode = next;
      leg.t_entered_s = t_s;
      if (next == LegMode::kSwing) leg.armed = !s_hat[i];
      ++transitions;
    }
    leg.prev_s_phi = s_phi[i];
  }
  return transitions;
}

void EventFsm::save_checkpoint(Checkpoint& cp) const {
  cp.legs = legs_;
  log_.mark(cp.log);
}

void EventFsm::rollback(const Checkpoint& cp) {
  legs_ = cp.legs;
  log_.undo_to(cp.log);
}

void EventFsm::save_state(StateWriter& out) const {
  for (const auto& leg : legs_) {
    out.put_int(static_cast<int>(leg.mode));
    out.put(leg.t_entered_s);
    out.put_bool(leg.prev_s_phi);
    out.put_bool(leg.armed);
    out.put_bool(leg.started);
  }
  log_.save_state(out);
}

void EventFsm::load_state(StateReader& in) {
  for (auto& leg : legs_) {
    leg.mode = mode_from_int(in.get_int());
    leg.t_entered_s = in.get();
    leg.prev_s_phi = in.get_bool();
    leg.armed = in.get_bool();
    leg.started = in.get_bool();
  }
  log_.load_state(in);
}

}  // namespace footfall::estimator
