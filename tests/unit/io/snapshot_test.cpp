// SPDX-License-Identifier: MIT
// Snapshots: frames appended in any particle order come back sorted by id, and the XDMF file
// lists every frame with data items that name datasets present in the HDF5 file with the stated
// dimensions (what ParaView will open).
#include <gtest/gtest.h>
#include <hdf5.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "bagnold/io/snapshot_file.hpp"

namespace bagnold {
namespace {

io::SnapshotFrame frame(std::int64_t step, const std::vector<std::uint64_t>& ids) {
  io::SnapshotFrame f;
  f.step = step;
  f.time = 0.5 * step + 1e-9;  // more digits than an ostream's default 6
  f.attributes = {{"units", "d = m = g = 1"}};
  f.numbers = {{"box_x", {20.0 + step}}};
  f.total = ids.size();
  f.id = ids;
  for (std::uint64_t id : ids) {
    f.position.insert(f.position.end(), {1.0 * id, 2.0 * id + step, 3.0 * id});
    f.velocity.insert(f.velocity.end(), {-1.0 * id, 0.0, 1.0});
    f.spin.insert(f.spin.end(), {0.0, 0.0, 0.1 * id});
    f.frozen.push_back(id % 2);
  }
  return f;
}

std::vector<double> read_doubles(hid_t file, const std::string& path) {
  const hid_t set = H5Dopen2(file, path.c_str(), H5P_DEFAULT);
  const hid_t space = H5Dget_space(set);
  std::vector<double> v(static_cast<std::size_t>(H5Sget_simple_extent_npoints(space)));
  H5Dread(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
  H5Sclose(space);
  H5Dclose(set);
  return v;
}

TEST(Snapshots, SortedByIdAndListedInXdmf) {
  const auto dir = std::filesystem::temp_directory_path() / "bagnold_snapshot_test";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string h5 = (dir / "snapshots.h5").string(), xmf = (dir / "snapshots.xmf").string();
  io::append_snapshot(h5, xmf, frame(10, {3, 0, 2, 1}));
  io::append_snapshot(h5, xmf, frame(20, {1, 3, 0, 2}));

  const hid_t file = H5Fopen(h5.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(file, 0);
  const auto position = read_doubles(file, "/snapshots/20/position");
  ASSERT_EQ(position.size(), 12u);
  for (std::size_t row = 0; row < 4; ++row) {
    EXPECT_EQ(position[3 * row], 1.0 * row);                 // row = id
    EXPECT_EQ(position[3 * row + 1], 2.0 * row + 20.0);
  }

  std::ifstream in(xmf);
  std::stringstream text;
  text << in.rdbuf();
  const std::string xml = text.str();
  const std::regex item("<DataItem Dimensions=\"([0-9 ]+)\"[^>]*>snapshots\\.h5:(/[^<]+)</DataItem>");
  std::size_t items = 0;
  for (auto it = std::sregex_iterator(xml.begin(), xml.end(), item); it != std::sregex_iterator(); ++it, ++items) {
    const std::string dims = (*it)[1], path = (*it)[2];
    const hid_t set = H5Dopen2(file, path.c_str(), H5P_DEFAULT);
    ASSERT_GE(set, 0) << path;
    const hid_t space = H5Dget_space(set);
    hsize_t shape[2] = {0, 0};
    const int rank = H5Sget_simple_extent_dims(space, shape, nullptr);
    EXPECT_EQ(dims, rank == 1 ? std::to_string(shape[0]) : std::to_string(shape[0]) + " " + std::to_string(shape[1]))
        << path;
    H5Sclose(space);
    H5Dclose(set);
  }
  EXPECT_EQ(items, 2u * 6u);  // two frames: position, velocity, spin, id, frozen, diameter
  // Each time exactly as the snapshot's (shortest round-trip text), not to 6 digits.
  EXPECT_NE(xml.find("<Time Value=\"10.000000001\"/>"), std::string::npos) << xml;
  EXPECT_NE(xml.find("<Time Value=\"5.000000001\"/>"), std::string::npos);
  // The file says what its numbers mean; a later frame's attributes replace an earlier's.
  double box_x = 0.0;
  const hid_t attr = H5Aopen(file, "box_x", H5P_DEFAULT);
  ASSERT_GE(attr, 0);
  H5Aread(attr, H5T_NATIVE_DOUBLE, &box_x);
  H5Aclose(attr);
  EXPECT_EQ(box_x, 40.0);
  EXPECT_GT(H5Aexists(file, "units"), 0);
  H5Fclose(file);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace bagnold
