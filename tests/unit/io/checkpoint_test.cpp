// SPDX-License-Identifier: MIT
// Checkpoint files: what is written comes back exactly, and any damage (truncation at any length,
// any flipped byte, an edited header, a format-1 file, something that is not a file) is refused
// with BadCheckpoint naming the path, before HDF5 parses the damaged bytes.
#include <gtest/gtest.h>
#include <hdf5.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "bagnold/io/checkpoint_file.hpp"

namespace bagnold {
namespace {

namespace fs = std::filesystem;

io::CheckpointData sample() {
  io::CheckpointData d;
  d.attributes["scene"] = "[contact]\nk_n = 200000.0\n";
  d.attributes["empty"] = "";
  d.reals["position"] = {0.5, -1.25, 3.0e300, 4.9e-324};
  d.reals["none"] = {};
  d.reals["velocity"] = {1, 2, 3, 4, 5, 6};
  d.columns["velocity"] = 3;
  d.integers["id"] = {0, 7, 18446744073709551615ULL};
  return d;
}

class CheckpointFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("bagnold_checkpoint_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
    good_ = (dir_ / "good.h5").string();
    io::write_checkpoint(good_, sample(), MPI_COMM_SELF);
    std::ifstream in(good_, std::ios::binary);
    bytes_.assign(std::istreambuf_iterator<char>(in), {});
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string write_bytes(const std::string& name, const std::string& bytes) const {
    const std::string path = (dir_ / name).string();
    std::ofstream(path, std::ios::binary) << bytes;
    return path;
  }

  // The message of the refusal, or "" if the file was accepted.
  static std::string refusal(const std::string& path) {
    try {
      io::read_checkpoint(path);
    } catch (const io::BadCheckpoint& e) {
      return e.what();
    }
    return "";
  }

  fs::path dir_;
  std::string good_;
  std::string bytes_;
};

TEST_F(CheckpointFile, RoundTripIsExact) {
  const io::CheckpointData back = io::read_checkpoint(good_);
  const io::CheckpointData want = sample();
  EXPECT_EQ(back.attributes, want.attributes);
  EXPECT_EQ(back.reals, want.reals);
  EXPECT_EQ(back.integers, want.integers);
}

TEST_F(CheckpointFile, VectorsAreStoredAsRowsOfThree) {
  const hid_t file = H5Fopen(good_.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(file, 0);
  auto dims_of = [&](const char* path) {
    const hid_t set = H5Dopen2(file, path, H5P_DEFAULT);
    const hid_t space = H5Dget_space(set);
    hsize_t dims[2] = {0, 0};
    const int rank = H5Sget_simple_extent_dims(space, dims, nullptr);
    H5Sclose(space);
    H5Dclose(set);
    return std::vector<hsize_t>(dims, dims + rank);
  };
  EXPECT_EQ(dims_of("reals/velocity"), (std::vector<hsize_t>{2, 3}));
  EXPECT_EQ(dims_of("reals/position"), (std::vector<hsize_t>{4}));  // not named in columns: flat
  H5Fclose(file);
}

// Format 2 wrote every array flat: the shipped start state of the default chute is one, and reads.
TEST(CheckpointFormat2, TheShippedDefaultStateStillReads) {
  const std::string path = BAGNOLD_INPUT_DIR "/default_steady.h5";
  std::ifstream in(path, std::ios::binary);
  std::string head(32, '\0');
  in.read(head.data(), 32);
  ASSERT_EQ(head.rfind("bagnold checkpoint\nformat 2\n", 0), 0u) << "the shipped state is not format 2 any more";
  const io::CheckpointData d = io::read_checkpoint(path);
  const std::size_t n = d.integers.at("id").size();
  EXPECT_GT(n, 2000u);
  EXPECT_EQ(d.reals.at("position").size(), 3 * n);
  EXPECT_EQ(d.reals.at("velocity").size(), 3 * n);
}

// Format 3 (one checksum over the whole body, written by rank 0 alone) still reads.
TEST(CheckpointFormat3, AChuteCheckpointOfFormat3StillReads) {
  const std::string path = BAGNOLD_TESTS_DIR "/data/checkpoint_format3.h5";
  const io::CheckpointReader file(path, MPI_COMM_SELF);
  EXPECT_EQ(file.format(), 3);
  const std::uint64_t n = file.integer_count("id").value();
  EXPECT_EQ(file.real_count("position"), 3 * n);
  const std::vector<double> all = file.reals("position");
  EXPECT_EQ(file.reals("position", 3, 3), std::vector<double>(all.begin() + 3, all.begin() + 6));
}

TEST_F(CheckpointFile, SlabsOfRowsReadAlone) {
  const io::CheckpointReader file(good_, MPI_COMM_SELF);
  EXPECT_EQ(file.reals("velocity", 3, 3), (std::vector<double>{4, 5, 6}));
  EXPECT_EQ(file.integers("id", 1, 2), (std::vector<std::uint64_t>{7, 18446744073709551615ULL}));
  EXPECT_THROW(file.reals("velocity", 1, 3), io::BadCheckpoint);  // not a whole row
  EXPECT_THROW(file.integers("id", 2, 2), io::BadCheckpoint);     // past the end
  EXPECT_FALSE(file.real_count("missing"));
}

// Damage in one 1 MiB block is named by its block, from the block table, before HDF5 opens the
// file (HDF5 knows nothing of blocks).
TEST_F(CheckpointFile, ADamagedBlockIsNamedBeforeHdf5ParsesIt) {
  io::CheckpointData d;
  d.reals["big"] = std::vector<double>(400000, 2.0);  // 3.2 MB: 4 blocks
  const std::string path = (dir_ / "blocks.h5").string();
  io::write_checkpoint(path, d, MPI_COMM_SELF);
  std::ifstream in(path, std::ios::binary);
  std::string bytes{std::istreambuf_iterator<char>(in), {}};
  bytes[512 + 2 * (1 << 20) + 7] ^= 0x04;
  EXPECT_NE(refusal(write_bytes("blocks.h5", bytes)).find(": checksum mismatch in block 2 of 4 (bytes from "),
            std::string::npos);
}

TEST_F(CheckpointFile, StartsWithTheHeaderAndIsAnHdf5FileBehindIt) {
  ASSERT_GT(bytes_.size(), 512u);
  EXPECT_EQ(bytes_.rfind("bagnold checkpoint\nformat 4\nbytes " + std::to_string(bytes_.size()) + "\nhdf5_end ", 0), 0u);
  EXPECT_GT(H5Fis_hdf5(good_.c_str()), 0);  // h5py and h5dump still open it
}

TEST_F(CheckpointFile, EveryTruncationIsRefused) {
  for (std::size_t length = 0; length < bytes_.size(); ++length) {
    const std::string path = write_bytes("cut.h5", bytes_.substr(0, length));
    const std::string message = refusal(path);
    EXPECT_TRUE(message.starts_with(path + ": ")) << "length " << length << ": '" << message << "'";
  }
}

TEST_F(CheckpointFile, EveryFlippedByteIsRefused) {
  // Every byte of the header and a spread of bytes through the HDF5 body.
  for (std::size_t at = 0; at < bytes_.size(); at += at < 512 ? 1 : 61) {
    std::string damaged = bytes_;
    damaged[at] = static_cast<char>(damaged[at] ^ 0x10);
    const std::string path = write_bytes("flip.h5", damaged);
    EXPECT_FALSE(refusal(path).empty()) << "byte " << at << " flipped was accepted";
  }
}

TEST_F(CheckpointFile, ABodyFlipIsNamedAsAChecksumMismatch) {
  std::string damaged = bytes_;
  damaged[bytes_.size() / 2] ^= 0x01;
  EXPECT_NE(refusal(write_bytes("flip.h5", damaged)).find("checksum mismatch"), std::string::npos);
}

TEST_F(CheckpointFile, AnotherFormatVersionIsNamed) {
  std::string other = bytes_;
  other.replace(other.find("format 4"), 8, "format 7");
  EXPECT_NE(refusal(write_bytes("v7.h5", other)).find("format version 7, this bagnold reads versions 2 to 4"),
            std::string::npos);
  // A format-1 file was a bare HDF5 file, without the header.
  EXPECT_NE(refusal(write_bytes("v1.h5", bytes_.substr(512))).find("format version 1"), std::string::npos);
}

TEST_F(CheckpointFile, WhatIsNotACheckpointIsNamed) {
  EXPECT_NE(refusal((dir_ / "missing.h5").string()).find("no such checkpoint"), std::string::npos);
  EXPECT_NE(refusal(dir_.string()).find("not a file"), std::string::npos);
  EXPECT_NE(refusal(write_bytes("scene.toml", "[contact]\nk_n = 2e5\n")).find("not a bagnold checkpoint"),
            std::string::npos);
}

}  // namespace
}  // namespace bagnold
