// Test helper for parameter tables (estimator/param_table.hpp): a value of a row that is not
// its default and that the row allows, for tests that set each row in turn.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <span>
#include <string>

#include "footfall/estimator/param_table.hpp"

namespace footfall::testing {

// An allowed value of row p other than its default, for which keep(v) holds (e.g. the rules
// across rows). Booleans flip, choices and integers step by one, reals are picked inside the
// range (an infinite end is replaced by the other end -+ 10). A failure when none is found.
template <class P, class G, class Keep>
double other_value(const estimator::ParamRow<P, G>& p, Keep keep) {
  const double d = estimator::default_value(p);
  double candidates[3] = {};
  switch (p.kind) {
    case estimator::ParamKind::kBoolean: candidates[0] = d != 0.0 ? 0.0 : 1.0; break;
    case estimator::ParamKind::kChoice:
      candidates[0] = std::fmod(d + 1.0, static_cast<double>(p.choices.size()));
      break;
    case estimator::ParamKind::kInteger:
      candidates[0] = d + 1.0 <= p.range.hi ? d + 1.0 : d - 1.0;
      break;
    case estimator::ParamKind::kReal: {
      const double lo = std::isfinite(p.range.lo) ? p.range.lo : -1.0;
      const double hi = std::isfinite(p.range.hi) ? p.range.hi : lo + 10.0;
      const double f[3] = {0.37, 0.77, 0.002};
      for (int i = 0; i < 3; ++i) candidates[i] = lo + f[i] * (hi - lo);
      break;
    }
  }
  for (const double v : candidates)
    if (v != d && estimator::allowed(p, v) && keep(v)) return v;
  ADD_FAILURE() << "no other value for " << p.name;
  return d;
}

template <class P, class G>
double other_value(const estimator::ParamRow<P, G>& p) {
  return other_value(p, [](double) { return true; });
}

// Setting a row changes that row's value only (a row pointing at another row's member, or two
// rows at one member, fails here); each row has a doc line; names are unique across the tables
// given the same `names` (one FMU namespace).
template <class P, class G>
void expect_rows_own_their_members(std::span<const estimator::ParamRow<P, G>> rows, std::set<std::string>& names) {
  for (const estimator::ParamRow<P, G>& p : rows) {
    EXPECT_TRUE(names.insert(std::string(p.name)).second) << "duplicate " << p.name;
    EXPECT_FALSE(p.doc.empty()) << p.name;
    P e{};
    const double v = other_value(p);
    p.set(e, v);
    EXPECT_EQ(p.get(e), v) << p.name;
    for (const estimator::ParamRow<P, G>& q : rows) {
      if (&q == &p) continue;
      EXPECT_EQ(q.get(e), estimator::default_value(q)) << p.name << " also changed " << q.name;
    }
  }
}

}  // namespace footfall::testing
