// SPDX-License-Identifier: MIT
// The few collectives the checkpoint file needs, over an MPI communicator, or over a lone process
// when MPI is not initialised (the unit tests, the fuzzer) (not a public header).
#pragma once

#include <mpi.h>

#include <cstdint>
#include <string>
#include <vector>

namespace bagnold::io {

class Group {
 public:
  explicit Group(MPI_Comm comm) : comm_(comm) {
    int initialised = 0, finalised = 0;
    MPI_Initialized(&initialised);
    if (initialised) MPI_Finalized(&finalised);
    mpi_ = initialised && !finalised;
    if (mpi_) {
      MPI_Comm_rank(comm, &rank_);
      MPI_Comm_size(comm, &size_);
    }
  }
  bool mpi() const { return mpi_; }
  MPI_Comm comm() const { return comm_; }
  int rank() const { return rank_; }
  int size() const { return size_; }

  // The message of the lowest rank whose `local` is not empty, on every rank ("" if none): one
  // failure, seen anywhere, is the same failure everywhere.
  std::string agree(const std::string& local) const {
    if (!mpi_) return local;
    int first = local.empty() ? size_ : rank_;
    MPI_Allreduce(MPI_IN_PLACE, &first, 1, MPI_INT, MPI_MIN, comm_);
    if (first == size_) return {};
    std::string message = local;
    broadcast(message, first);
    return message;
  }
  void broadcast(std::string& text, int root = 0) const {
    if (!mpi_) return;
    auto length = static_cast<std::uint64_t>(text.size());
    MPI_Bcast(&length, 1, MPI_UINT64_T, root, comm_);
    text.resize(length);
    MPI_Bcast(text.data(), static_cast<int>(length), MPI_CHAR, root, comm_);
  }
  void broadcast(std::uint64_t& value, int root = 0) const {
    if (mpi_) MPI_Bcast(&value, 1, MPI_UINT64_T, root, comm_);
  }
  // Element-wise sums over the ranks before this one, and over all ranks.
  std::vector<std::uint64_t> exclusive_sums(const std::vector<std::uint64_t>& v) const {
    std::vector<std::uint64_t> out(v.size(), 0);
    if (mpi_ && !v.empty()) MPI_Exscan(v.data(), out.data(), static_cast<int>(v.size()), MPI_UINT64_T, MPI_SUM, comm_);
    if (rank_ == 0) out.assign(v.size(), 0);  // MPI_Exscan leaves rank 0's undefined
    return out;
  }
  std::vector<std::uint64_t> sums(std::vector<std::uint64_t> v) const {
    if (mpi_ && !v.empty()) MPI_Allreduce(MPI_IN_PLACE, v.data(), static_cast<int>(v.size()), MPI_UINT64_T, MPI_SUM, comm_);
    return v;
  }
  // Rank 0 gets every rank's values in rank order (`counts`: how many each rank gives).
  std::vector<std::uint64_t> gather(const std::vector<std::uint64_t>& v, const std::vector<int>& counts) const {
    if (!mpi_) return v;
    std::vector<int> at(counts.size(), 0);
    for (std::size_t r = 1; r < counts.size(); ++r) at[r] = at[r - 1] + counts[r - 1];
    std::vector<std::uint64_t> all(rank_ == 0 ? static_cast<std::size_t>(at.back() + counts.back()) : 0);
    MPI_Gatherv(v.data(), static_cast<int>(v.size()), MPI_UINT64_T, all.data(), counts.data(), at.data(),
                MPI_UINT64_T, 0, comm_);
    return all;
  }

 private:
  MPI_Comm comm_;
  bool mpi_ = false;
  int rank_ = 0, size_ = 1;
};

}  // namespace bagnold::io
