// The controller's parameter table (control/parameters.hpp) against ControllerParams: each
// scalar row reads and writes its own member and no other, each vector row its own three, the
// defaults are in range, and a value outside a row's range is named with its element.
#include "footfall/control/parameters.hpp"

#include <gtest/gtest.h>

#include <set>
#include <string>

#include "../support/param_values.hpp"

namespace fc = footfall::control;

TEST(ControllerParameterTable, NamesAreUniqueAndEachRowOwnsItsMembers) {
  std::set<std::string> names;
  footfall::testing::expect_rows_own_their_members(fc::controller_parameters(), names);
  const fc::ControllerParams base;
  for (const fc::ControllerVectorDef& row : fc::controller_vector_parameters()) {
    EXPECT_TRUE(names.insert(std::string(row.name)).second) << "duplicate " << row.name;
    EXPECT_EQ(row.size, 3) << row.name;
    for (int i = 0; i < row.size; ++i) {
      fc::ControllerParams p;
      row.set(p, i, row.get(base, i) + 0.5);
      EXPECT_EQ(row.get(p, i), row.get(base, i) + 0.5) << row.name << "[" << i << "]";
      for (const fc::ControllerVectorDef& other : fc::controller_vector_parameters())
        for (int k = 0; k < other.size; ++k)
          if (&other != &row || k != i) {
            EXPECT_EQ(other.get(p, k), other.get(base, k)) << row.name << " also changed " << other.name;
          }
      for (const fc::ControllerParamDef& scalar : fc::controller_parameters())
        EXPECT_EQ(scalar.get(p), scalar.get(base)) << row.name << " also changed " << scalar.name;
    }
  }
}

TEST(ControllerParameterTable, DefaultsAreInRangeAndBadValuesAreNamed) {
  EXPECT_FALSE(fc::find_problem(fc::ControllerParams{}).has_value());
  EXPECT_NO_THROW(fc::ControllerParams{}.validate());
  fc::ControllerParams p;
  p.swing.gains.kd[2] = -1.0;
  EXPECT_EQ(fc::find_problem(p).value_or(""),
            "parameter swing.kd[2] = -1 is outside its range: must be in [0, 10000] N.s/m");
  fc::ControllerParams q;
  q.balance.mu = 0.0;
  EXPECT_EQ(fc::find_problem(q).value_or(""),
            "parameter balance.mu = 0 is outside its range: must be in (0, 5]");
}
