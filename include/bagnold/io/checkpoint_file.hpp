// SPDX-License-Identifier: MIT
// The checkpoint file: named arrays (flat, or rows of vectors) and string attributes in HDF5, behind a header
// with the format version and a checksum over the whole file. Written atomically (temporary file,
// flush, rename: the previous checkpoint stays in place until the new one is complete); verified on
// read. Knows no physics: dem::State <-> CheckpointData lives with the caller.
#pragma once

#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace bagnold::io {

// 2: a 512-byte header (format, size, checksum of the whole file) in the HDF5 user block.
// 3: per-particle vectors as (N, 3) datasets. Both are read (arrays come back flat either way).
inline constexpr std::int64_t kCheckpointFormat = 3;
inline constexpr std::int64_t kOldestCheckpointFormat = 2;

struct CheckpointData {
  std::map<std::string, std::string> attributes;
  std::map<std::string, std::vector<double>> reals;
  std::map<std::string, std::vector<std::uint64_t>> integers;
  // Arrays written as rows of this many values, (size / columns, columns): 3 for vectors. An array
  // not named here is one-dimensional. Not filled by the reader.
  std::map<std::string, std::size_t> columns;
};

// A checkpoint that cannot be used: missing, truncated, damaged, another format version.
class BadCheckpoint : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Throws std::runtime_error naming the path and the cause when the file cannot be written; the
// previous file at `path`, if any, is then left untouched.
void write_checkpoint(const std::string& path, const CheckpointData& data);

// Throws BadCheckpoint with one line naming the path and what is wrong.
CheckpointData read_checkpoint(const std::string& path);

// The same checks, but only the attributes are read (no arrays): what a run needs to know about
// a checkpoint it is not going to continue from.
CheckpointData read_checkpoint_attributes(const std::string& path);

// Rewrites the header of a file from its body, so that read_checkpoint accepts it as far as size
// and checksum go. For the fuzzer, which must get its mutations past the checksum; false on failure.
bool seal_checkpoint(const std::string& path);

}  // namespace bagnold::io
