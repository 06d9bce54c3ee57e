// SPDX-License-Identifier: MIT
// The one door to MPI: physics modules talk to other ranks only through this class, and only
// src/parallel/communicator.cpp includes <mpi.h>.
//
// Verbs (the halo plan, halo.hpp, says where; the ownership map, ownership.hpp, says who)
//   migrate             at rebuilds: each owned particle moves to the owner of its column, with
//                       every owned field (the half kicks of the step in progress included) and
//                       its contact-book entries (the history of the pairs it is first of).
//   build_ghosts        at rebuilds, after migrate: the plan, and the ghosts' id, frozen flag,
//                       position, velocity, spin and half kicks.
//   update_ghosts       every step: position (+ shift) and velocity, and for a tangential law
//                       spin and half kicks, along the plan.
//   reverse_accumulate  every step: each ghost's force (and torque) added to its source, along
//                       the plan backwards.
//   reverse_send        sampling steps only: records attached to copies go to the copies' owners.
// plus reductions, gathers to rank 0, and a count of the bytes sent to other ranks.
//
// A particle is sent as a ghost to every rank owning a column that overlaps the square of
// half-width `width` around it in x-y (z is never cut; its periodic images go with it). Every
// pair closer than `width` then has both particles on the owner of each: the pair's first (lower
// id) sees its second wherever the two live, which keeps one history per pair.
//
// serial() never calls MPI: the unit tests and the pour use it without MPI_Init. On one rank the
// exchange degenerates to the periodic images, by the same code.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "bagnold/core/box.hpp"
#include "bagnold/core/particles.hpp"
#include "bagnold/neighbor/verlet_list.hpp"
#include "bagnold/parallel/halo.hpp"
#include "bagnold/parallel/ownership.hpp"

namespace bagnold::parallel {

// Bytes sent to other ranks, by verb, since the communicator was made.
struct Traffic {
  std::uint64_t migrate = 0, build_ghosts = 0, update_ghosts = 0, reverse = 0, records = 0;
  std::uint64_t per_step() const { return update_ghosts + reverse; }
};

class Communicator {
 public:
  static Communicator serial();
  static Communicator world();  // MPI_COMM_WORLD; MPI must be initialised

  int rank() const { return rank_; }
  int size() const { return size_; }

  // Positions of arrivals are wrapped into the box; those that stay keep theirs and their order.
  void migrate(Particles& p, neighbor::ContactBook& book, const OwnershipMap& map, const Box& box);
  // Drops the old ghosts; wraps the owned particles into the box first unless told not to.
  void build_ghosts(Particles& p, const Box& box, double width, const OwnershipMap& map, Halo& halo,
                    Wrap wrap = Wrap::yes);
  void update_ghosts(Particles& p, const Halo& halo, Fields fields);
  void reverse_accumulate(Particles& p, const Halo& halo, Fields fields);
  // Record k (payload[k * width, (k + 1) * width)) belongs to the copy in ghost slot ghosts[k];
  // on return, `arrived` holds the owned index of each record sent here and `arrived_payload`
  // its values, by sender rank and then in the sender's order. Collective.
  void reverse_send(const Halo& halo, const std::vector<std::uint32_t>& ghosts, const std::vector<double>& payload,
                    std::size_t width, std::vector<std::uint32_t>& arrived, std::vector<double>& arrived_payload);

  double sum(double x) const;
  std::uint64_t sum(std::uint64_t x) const;
  // The sum of x over the ranks before this one (0 on rank 0).
  std::uint64_t exclusive_sum(std::uint64_t x) const;
  void sum(std::vector<double>& v) const;  // element-wise, in place
  double max(double x) const;
  double min(double x) const;
  std::uint64_t max(std::uint64_t x) const;
  bool any(bool flag) const;
  bool all(bool flag) const { return !any(!flag); }
  // Rank 0 gets every rank's values appended in rank order; the other ranks get nothing.
  std::vector<double> gather(const std::vector<double>& v) const;
  std::vector<std::uint64_t> gather(const std::vector<std::uint64_t>& v) const;
  // v as rank `root` holds it, on every rank (the size must agree).
  void broadcast(std::vector<int>& v, int root) const;
  // The message of the lowest rank whose `local` is not empty, on every rank ("" if none):
  // turns an error seen on some ranks into the same error on all.
  std::string first_message(const std::string& local) const;

  const Traffic& traffic() const { return *traffic_; }

 private:
  // Point-to-point messages of known size (the transport of the per-step verbs).
  struct Outgoing {
    int rank;
    const void* data;
    std::size_t bytes;
  };
  struct Incoming {
    int rank;
    void* data;
    std::size_t bytes;
  };

  Communicator() = default;
  void exchange(const std::vector<Outgoing>& out, const std::vector<Incoming>& in) const;
  // out[r]: bytes for rank r (out[rank()] is ignored); returns what each rank sent here.
  std::vector<std::vector<std::byte>> all_to_all(const std::vector<std::vector<std::byte>>& out) const;

  int rank_ = 0, size_ = 1;
  bool mpi_ = false;
  int handle_ = 0;  // MPI_Fint of the communicator (an int in every MPI), so <mpi.h> stays out
  std::shared_ptr<Traffic> traffic_ = std::make_shared<Traffic>();
  // Scratch buffers of the per-step verbs, kept to avoid reallocating every step.
  std::shared_ptr<std::vector<std::vector<double>>> send_buffers_ = std::make_shared<std::vector<std::vector<double>>>();
  std::shared_ptr<std::vector<std::vector<double>>> receive_buffers_ = std::make_shared<std::vector<std::vector<double>>>();
};

}  // namespace bagnold::parallel
