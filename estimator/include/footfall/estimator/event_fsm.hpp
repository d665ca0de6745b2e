// Event-based contact FSM, one per leg (paper Section VI, Fig. 10).
//
// The gait schedule (s_phi) still chooses the gait pattern, but each leg's control follows
// the detected contact s_hat. Inputs per tick and leg: time t [s], s_phi, s_hat.
//
// Modes and what they tell the controller (flags):
//   mode            hold_foot  balance_available  extend_to_ground  meaning
//   Swing               0             0                  0          follow the swing trajectory
//   EarlyContact        1             0                  0          contact while scheduled swing:
//                                                                   hold the foot where it is
//   Stance              0             1                  0          in contact, used for balance
//   LateContact         0             0                  1          scheduled stance, no contact:
//                                                                   keep extending toward the ground
//   ContactLost         0             0                  1          contact lost in stance (bounce,
//                                                                   slip): out of balance, re-detect
//   ContactTimeout      1             0                  0          searched search_timeout_s without
//                                                                   contact: stop extending, hold
//   Touchdown           1             0                  0          contact detected in (or at the
//                                                                   start of) scheduled stance: hold
//                                                                   the foot until t_delay_s passed
//
// The paper's rule (Section VI): "as soon as it detects a contact, it will attempt to hold the
// current foot position rather than following a trajectory. If the algorithm continues to
// detect contact after some delay time, t > t_delay + t_0, ... the balance controller will be
// notified that the leg is available for balance."
// The rule is about a leg that follows the swing trajectory and does not depend on the
// schedule. With FsmParams::hold_every_contact every touchdown of a swinging leg waits
// t_delay_s before balance: early in EarlyContact (also when the schedule reaches stance
// meanwhile), on time or late (from Swing or LateContact, in scheduled stance) in Touchdown.
// A stance leg that re-detects contact (ContactLost, ContactTimeout) balances at once either
// way: it is not landing from a swing, and holding it would leave a standing robot without
// support while its first estimates flicker (measured: a 10 ms hold there let the robot sink
// from standing and fall within 0.3 s, each re-detection restarting the timer).
// Without hold_every_contact (the default) or with t_delay_s = 0, contacts the schedule expects
// join the balance set at once (the rows marked [no hold]); only early contact waits.
// Why the default is off (measured, paper_flat_trot event mode, 0.8 s trot, touchdown depth
// 10 mm, unload_fraction 0.1): the rule with t_delay 10 ms gives 95.41 % accuracy and 91
// touchdown bounces against 98.63 % and 6 without it (t_delay 5 ms: 98.50 %, 6). In a
// duty-0.5 trot the pair that lands is held while the other pair lifts off, so for t_delay no
// leg balances, the trunk drops and the held feet rest at ~0 N (the ground truth flickers).
// The paper gives no t_delay and reports no trot numbers with the rule.
//
// Transition table. Rows are tried top to bottom within a mode; at most one transition per
// tick; "fell" = s_phi was 1 on the previous tick and is 0 now; tau = t - (entry time of the
// current mode). Time comparisons allow 1e-9 s of round-off, so a delay that is a whole
// number of ticks fires on that tick.
//   from            condition                          to              why
//   Swing           s_phi & s_hat                      Touchdown       on-time contact ([no hold]: Stance)
//   Swing           s_phi & !s_hat                     LateContact     schedule says stance, no contact
//   Swing           !s_phi & s_hat & armed             EarlyContact    unexpected contact
//   EarlyContact    !s_hat & s_phi                     LateContact     fleeting contact, now scheduled stance
//   EarlyContact    !s_hat & !s_phi                    Swing           fleeting contact: resume the swing
//   EarlyContact    s_hat & s_phi                      Stance          [no hold] the schedule caught up
//   EarlyContact    s_hat & tau >= t_delay_s           Stance          contact held t_delay: balance
//   Touchdown       fell                               Swing           lift-off follows the schedule
//   Touchdown       !s_hat & s_phi                     LateContact     fleeting contact: keep searching
//   Touchdown       !s_hat & !s_phi                    Swing           fleeting contact, stance over
//   Touchdown       tau >= t_delay_s                   Stance          contact held t_delay: balance
//   Stance          fell                               Swing           lift-off follows the schedule
//   Stance          !s_hat & s_phi                     ContactLost     bounce or slip
//   Stance          !s_hat & !s_phi                    Swing           early stance (before the scheduled
//                                                                      stance began) lost: resume swing
//   LateContact     !s_phi                             Swing           scheduled stance over, no contact
//   LateContact     s_hat                              Touchdown       late contact found ([no hold]: Stance)
//   LateContact     tau >= search_timeout_s            ContactTimeout
//   ContactLost     !s_phi                             Swing           lift-off follows the schedule
//   ContactLost     s_hat                              Stance          re-detected
//   ContactLost     tau >= search_timeout_s            ContactTimeout
//   ContactTimeout  !s_phi                             Swing           lift-off follows the schedule
//   ContactTimeout  s_hat                              Stance          contact after all
// "armed": early-contact detection in Swing waits until s_hat has read 0 at least once since
// the leg entered Swing (the entry tick included), because the detector still reports the
// old contact for a few ticks after a scheduled lift-off.
// t_delay_s is the paper's guard against fleeting contact; with hold_every_contact the
// schedule does not shorten it.
//
// Every transition is logged as {time, leg, from, to} in a ring buffer of fixed capacity
// (no allocation per tick, no printing); the oldest entries are overwritten when full.
#pragma once

