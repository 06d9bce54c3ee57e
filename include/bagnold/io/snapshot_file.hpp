// SPDX-License-Identifier: MIT
// Particle snapshots: DIR/snapshots.h5 with one group /snapshots/<step> per saved step (datasets
// id, position, velocity, spin, frozen, diameter; rows sorted by id) and DIR/snapshots.xmf beside
// it, an XDMF temporal collection that ParaView opens as a time series of points (glyph them as
// spheres of the diameter). Every rank writes its own rows collectively with parallel HDF5; the
// row of a particle is its global id, so no rank needs to sort or gather. Knows no physics.
#pragma once

#include <mpi.h>

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace bagnold::io {

struct SnapshotFrame {
  std::int64_t step = 0;
  double time = 0.0;
  std::uint64_t total = 0;           // rows in the frame: the largest id + 1 over all ranks
  std::vector<std::uint64_t> id;     // this rank's particles; each id is its row
  std::vector<double> position;      // 3 per particle
  std::vector<double> velocity;      // 3 per particle
  std::vector<double> spin;          // 3 per particle
  std::vector<std::uint8_t> frozen;  // 1 per particle
  double diameter = 1.0;
  // What the numbers mean (units, frame, box), on the file's root group; rewritten with each frame.
  std::vector<std::pair<std::string, std::string>> attributes;
  std::vector<std::pair<std::string, std::vector<double>>> numbers;
};

// Appends the frame to h5_path (created if missing) and rewrites xmf_path to list every frame in
// the file. Collective over comm. Throws std::runtime_error naming the file on failure.
void append_snapshot(const std::string& h5_path, const std::string& xmf_path, const SnapshotFrame& frame,
                     MPI_Comm comm = MPI_COMM_WORLD);

}  // namespace bagnold::io
