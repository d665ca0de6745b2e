// The test FMUs' model: a schedule pass-through contact estimator, the baseline MIT's public
// code uses (contact estimate = scheduled contact). Per leg FR, FL, RR, RL:
//
//   s_hat(k) = s_phi(max(k - lag_samples, 0))
//
// where k counts the communication points since initialization (the sample set in
// initialization mode is k = 0) and lag_samples >= 0 is the FMU's only parameter (start 0: a
// pure pass-through). Direct feedthrough: s_hat at a point is computed from the s_phi set at
// that point; doStep commits the point's s_phi to the history. Shared by the FMI 3.0 and the
// FMI 2.0 binaries (passthrough_fmi3.cpp, passthrough_fmi2.cpp), version independent.
#pragma once

#include <array>
#include <cstddef>
#include <cstring>
#include <deque>
#include <string>
#include <vector>

namespace footfall::test_fmu {

inline constexpr std::size_t kLegs = 4;
using Legs = std::array<bool, kLegs>;

class Passthrough {
 public:
  void set_lag(int lag) { lag_ = lag; }
  int lag() const { return lag_; }
  Legs& s_phi() { return s_phi_; }
  // The estimate at the current point.
  Legs s_hat() const {
    const auto lag = static_cast<std::size_t>(lag_);
    if (lag == 0 || history_.empty()) return s_phi_;
    return history_.size() >= lag ? history_[lag - 1] : history_.back();
  }
  // doStep: the current point's sample joins the history (most recent first).
  void commit() {
    if (lag_ == 0) return;
    history_.push_front(s_phi_);
    while (history_.size() > static_cast<std::size_t>(lag_)) history_.pop_back();
  }
  void reset() {
    history_.clear();
    s_phi_.fill(true);
    lag_ = 0;
  }
  // The FMU state's model part: lag, s_phi and the history, one byte per flag.
  std::vector<unsigned char> bytes() const {
    std::vector<unsigned char> b(sizeof(int));
    std::memcpy(b.data(), &lag_, sizeof(int));
    for (bool s : s_phi_) b.push_back(s ? 1 : 0);
    for (const Legs& h : history_)
      for (bool s : h) b.push_back(s ? 1 : 0);
    return b;
  }
  // false: not bytes() of a pass-through (size, flag values, a history longer than the lag).
  bool from_bytes(const std::vector<unsigned char>& b) {
    if (b.size() < sizeof(int) + kLegs || (b.size() - sizeof(int)) % kLegs != 0) return false;
    for (std::size_t i = sizeof(int); i < b.size(); ++i)
      if (b[i] > 1) return false;
    int lag = 0;
    std::memcpy(&lag, b.data(), sizeof(int));
    const std::size_t entries = (b.size() - sizeof(int)) / kLegs - 1;
    if (lag < 0 || entries > static_cast<std::size_t>(lag)) return false;
    lag_ = lag;
    std::size_t at = sizeof(int);
    for (std::size_t l = 0; l < kLegs; ++l) s_phi_[l] = b[at++] != 0;
    history_.assign(entries, Legs{});
    for (Legs& h : history_)
      for (std::size_t l = 0; l < kLegs; ++l) h[l] = b[at++] != 0;
    return true;
  }

 private:
  Legs s_phi_{true, true, true, true};  // the start values
  int lag_ = 0;
  std::deque<Legs> history_;
};

}  // namespace footfall::test_fmu
