// SPDX-License-Identifier: MIT
/// @file The cell-tree search predicts exactly the next collision an O(N^2) search over all pairs
/// and all periodic images finds, at every step, in every domain kind, monodisperse and with a
/// size ratio of 10 (which exercises the search down the tree); one size also on the cells alone
/// (lists off), where a search after a transfer reads only the layer of cells that came into reach.
#include <gtest/gtest.h>

#include "test_ls_oracle_support.hpp"

namespace packforge {
namespace {

using test::Box;
using test::OracleCase;
using test::case_name;
using test::run_oracle;

class LsOracle : public testing::TestWithParam<OracleCase> {};

TEST_P(LsOracle, TreeFindsTheSameNextCollisionAsBruteForce) {
  // On the cells alone, more particles in a larger box, for transfers among the collisions.
  const OracleCase& c = GetParam();
  run_oracle(c, c.polydisperse ? 100 : c.cells ? 150 : 60, c.polydisperse ? 0.01 : 100.0);
}

INSTANTIATE_TEST_SUITE_P(
    Fast, LsOracle,
    testing::Values(OracleCase{Box::periodic, false, 4000}, OracleCase{Box::rigid, false, 4000},
                    OracleCase{Box::cylinder_periodic, false, 4000}, OracleCase{Box::cylinder_rigid, false, 4000},
                    OracleCase{Box::periodic, true, 1500}, OracleCase{Box::rigid, true, 1500},
                    OracleCase{Box::periodic, false, 4000, true}, OracleCase{Box::rigid, false, 4000, true},
                    OracleCase{Box::cylinder_periodic, false, 4000, true},
                    OracleCase{Box::cylinder_rigid, false, 4000, true}),
    case_name);

}  // namespace
}  // namespace packforge
