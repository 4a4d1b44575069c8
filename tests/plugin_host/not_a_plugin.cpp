// SPDX-License-Identifier: MIT
// An ordinary shared library: no granula section, so the registry skips it.
extern "C" int not_a_plugin_answer() { return 42; }