#include <array>
#include <cstdint>
#include <string_view>
#include <vector>

#include "footfall/estimator/dynamics_terms.hpp"
#include "footfall/estimator/state_io.hpp"

namespace footfall::estimator {

enum class LegMode : int {
  kSwing = 0,
  kStance = 1,
  kEarlyContact = 2,
  kLateContact = 3,
  kContactLost = 4,
  kContactTimeout = 5,
  kTouchdown = 6,
};
inline constexpr int kNumLegModes = 7;

std::string_view leg_mode_name(LegMode mode);

struct LegFlags {
  bool hold_foot = false;          // hold the current foot position (do not track the swing)
  bool balance_available = false;  // the balance controller may use this leg
  bool extend_to_ground = false;   // keep extending the foot toward the ground
};
LegFlags leg_mode_flags(LegMode mode);

// The paper gives no values for the two times; the defaults are ours (10 ticks at 1 kHz
// against fleeting contact; about half a slow-trot stance for the search).
struct FsmParams {
  double t_delay_s = 0.01;         // early contact held this long -> balance [s], [0, 10]
  double search_timeout_s = 0.15;  // LateContact/ContactLost -> ContactTimeout [s], (0, 100]
  bool start_in_stance = false;    // initial mode Stance (robot standing) instead of Swing
  // The paper's rule: every touchdown of a swinging leg (early or scheduled) holds the foot
  // t_delay_s before balance (false: only early contact does; see above why false is the
  // default).
  bool hold_every_contact = false;
  int log_capacity = 256;          // transitions kept, [1, 1048576]
};

void validate(const FsmParams& params);

struct Transition {
  double time_s = 0.0;
  int leg = 0;
  LegMode from = LegMode::kSwing;
  LegMode to = LegMode::kSwing;
};

// Fixed-capacity ring of transitions, oldest first.
class TransitionLog {
 public:
  explicit TransitionLog(int capacity = 256);
  void push(const Transition& tr);
  int size() const { return static_cast<int>(count_); }   // entries held
  const Transition& operator[](int i) const;              // 0 = oldest held
  std::uint64_t total() const { return total_; }          // ever logged
  std::uint64_t dropped() const { return total_ - count_; }
  int capacity() const { return static_cast<int>(ring_.size()); }
  void clear();

  // A restore point (see Estimator::Checkpoint): the ring's bookkeeping plus the entries the
  // next kMaxUndo pushes could overwrite, so undoing up to kMaxUndo pushes costs no copy of
  // the whole ring.
  static constexpr int kMaxUndo = 8;
  struct Mark {
    std::size_t head = 0, count = 0;
    std::uint64_t total = 0;
    std::array<Transition, kMaxUndo> overwritten{};  // ring slots head, head + 1, ...
  };
  void mark(Mark& m) const;
  // Back to the mark; throws std::logic_error if more than kMaxUndo pushes came since.
  void undo_to(const Mark& m);

  void save_state(StateWriter& out) const;
  void load_state(StateReader& in);

 private:
  std::vector<Transition> ring_;
  std::size_t head_ = 0;   // index of the oldest entry
  std::size_t count_ = 0;
  std::uint64_t total_ = 0;
};

// Per-leg mutable state (plain values).
struct LegFsmState {
  LegMode mode = LegMode::kSwing;
  double t_entered_s = 0.0;  // time the current mode was entered
  bool prev_s_phi = false;   // s_phi on the previous tick
  bool armed = false;        // Swing: s_hat has read 0 since entry
  bool started = false;      // at least one tick processed (t_entered_s valid)
};

class EventFsm {
 public:
  explicit EventFsm(const FsmParams& params = {});

  // One tick for all legs; returns how many transitions it made (and logged).
  int update(double t_s, const std::array<bool, kNumLegs>& s_phi,
             const std::array<bool, kNumLegs>& s_hat);
  void reset();

  LegMode mode(int leg) const { return legs_[leg].mode; }
  LegFlags flags(int leg) const { return leg_mode_flags(legs_[leg].mode); }
  const LegFsmState& leg_state(int leg) const { return legs_[leg]; }
  const TransitionLog& log() const { return log_; }
  TransitionLog& log() { return log_; }
  const FsmParams& params() const { return params_; }

  void save_state(StateWriter& out) const;
  void load_state(StateReader& in);

  // Restore point of the per-leg state and the log (one update() logs at most kNumLegs).
  struct Checkpoint {
    std::array<LegFsmState, kNumLegs> legs{};
    TransitionLog::Mark log;
  };
  void save_checkpoint(Checkpoint& cp) const;
  void rollback(const Checkpoint& cp);

 private:
  LegMode next_mode(const LegFsmState& leg, double t_s, bool s_phi, bool s_hat) const;
  // Where a contact the schedule expects goes: Touchdown (hold t_delay) or Stance.
  LegMode scheduled_contact() const;

  FsmParams params_;
  std::array<LegFsmState, kNumLegs> legs_{};
  TransitionLog log_;
};

}  // namespace footfall::estimator
