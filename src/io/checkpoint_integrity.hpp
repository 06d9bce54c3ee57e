// SPDX-License-Identifier: MIT
// How a checkpoint proves itself intact before HDF5 parses a byte of it (not a public header).
//
// Format 4, for a file of B bytes whose HDF5 part ends at byte E:
//   [0, 512)   header, text: "bagnold checkpoint\nformat 4\nbytes B\nhdf5_end E\nblock_bytes K\n
//              table_fnv1a64 H\n", zero-padded; it is HDF5's user block, which HDF5 never reads
//   [512, E)   the HDF5 file, cut into blocks of K bytes (the last one shorter)
//   [E, B)     the block table: FNV-1a 64 of each block, little-endian uint64s, in block order;
//              H is FNV-1a 64 of E and K (as little-endian uint64s) followed by the table
// The table has one entry per K bytes, so every rank can read all of it, and each rank hashes
// its own share of the blocks: the writer after the collective write, the reader before it
// opens the file.
// Formats 2 and 3: the header "bagnold checkpoint\nformat V\nbytes B\nfnv1a64 H\n", H over
// bytes [512, B): one hash of the whole body, computed by one rank.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "collective.hpp"

namespace bagnold::io {

inline constexpr std::uint64_t kHeaderBytes = 512;
inline constexpr std::uint64_t kBlockBytes = 1 << 20;

// FNV-1a, 64 bit.
class Checksum {
 public:
  void add(const void* data, std::size_t bytes) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t k = 0; k < bytes; ++k) hash_ = (hash_ ^ p[k]) * 1099511628211ULL;
  }
  void add_word(std::uint64_t v) {
    unsigned char bytes[8];
    for (int k = 0; k < 8; ++k) bytes[k] = static_cast<unsigned char>(v >> (8 * k));
    add(bytes, 8);
  }
  std::uint64_t value() const { return hash_; }

 private:
  std::uint64_t hash_ = 14695981039346656037ULL;
};

// Blocks of `block_bytes` in [kHeaderBytes, hdf5_end).
inline std::uint64_t block_count(std::uint64_t hdf5_end, std::uint64_t block_bytes) {
  return hdf5_end <= kHeaderBytes ? 0 : (hdf5_end - kHeaderBytes + block_bytes - 1) / block_bytes;
}

// The blocks [first, end) that `rank` of `ranks` hashes.
struct BlockShare {
  std::uint64_t first, end;
};
inline BlockShare block_share(std::uint64_t blocks, int rank, int ranks) {
  const auto r = static_cast<std::uint64_t>(rank), p = static_cast<std::uint64_t>(ranks);
  return {blocks * r / p, blocks * (r + 1) / p};
}

// The hashes of blocks [share.first, share.end) of the open file; false on a read error.
bool hash_blocks(int fd, std::uint64_t hdf5_end, std::uint64_t block_bytes, BlockShare share,
                 std::vector<std::uint64_t>& hashes);

std::uint64_t table_hash(std::uint64_t hdf5_end, std::uint64_t block_bytes, const std::vector<std::uint64_t>& table);

// The format 4 header for these values, kHeaderBytes long.
std::string header_text(std::uint64_t bytes, std::uint64_t hdf5_end, std::uint64_t block_bytes,
                        std::uint64_t table_hash);

// Writes the table at hdf5_end and the header at 0 of the open file (rank 0's part of a
// write); false on failure, with errno set.
bool write_table_and_header(int fd, std::uint64_t hdf5_end, std::uint64_t block_bytes,
                            const std::vector<std::uint64_t>& table);

// Collective over `group`: the file's format version once it is found intact. Throws
// BadCheckpoint, the same line on every rank, when the file at `path` is missing, foreign, of a
// format this bagnold does not read, or damaged anywhere; each rank checks its share of a format
// 4 file's blocks, rank 0 alone the body of an older one.
int verify_checkpoint(const std::string& path, const Group& group);

}  // namespace bagnold::io
