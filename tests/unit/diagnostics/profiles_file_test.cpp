// SPDX-License-Identifier: MIT
// profiles.h5 round trip: the datasets and attributes written are read back unchanged, first
// without MPI (serial driver), then with MPI initialised (MPI-IO driver, one rank).
#include <gtest/gtest.h>
#include <hdf5.h>
#include <mpi.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "bagnold/diagnostics/profile_file.hpp"
#include "feed.hpp"
#include "../support/test_scene.hpp"

namespace bagnold::diagnostics {
namespace {

Reduced small_reduced() {
  config::Scene scene = test::linear_scene(2e5, 0.8);
  dem::State s = test::state_with({{1.0, 0.7, 1.0}, {1.9, 0.8, 1.0}, {3.0, 2.2, 1.0}});
  s.particles.velocity[0] = {0.5, 0.0, 0.0};
  ChuteStatistics stats(scene, BinSpec{0.0, 1.0, 5, 20.0, 10.0});
  stats.begin_sample(s);
  test::report(stats, s, 0, 1, 2.0, {}, true, -0.3);
  stats.end_sample(s);
  stats.merge_sample([](std::vector<double>&) {});  // one rank
  return stats.reduce([](std::vector<double>&) {});
}

std::vector<double> read_doubles(hid_t file, const char* name) {
  const hid_t set = H5Dopen2(file, name, H5P_DEFAULT);
  const hid_t space = H5Dget_space(set);
  std::vector<double> out(static_cast<std::size_t>(H5Sget_simple_extent_npoints(space)));
  H5Dread(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data());
  H5Sclose(space);
  H5Dclose(set);
  return out;
}

std::string read_attribute(hid_t file, const char* name) {
  const hid_t attr = H5Aopen(file, name, H5P_DEFAULT);
  const hid_t type = H5Aget_type(attr);
  std::string out(H5Tget_size(type), '\0');
  H5Aread(attr, type, out.data());
  H5Tclose(type);
  H5Aclose(attr);
  return out.c_str();
}

void round_trip(const std::string& path) {
  const Reduced r = small_reduced();
  const io::ProfileFile content = profile_file(r, "[scene]\nkind = \"chute\"\n");
  io::write_profiles(path, content);
  const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(file, 0);
  EXPECT_EQ(read_attribute(file, "units"), "d = m = g = 1");
  EXPECT_EQ(read_attribute(file, "scene"), "[scene]\nkind = \"chute\"\n");
  // Numeric attributes are numbers (HDF5 doubles), at full precision.
  for (const auto& [name, values] : content.numbers) {
    const hid_t attr = H5Aopen(file, name.c_str(), H5P_DEFAULT);
    ASSERT_GE(attr, 0) << name;
    const hid_t type = H5Aget_type(attr);
    EXPECT_EQ(H5Tget_class(type), H5T_FLOAT) << name;
    std::vector<double> back(values.size());
    H5Aread(attr, H5T_NATIVE_DOUBLE, back.data());
    EXPECT_EQ(back, values) << name;
    H5Tclose(type);
    H5Aclose(attr);
  }
  EXPECT_EQ(content.numbers.size(), 5u);  // y_origin, bin_width, bulk, samples, blocks
  for (const io::Dataset& d : content.datasets) {
    const std::vector<double> back = read_doubles(file, d.name.c_str());
    ASSERT_EQ(back.size(), d.values.size()) << d.name;
    for (std::size_t k = 0; k < back.size(); ++k)
      if (std::isfinite(d.values[k])) EXPECT_EQ(back[k], d.values[k]) << d.name << "[" << k << "]";
      else EXPECT_TRUE(std::isnan(back[k])) << d.name << "[" << k << "]";
  }
  const std::vector<double> sigma = read_doubles(file, "sigma");
  EXPECT_EQ(sigma.size(), 5u * 9u);
  // One collision, of w_n = 0.3, in the raw histogram of bin 1 (contact point at y = 0.75).
  const std::vector<double> raw = read_doubles(file, "collisions/raw_counts");
  EXPECT_EQ(raw[0 * (kRawBins + 1) + static_cast<std::size_t>(0.3 / kRawWidth)], 1.0);
  H5Fclose(file);
  std::filesystem::remove(path);
}

TEST(ProfilesFile, SerialRoundTrip) {
  int initialised = 0;
  MPI_Initialized(&initialised);
  if (initialised) GTEST_SKIP() << "MPI already initialised in this process";
  round_trip(testing::TempDir() + "profiles_serial.h5");
}

TEST(ProfilesFile, MpiIoRoundTrip) {
  int initialised = 0;
  MPI_Initialized(&initialised);
  if (!initialised) {
    MPI_Init(nullptr, nullptr);
    std::atexit([] { MPI_Finalize(); });
  }
  round_trip(testing::TempDir() + "profiles_mpio.h5");
}

}  // namespace
}  // namespace bagnold::diagnostics
