// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// main() for the test_shared_*.cpp modules: they read MSSEG_SHARED_DATA_DIR, which exists
// on the team's machines and in CI only. Without it the module prints why and exits with 77,
// which CTest reports as skipped (SKIP_RETURN_CODE). Use:
//
//   #define BOOST_TEST_MODULE my_module
//   #include "shared_data_main.h"
#ifndef MSSEG_TEST_SHARED_DATA_MAIN_H
#define MSSEG_TEST_SHARED_DATA_MAIN_H

#ifndef MSSEG_SHARED_DATA_DIR
#error "MSSEG_SHARED_DATA_DIR must be defined (test/CMakeLists.txt does it)"
#endif

#define BOOST_TEST_NO_MAIN
#define BOOST_TEST_ALTERNATIVE_INIT_API
#include <boost/test/unit_test.hpp>

#include <filesystem>
#include <iostream>
#include <string>

namespace msseg_test {

/// the shared data folder, with a trailing '/'.
inline std::string shared_data_dir() {
  return std::string(MSSEG_SHARED_DATA_DIR) + "/";
}

} // namespace msseg_test

int main(int argc, char *argv[]) {
  std::error_code ec;
  if (!std::filesystem::is_directory(MSSEG_SHARED_DATA_DIR, ec)) {
    std::cout << "skipped: the shared data folder '" << MSSEG_SHARED_DATA_DIR
              << "' does not exist (set MSSEG_SHARED_DATA_DIR)\n";
    return 77;
  }
  return boost::unit_test::unit_test_main(&init_unit_test, argc, argv);
}

#endif // MSSEG_TEST_SHARED_DATA_MAIN_H
