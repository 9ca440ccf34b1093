// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
#define BOOST_TEST_MODULE mean_radius
#include <boost/test/unit_test.hpp>

#include "metric_strips.h"

#include <msseg/metrics/mean_radius.h>

#include <boost/property_map/property_map.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

using namespace metric_strips;

BOOST_AUTO_TEST_CASE(mean_radius_six_faces) {
  check_close(msseg::mean_radius(six_faces()), six_faces_radius);
}
