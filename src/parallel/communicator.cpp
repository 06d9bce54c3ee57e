// SPDX-License-Identifier: MIT
// Construction, reductions, gathers and the two transports (point-to-point of known sizes, and
// all-to-all of byte buffers). The only file of bagnold's libraries that includes <mpi.h>; a
// serial() communicator returns before any MPI call.
#include "bagnold/parallel/communicator.hpp"

#include <mpi.h>

#include <algorithm>
#include <climits>
#include <stdexcept>

namespace bagnold::parallel {

namespace {

MPI_Comm comm_of(int handle) { return MPI_Comm_f2c(handle); }

int as_int(std::size_t n) {
  if (n > static_cast<std::size_t>(INT_MAX)) throw std::runtime_error("parallel: message over 2 GiB");
  return static_cast<int>(n);
}

}  // namespace

Communicator Communicator::serial() { return Communicator(); }

Communicator Communicator::world() {
  Communicator c;
  c.mpi_ = true;
  c.handle_ = static_cast<int>(MPI_Comm_c2f(MPI_COMM_WORLD));
  MPI_Comm_rank(MPI_COMM_WORLD, &c.rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &c.size_);
  return c;
}

void Communicator::exchange(const std::vector<Outgoing>& out, const std::vector<Incoming>& in) const {
  if (out.empty() && in.empty()) return;
  std::vector<MPI_Request> requests(out.size() + in.size());
  std::size_t k = 0;
  const MPI_Comm comm = comm_of(handle_);
  for (const Incoming& m : in) MPI_Irecv(m.data, as_int(m.bytes), MPI_BYTE, m.rank, 0, comm, &requests[k++]);
  for (const Outgoing& m : out)
    MPI_Isend(const_cast<void*>(m.data), as_int(m.bytes), MPI_BYTE, m.rank, 0, comm, &requests[k++]);
  MPI_Waitall(static_cast<int>(requests.size()), requests.data(), MPI_STATUSES_IGNORE);
}

std::vector<std::vector<std::byte>> Communicator::all_to_all(const std::vector<std::vector<std::byte>>& out) const {
  std::vector<std::vector<std::byte>> in(size_);
  if (!mpi_ || size_ == 1) return in;
  const MPI_Comm comm = comm_of(handle_);
  std::vector<int> send_counts(size_), receive_counts(size_), send_offsets(size_ + 1, 0), receive_offsets(size_ + 1, 0);
  for (int r = 0; r < size_; ++r) send_counts[r] = r == rank_ ? 0 : as_int(out[r].size());
  MPI_Alltoall(send_counts.data(), 1, MPI_INT, receive_counts.data(), 1, MPI_INT, comm);
  std::vector<std::byte> send_all, receive_all;
  for (int r = 0; r < size_; ++r) {
    send_offsets[r + 1] = send_offsets[r] + send_counts[r];
    receive_offsets[r + 1] = receive_offsets[r] + receive_counts[r];
    if (send_counts[r] > 0) send_all.insert(send_all.end(), out[r].begin(), out[r].end());
  }
  receive_all.resize(static_cast<std::size_t>(receive_offsets[size_]));
  MPI_Alltoallv(send_all.data(), send_counts.data(), send_offsets.data(), MPI_BYTE, receive_all.data(),
                receive_counts.data(), receive_offsets.data(), MPI_BYTE, comm);
  for (int r = 0; r < size_; ++r)
    in[r].assign(receive_all.begin() + receive_offsets[r], receive_all.begin() + receive_offsets[r + 1]);
  return in;
}

double Communicator::sum(double x) const {
  if (mpi_) MPI_Allreduce(MPI_IN_PLACE, &x, 1, MPI_DOUBLE, MPI_SUM, comm_of(handle_));
  return x;
}

std::uint64_t Communicator::sum(std::uint64_t x) const {
  if (mpi_) MPI_Allreduce(MPI_IN_PLACE, &x, 1, MPI_UINT64_T, MPI_SUM, comm_of(handle_));
  return x;
}

std::uint64_t Communicator::exclusive_sum(std::uint64_t x) const {
  std::uint64_t before = 0;
  if (mpi_) MPI_Exscan(&x, &before, 1, MPI_UINT64_T, MPI_SUM, comm_of(handle_));
  return rank_ == 0 ? 0 : before;  // MPI_Exscan leaves rank 0's undefined
}

void Communicator::sum(std::vector<double>& v) const {
  if (mpi_ && !v.empty())
    MPI_Allreduce(MPI_IN_PLACE, v.data(), as_int(v.size()), MPI_DOUBLE, MPI_SUM, comm_of(handle_));
}

double Communicator::max(double x) const {
  if (mpi_) MPI_Allreduce(MPI_IN_PLACE, &x, 1, MPI_DOUBLE, MPI_MAX, comm_of(handle_));
  return x;
}

double Communicator::min(double x) const {
  if (mpi_) MPI_Allreduce(MPI_IN_PLACE, &x, 1, MPI_DOUBLE, MPI_MIN, comm_of(handle_));
  return x;
}

std::uint64_t Communicator::max(std::uint64_t x) const {
  if (mpi_) MPI_Allreduce(MPI_IN_PLACE, &x, 1, MPI_UINT64_T, MPI_MAX, comm_of(handle_));
  return x;
}

bool Communicator::any(bool flag) const {
  int v = flag ? 1 : 0;
  if (mpi_) MPI_Allreduce(MPI_IN_PLACE, &v, 1, MPI_INT, MPI_MAX, comm_of(handle_));
  return v != 0;
}

namespace {

template <class T>
std::vector<T> gather_to_root(const std::vector<T>& v, MPI_Datatype type, int rank, int size, MPI_Comm comm) {
  const int n = as_int(v.size());
  std::vector<int> counts(rank == 0 ? size : 0), offsets(rank == 0 ? size + 1 : 0, 0);
  MPI_Gather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, comm);
  std::vector<T> all;
  if (rank == 0) {
    for (int r = 0; r < size; ++r) offsets[r + 1] = offsets[r] + counts[r];
    all.resize(static_cast<std::size_t>(offsets[size]));
  }
  MPI_Gatherv(v.data(), n, type, all.data(), counts.data(), offsets.data(), type, 0, comm);
  return all;
}

}  // namespace

std::vector<double> Communicator::gather(const std::vector<double>& v) const {
  if (!mpi_) return v;
  return gather_to_root(v, MPI_DOUBLE, rank_, size_, comm_of(handle_));
}

std::vector<std::uint64_t> Communicator::gather(const std::vector<std::uint64_t>& v) const {
  if (!mpi_) return v;
  return gather_to_root(v, MPI_UINT64_T, rank_, size_, comm_of(handle_));
}

void Communicator::broadcast(std::vector<int>& v, int root) const {
  if (mpi_ && !v.empty()) MPI_Bcast(v.data(), as_int(v.size()), MPI_INT, root, comm_of(handle_));
}

std::string Communicator::first_message(const std::string& local) const {
  if (!mpi_) return local;
  const MPI_Comm comm = comm_of(handle_);
  int first = local.empty() ? size_ : rank_;
  MPI_Allreduce(MPI_IN_PLACE, &first, 1, MPI_INT, MPI_MIN, comm);
  if (first == size_) return {};
  int length = as_int(local.size());
  MPI_Bcast(&length, 1, MPI_INT, first, comm);
  std::string message = rank_ == first ? local : std::string(static_cast<std::size_t>(length), ' ');
  MPI_Bcast(message.data(), length, MPI_CHAR, first, comm);
  return message;
}

}  // namespace bagnold::parallel
