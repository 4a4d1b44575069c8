// SPDX-License-Identifier: MIT
// process.homogeneous_wetting as a library: descriptor, schema conventions, README.
#if defined(__GNUC__) && !defined(__clang__) && __GNUC__ == 12
#pragma GCC diagnostic ignored "-Wrestrict"
#endif
#include <gtest/gtest.h>

#include "contact_common/testing/descriptor_checks.hpp"

TEST(HomogeneousWetting, DescriptorSchemaAndReadme) {
  granula::contact::testing::expect_descriptor_schema_and_readme("process_homogeneous_wetting", "process.homogeneous_wetting", granula::kRoleProcess);
}
