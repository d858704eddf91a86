// SPDX-License-Identifier: BSD-3-Clause
// The extreme-case suite's main: the tests, then the table (ExtremeTable.h).
#include "ExtremeTable.h"

int main(int argc, char** argv)
{
  ::testing::InitGoogleTest(&argc, argv);
  ::testing::AddGlobalTestEnvironment(new extreme::TableWriter);
  return RUN_ALL_TESTS();
}
