// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
#define BOOST_TEST_MODULE read_face_labels
#include <boost/test/unit_test.hpp>

#include "metric_strips.h"

#include <msseg/io/read_face_labels.h>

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

namespace {

std::filesystem::path temporary_file(const std::string &name, const std::string &contents) {
  const auto path =
      std::filesystem::temp_directory_path() / ("msseg_test_read_face_labels_" + name);
  std::ofstream(path, std::ios::binary) << contents;
  return path;
}

/// the message of the `Input_error` that reading `contents` as a .seg of `faces` faces throws.
std::string seg_error(const std::string &name, const std::string &contents, std::size_t faces) {
  const auto path = temporary_file(name, contents);
  std::string message;
  try {
    msseg::io::read_face_labels(path.string(), faces);
  } catch (const msseg::io::Input_error &e) {
    message = e.what();
  }
  std::filesystem::remove(path);
  BOOST_TEST_INFO("reading " << name);
  BOOST_TEST(!message.empty());
  BOOST_TEST(message.find(path.string()) != std::string::npos, message);
  BOOST_TEST(message.find('\n') == std::string::npos, message);
  return message;
}

} // namespace

BOOST_AUTO_TEST_CASE(read_face_labels_reads_psb_files) {
  std::istringstream in("0\n1\r\n  3 \n2\n\n\n");
  const std::vector<std::size_t> labels = msseg::io::read_face_labels(in, 4, "in.seg");
  BOOST_TEST(labels == (std::vector<std::size_t>{0, 1, 3, 2}), boost::test_tools::per_element());
}

BOOST_AUTO_TEST_CASE(write_face_labels_round_trip) {
  Mesh mesh = six_faces();
  auto s = labels(mesh, issue_reference, "f:s");
  const auto path = temporary_file("round_trip.seg", "");
  msseg::io::write_face_labels(path.string(), mesh, s);
  auto read = mesh.add_property_map<face_descriptor, int>("f:read", -1).first;
  msseg::io::read_face_labels(path.string(), mesh, read);
  std::filesystem::remove(path);
  for (face_descriptor f : faces(mesh))
    BOOST_TEST(read[f] == s[f]);
}

BOOST_AUTO_TEST_CASE(read_face_labels_malformed_files) {
  BOOST_TEST(seg_error("word.seg", "0\n1\nabc\n", 3).find("line 3") != std::string::npos);
  BOOST_TEST(seg_error("float.seg", "0\n1.5\n2\n", 3).find("line 2") != std::string::npos);
  BOOST_TEST(seg_error("two.seg", "0 1\n1\n2\n", 3).find("line 1") != std::string::npos);
  const std::string negative = seg_error("negative.seg", "0\n-1\n2\n", 3);
  BOOST_TEST(negative.find("line 2") != std::string::npos);
  BOOST_TEST(negative.find("negative") != std::string::npos);
  BOOST_TEST(seg_error("blank.seg", "0\n\n2\n", 3).find("line 2") != std::string::npos);
  const std::string few = seg_error("few.seg", "0\n1\n", 3);
  BOOST_TEST(few.find("line 3") != std::string::npos);
  BOOST_TEST(few.find("3 faces") != std::string::npos);
  const std::string many = seg_error("many.seg", "0\n1\n2\n3\n", 3);
  BOOST_TEST(many.find("line 4") != std::string::npos);
  BOOST_TEST(many.find("3 faces") != std::string::npos);
  BOOST_CHECK_THROW(msseg::io::read_face_labels("/nonexistent/msseg.seg", 3),
                    msseg::io::Input_error);
}
