// The test FMUs' FMU state (FMI 2.0 section 2.1.8, FMI 3.0 section 2.3.6: Get/Set/Free
// FMUState and their serialization), shared by both skeletons: the instance's mode and time
// and the model's own bytes (Model::save / Model::load). Serialized as a little-endian
// int32 mode, a float64 time and the model's bytes; deserialize() checks the size and the mode.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

namespace footfall::test_fmu {

struct SavedState {
  std::int32_t mode = 0;  // the skeleton's Mode
  double time = 0.0;
  std::vector<unsigned char> model;
};

inline constexpr std::size_t kSavedStateHeader = sizeof(std::int32_t) + sizeof(double);

inline std::size_t serialized_size(const SavedState& s) { return kSavedStateHeader + s.model.size(); }

inline void serialize(const SavedState& s, unsigned char* out) {
  std::memcpy(out, &s.mode, sizeof s.mode);
  std::memcpy(out + sizeof s.mode, &s.time, sizeof s.time);
  if (!s.model.empty()) std::memcpy(out + kSavedStateHeader, s.model.data(), s.model.size());
}

// false: too short, or a mode outside [0, modes).
inline bool deserialize(const unsigned char* in, std::size_t n, int modes, SavedState& s) {
  if (in == nullptr || n < kSavedStateHeader) return false;
  std::memcpy(&s.mode, in, sizeof s.mode);
  std::memcpy(&s.time, in + sizeof s.mode, sizeof s.time);
  if (s.mode < 0 || s.mode >= modes) return false;
  s.model.assign(in + kSavedStateHeader, in + n);
  return true;
}

}  // namespace footfall::test_fmu
