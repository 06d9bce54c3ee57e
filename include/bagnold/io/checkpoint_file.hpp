// SPDX-License-Identifier: MIT
// The checkpoint file: named arrays (flat, or rows of vectors) and string attributes in HDF5,
// behind a header that lets a reader prove the file intact before HDF5 parses it. Written by all
// ranks at once with parallel HDF5, each rank its own slab of the distributed arrays; no rank
// holds more than its own part. Written atomically (temporary file, fsync, rename: the previous
// checkpoint stays in place until the new one is complete); verified on read, each rank its
// share of the file. Knows no physics: dem::State <-> CheckpointData lives with the caller.
// Layout and integrity: src/io/checkpoint_integrity.hpp; the design: docs/checkpoints.md.
#pragma once

#include <mpi.h>

#include <cstdint>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace bagnold::io {

// 2: a 512-byte header (format, size, checksum of the whole file) in the HDF5 user block.
// 3: per-particle vectors as (N, 3) datasets.
// 4: the same datasets, written collectively; the header holds a checksum of a table of
//    checksums of 1 MiB blocks, the table follows the HDF5 data. All three are read.
inline constexpr std::int64_t kCheckpointFormat = 4;
inline constexpr std::int64_t kOldestCheckpointFormat = 2;

struct CheckpointData {
  std::map<std::string, std::string> attributes;
  std::map<std::string, std::vector<double>> reals;
  std::map<std::string, std::vector<std::uint64_t>> integers;
  // Arrays written as rows of this many values, (size / columns, columns): 3 for vectors. An array
  // not named here is one-dimensional. Not filled by the reader.
  std::map<std::string, std::size_t> columns;
  // Arrays (reals or integers) that are this rank's slab: the file holds the slabs of all ranks
  // one after the other, in rank order. The other arrays and the attributes are rank 0's (the
  // other ranks' are not looked at). Not filled by the reader.
  std::set<std::string> distributed;
};

// Bytes of values and attribute text held: what a rank holds of a checkpoint.
std::uint64_t payload_bytes(const CheckpointData& data);

// A checkpoint that cannot be used: missing, truncated, damaged, another format version.
class BadCheckpoint : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Collective over `comm` (MPI_COMM_SELF for one process alone; any, when MPI is not initialised).
// Throws std::runtime_error, the same line on every rank, naming the path and the cause when the
// file cannot be written ("disk full writing PATH.tmp" for a full disk); the previous file at
// `path`, if any, is then left untouched.
void write_checkpoint(const std::string& path, const CheckpointData& data, MPI_Comm comm);

// An open, verified checkpoint, read in parts: each rank reads what it needs.
class CheckpointReader {
 public:
  static constexpr std::uint64_t kAll = std::numeric_limits<std::uint64_t>::max();

  // Collective over `comm`: each rank verifies its share of the file (blocks of format 4; rank 0
  // the whole body of formats 2 and 3), then every rank opens it alone, read-only. Throws
  // BadCheckpoint, the same line naming the path on every rank, for any damage any rank found.
  CheckpointReader(const std::string& path, MPI_Comm comm);
  ~CheckpointReader();
  CheckpointReader(const CheckpointReader&) = delete;
  CheckpointReader& operator=(const CheckpointReader&) = delete;

  const std::string& path() const { return path_; }
  int format() const { return format_; }
  const std::map<std::string, std::string>& attributes() const { return attributes_; }
  // How many values the array holds; nullopt when the file has no array of that name.
  std::optional<std::uint64_t> real_count(const std::string& name) const;
  std::optional<std::uint64_t> integer_count(const std::string& name) const;
  // Values [first, first + count) of the array, as stored flat (a row of an (N, c) array is c
  // values; first and count are then multiples of c). Throws BadCheckpoint when the array is
  // missing, shorter, or cannot be read.
  std::vector<double> reals(const std::string& name, std::uint64_t first = 0, std::uint64_t count = kAll) const;
  std::vector<std::uint64_t> integers(const std::string& name, std::uint64_t first = 0,
                                      std::uint64_t count = kAll) const;
  // Everything, whole.
  CheckpointData read_all() const;

 private:
  void close();

  std::string path_;
  int format_ = 0;
  std::int64_t file_ = -1, reals_ = -1, integers_ = -1;  // hid_t, so that <hdf5.h> stays out
  std::map<std::string, std::string> attributes_;
};

// One process alone: the whole file (read_checkpoint), or its attributes (what a run needs to know
// about a checkpoint it is not going to continue from). Throw BadCheckpoint with one line naming
// the path and what is wrong.
CheckpointData read_checkpoint(const std::string& path);
CheckpointData read_checkpoint_attributes(const std::string& path);

// Rewrites the header and block table of a file from its body, so that read_checkpoint accepts
// it as far as sizes and checksums go. For the fuzzer, which must get its mutations past the
// checksums; false on failure.
bool seal_checkpoint(const std::string& path);

}  // namespace bagnold::io
