// Log categories of the estimator FMU (listed in modelDescription.xml's LogCategories).
#pragma once

#include <array>
#include <string_view>

namespace footfall::fmu {

enum class LogCategory : int {
  kEvents,         // FSM transitions
  kCalls,          // every API call
  kStatusWarning,
  kStatusDiscard,
  kStatusError,
  kStatusFatal,
  kCount
};
inline constexpr int kNumLogCategories = static_cast<int>(LogCategory::kCount);
struct LogCategoryDef {
  std::string_view name;
  std::string_view description;
  bool debug;  // only with debug logging on (otherwise on unless switched off)
};
inline constexpr std::array<LogCategoryDef, kNumLogCategories> kLogCategories = {{
    {"logEvents", "Event-FSM transitions (time, leg, from, to)", true},
    {"logCalls", "Every FMI call on an instance, by function name", true},
    {"logStatusWarning", "Warnings", false},
    {"logStatusDiscard", "Discarded steps (sample refused by the estimator)", false},
    {"logStatusError", "Errors: refused calls, bad arguments, failed initialization", false},
    {"logStatusFatal", "Fatal errors", false},
}};

}  // namespace footfall::fmu
