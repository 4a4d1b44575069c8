# SPDX-License-Identifier: MIT
# The SDK proven from outside: install granula, build sdk/template against the
# installed package, and load the result with the installed executable.
add_test(NAME sdk.template_out_of_tree
  COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/template_test.sh"
          "${CMAKE_BINARY_DIR}" "${CMAKE_SOURCE_DIR}/sdk/template" "${CMAKE_CURRENT_BINARY_DIR}/template_work")
set_tests_properties(sdk.template_out_of_tree PROPERTIES TIMEOUT 600 LABELS sdk)
