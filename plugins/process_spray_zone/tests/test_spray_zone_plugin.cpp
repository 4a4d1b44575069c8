// SPDX-License-Identifier: MIT
// process.spray_zone as a library: descriptor, schema conventions, README.
#if defined(__GNUC__) && !defined(__clang__) && __GNUC__ == 12
#pragma GCC diagnostic ignored "-Wrestrict"
#endif
#include <gtest/gtest.h>

#include "contact_common/testing/descriptor_checks.hpp"

TEST(SprayZone, DescriptorSchemaAndReadme) {
  granula::contact::testing::expect_descriptor_schema_and_readme("process_spray_zone", "process.spray_zone", granula::kRoleProcess);
}
