#include "footfall/model/leg_map_text.hpp"

#include <initializer_list>
#include <stdexcept>
#include <vector>

#include "footfall/model/legs.hpp"

namespace footfall::model {

namespace {

std::vector<std::string_view> split(std::string_view s, char sep) {
  std::vector<std::string_view> out;
  for (;;) {
    const std::size_t at = s.find(sep);
    out.push_back(s.substr(0, at));
    if (at == std::string_view::npos) return out;
    s.remove_prefix(at + 1);
  }
}

int leg_index(std::string_view name) {
  for (int leg = 0; leg < kNumLegs; ++leg)
    if (kLegNames[leg] == name) return leg;
  return -1;
}

}  // namespace

LegMapConfig parse_leg_map(std::string_view text, const LegMapConfig& base) {
  // The message from its pieces (+= rather than operator+: GCC 12's -Wrestrict false positive).
  const auto bad = [&](std::initializer_list<std::string_view> why) {
    std::string msg;
    for (const std::string_view w : why) msg += w;
    msg += " (expected ";
    msg += kLegMapGrammar;
    msg += "), got '";
    msg += text;
    msg += "'";
    throw std::invalid_argument(msg);
  };
  LegMapConfig legs = base;
  if (text.empty()) return legs;
  std::array<bool, kNumLegs> seen{};
  for (const std::string_view item : split(text, ',')) {
    const std::size_t eq = item.find('=');
    if (eq == std::string_view::npos) bad({"'", item, "' has no '='"});
    const std::string leg_name(item.substr(0, eq));
    const int leg = leg_index(leg_name);
    if (leg < 0) bad({"unknown leg '", leg_name, "'"});
    if (seen[static_cast<std::size_t>(leg)]) bad({"leg ", leg_name, " given twice"});
    seen[static_cast<std::size_t>(leg)] = true;
    const std::vector<std::string_view> names = split(item.substr(eq + 1), ':');
    if (names.size() != 1 && names.size() != 4) bad({"leg ", leg_name, ": give FOOT or FOOT:ABAD:HIP:KNEE"});
    for (std::size_t k = names.size() == 4 ? 1 : 0; k < names.size(); ++k)
      if (names[k].empty()) bad({"leg ", leg_name, ": empty name"});
    auto& foot = legs.foot_links[static_cast<std::size_t>(leg)];
    foot = std::string(names[0]);
    auto& joints = legs.joints[static_cast<std::size_t>(leg)];
    for (std::size_t k = 1; k < names.size(); ++k) joints[k - 1] = std::string(names[k]);
  }
  return legs;
}

std::string leg_map_text(const LegMapConfig& legs) {
  const auto checked = [](const std::string& name, int leg) -> const std::string& {
    if (name.find_first_of(",:=") != std::string::npos)
      throw std::invalid_argument("leg " + std::string(kLegNames[leg]) + ": the name '" + name +
                                  "' holds a separator (',', ':' or '='), which a leg map text "
                                  "cannot spell");
    return name;
  };
  std::string out;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const auto& foot = legs.foot_links[static_cast<std::size_t>(leg)];
    const auto& joints = legs.joints[static_cast<std::size_t>(leg)];
    int given = 0;
    for (const std::string& j : joints) given += j.empty() ? 0 : 1;
    if (foot.empty() && given == 0) continue;
    if (given != 0 && given != kJointsPerLeg)
      throw std::invalid_argument("leg " + std::string(kLegNames[leg]) +
                                  ": a leg map text overrides all three joints or none");
    if (!out.empty()) out += ',';
    out += kLegNames[leg];
    out += '=';
    out += checked(foot, leg);
    if (given == 0) continue;
    for (const std::string& j : joints) {
      out += ':';
      out += checked(j, leg);
    }
  }
  return out;
}

bool has_leg_overrides(const LegMapConfig& legs) {
  for (int leg = 0; leg < kNumLegs; ++leg) {
    if (!legs.foot_links[static_cast<std::size_t>(leg)].empty()) return true;
    for (const std::string& j : legs.joints[static_cast<std::size_t>(leg)])
      if (!j.empty()) return true;
  }
  return false;
}

}  // namespace footfall::model
