// SPDX-License-Identifier: MIT
// source.droplet_nozzle as a library: descriptor, schema conventions, README.
#if defined(__GNUC__) && !defined(__clang__) && __GNUC__ == 12
#pragma GCC diagnostic ignored "-Wrestrict"
#endif
#include <gtest/gtest.h>

#include "contact_common/testing/descriptor_checks.hpp"

TEST(DropletNozzle, DescriptorSchemaAndReadme) {
  granula::contact::testing::expect_descriptor_schema_and_readme("source_droplet_nozzle", "source.droplet_nozzle", granula::kRoleProcess);
}
