// SPDX-License-Identifier: MIT
// profiles.h5: named arrays of doubles, string and numeric attributes, written into one HDF5 file. The
// writer knows no physics: the diagnostics module decides what goes in (DESIGN.md, output).
#pragma once

#include <mpi.h>

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace bagnold::io {

struct Dataset {
  std::string name;                // a path: "phi", "collisions/wn_histogram"
  std::vector<std::size_t> shape;  // row major; the product is values.size()
  std::vector<double> values;
  std::string description;         // stored as the dataset's "description" attribute
};

struct ProfileFile {
  std::vector<Dataset> datasets;
  std::vector<std::pair<std::string, std::string>> attributes;  // on the root group
  std::vector<std::pair<std::string, std::vector<double>>> numbers;  // numeric attributes on the root group
};

// Creates (truncates) path. Once MPI is initialised the call is collective over comm: every rank
// passes the same content, the file is opened with the MPI-IO driver and rank 0's data is
// written; without MPI it writes serially. Throws std::runtime_error naming the path on failure.
void write_profiles(const std::string& path, const ProfileFile& file, MPI_Comm comm = MPI_COMM_WORLD);

}  // namespace bagnold::io
