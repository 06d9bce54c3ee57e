// SPDX-License-Identifier: MIT
// The ghost verbs: build the plan from the ownership map, then move data along it every step.
#include <algorithm>
#include <utility>

#include "bagnold/parallel/communicator.hpp"
#include "bytes.hpp"

namespace bagnold::parallel {

namespace {

double* put(double* out, const Vec3& v) {
  out[0] = v.x;
  out[1] = v.y;
  out[2] = v.z;
  return out + 3;
}

const double* get(const double* in, Vec3& v) {
  v = {in[0], in[1], in[2]};
  return in + 3;
}

// Ranks (and periodic x-shift, in units of lx) that own a column within `width` of r in x-y.
// The x-interval is split where it leaves the box, by the same tests as the box faces'.
void destinations(const OwnershipMap& map, const Box& box, const Vec3& r, double width,
                  std::vector<std::pair<int, int>>& out) {
  out.clear();
  const int row_lo = map.row_of(r.y - width), row_hi = map.row_of(r.y + width);
  auto add = [&](double a, double b, int shift) {
    for (int c = map.column_of(a); c <= map.column_of(b); ++c)
      for (int row = row_lo; row <= row_hi; ++row) out.emplace_back(map.rank_at(c, row), shift);
  };
  add(std::max(0.0, r.x - width), std::min(box.lx, r.x + width), 0);
  if (r.x < width) add(r.x - width + box.lx, box.lx, 1);
  else if (r.x >= box.lx - width) add(0.0, r.x + width - box.lx, -1);
  // By rank, the unshifted copy first: on one rank this gives the images in the order z, x, xz.
  std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) {
    return a.first != b.first ? a.first < b.first : (a.second != 0) < (b.second != 0);
  });
  out.erase(std::unique(out.begin(), out.end()), out.end());
}

// Appends a copy of another rank's particle, read from a build message.
void append_copy(Particles& p, ByteReader& in) {
  p.id.push_back(in.get<std::uint64_t>());
  p.frozen.push_back(in.get<std::uint8_t>());
  for (auto* field : {&p.position, &p.velocity, &p.spin, &p.kick, &p.spin_kick}) field->push_back(in.get<Vec3>());
  p.force.push_back({});
  p.torque.push_back({});
  p.ghost_source.push_back(-1);
}

}  // namespace

void Communicator::build_ghosts(Particles& p, const Box& box, double width, const OwnershipMap& map, Halo& halo,
                                Wrap wrap) {
  p.clear_ghosts();
  if (wrap == Wrap::yes)
    for (std::size_t i = 0; i < p.n_owned; ++i) box.wrap(p.position[i]);
  std::vector<Halo::Send> by_rank(size_);
  for (int r = 0; r < size_; ++r) by_rank[r].rank = r;
  std::vector<std::pair<int, int>> dest;
  for (std::size_t i = 0; i < p.n_owned; ++i) {
    const Vec3 r = p.position[i];
    destinations(map, box, r, width, dest);
    const int sz = r.z < width ? 1 : (r.z >= box.lz - width ? -1 : 0);
    for (const auto& [to, kx] : dest) {
      for (int az = 0; az <= (sz != 0); ++az) {
        if (to == rank_ && kx == 0 && az == 0) continue;  // the particle itself
        by_rank[to].source.push_back(static_cast<std::uint32_t>(i));
        by_rank[to].shift.push_back({kx * box.lx, 0.0, az * sz * box.lz});
      }
    }
  }

  halo = {};
  halo.sends.push_back(std::move(by_rank[rank_]));  // the images, placed after the copies
  halo.receives.push_back({rank_, 0, 0});

  std::vector<std::vector<std::byte>> out(size_);
  for (int r = 0; r < size_; ++r) {
    if (r == rank_ || by_rank[r].source.empty()) continue;
    ByteWriter w(out[r]);
    for (std::size_t k = 0; k < by_rank[r].source.size(); ++k) {
      const std::uint32_t s = by_rank[r].source[k];
      w.put(p.id[s]);
      w.put(p.frozen[s]);
      w.put(p.position[s] + by_rank[r].shift[k]);
      for (const auto* field : {&p.velocity, &p.spin, &p.kick, &p.spin_kick}) w.put((*field)[s]);
    }
    traffic_->build_ghosts += out[r].size();
    halo.sends.push_back(std::move(by_rank[r]));
  }
  const auto in = all_to_all(out);
  for (int r = 0; r < size_; ++r) {
    if (in[r].empty()) continue;
    const auto first = static_cast<std::uint32_t>(p.size());
    ByteReader reader(in[r]);
    while (!reader.done()) append_copy(p, reader);
    halo.receives.push_back({r, first, static_cast<std::uint32_t>(p.size()) - first});
  }
  // The images last, so that dropping them (drop_images) leaves every copy in its slot.
  const Halo::Send& images = halo.sends[0];
  halo.receives[0] = {rank_, static_cast<std::uint32_t>(p.size()), static_cast<std::uint32_t>(images.source.size())};
  for (std::size_t k = 0; k < images.source.size(); ++k) p.add_ghost(images.source[k], images.shift[k]);
}

void Communicator::update_ghosts(Particles& p, const Halo& halo, Fields fields) {
  const bool tangential = fields == Fields::tangential;
  const std::size_t width = tangential ? 15 : 6;  // position, velocity [, spin, kick, spin kick]
  const std::size_t slots = std::max(halo.sends.size(), halo.receives.size());
  send_buffers_->resize(slots);
  receive_buffers_->resize(slots);
  std::vector<Outgoing> out;
  std::vector<Incoming> in;
  for (std::size_t m = 1; m < halo.sends.size(); ++m) {
    const Halo::Send& s = halo.sends[m];
    std::vector<double>& b = (*send_buffers_)[m];
    b.resize(width * s.source.size());
    double* o = b.data();
    for (std::size_t k = 0; k < s.source.size(); ++k) {
      const std::uint32_t i = s.source[k];
      o = put(o, p.position[i] + s.shift[k]);
      o = put(o, p.velocity[i]);
      if (!tangential) continue;
      o = put(o, p.spin[i]);
      o = put(o, p.kick[i]);
      o = put(o, p.spin_kick[i]);
    }
    out.push_back({s.rank, b.data(), b.size() * sizeof(double)});
    traffic_->update_ghosts += b.size() * sizeof(double);
  }
  for (std::size_t m = 1; m < halo.receives.size(); ++m) {
    std::vector<double>& b = (*receive_buffers_)[m];
    b.resize(width * halo.receives[m].count);
    in.push_back({halo.receives[m].rank, b.data(), b.size() * sizeof(double)});
  }
  const Halo::Send& images = halo.sends[0];
  const std::uint32_t first = halo.receives[0].first;
  for (std::size_t k = 0; k < images.source.size(); ++k) {
    const std::uint32_t s = images.source[k], g = first + static_cast<std::uint32_t>(k);
    p.position[g] = p.position[s] + images.shift[k];
    p.velocity[g] = p.velocity[s];
    if (!tangential) continue;
    p.spin[g] = p.spin[s];
    p.kick[g] = p.kick[s];
    p.spin_kick[g] = p.spin_kick[s];
  }
  exchange(out, in);
  for (std::size_t m = 1; m < halo.receives.size(); ++m) {
    const double* b = (*receive_buffers_)[m].data();
    const Halo::Receive& r = halo.receives[m];
    for (std::uint32_t g = r.first; g < r.first + r.count; ++g) {
      b = get(b, p.position[g]);
      b = get(b, p.velocity[g]);
      if (!tangential) continue;
      b = get(b, p.spin[g]);
      b = get(b, p.kick[g]);
      b = get(b, p.spin_kick[g]);
    }
  }
}

void Communicator::reverse_accumulate(Particles& p, const Halo& halo, Fields fields) {
  const bool tangential = fields == Fields::tangential;
  const std::size_t width = tangential ? 6 : 3;  // force [, torque]
  const std::size_t slots = std::max(halo.sends.size(), halo.receives.size());
  send_buffers_->resize(slots);
  receive_buffers_->resize(slots);
  std::vector<Outgoing> out;
  std::vector<Incoming> in;
  for (std::size_t m = 1; m < halo.receives.size(); ++m) {
    const Halo::Receive& r = halo.receives[m];
    std::vector<double>& b = (*send_buffers_)[m];
    b.resize(width * r.count);
    double* o = b.data();
    for (std::uint32_t g = r.first; g < r.first + r.count; ++g) {
      o = put(o, p.force[g]);
      if (tangential) o = put(o, p.torque[g]);
    }
    out.push_back({r.rank, b.data(), b.size() * sizeof(double)});
    traffic_->reverse += b.size() * sizeof(double);
  }
  for (std::size_t m = 1; m < halo.sends.size(); ++m) {
    std::vector<double>& b = (*receive_buffers_)[m];
    b.resize(width * halo.sends[m].source.size());
    in.push_back({halo.sends[m].rank, b.data(), b.size() * sizeof(double)});
  }
  exchange(out, in);
  const Halo::Send& images = halo.sends[0];
  const std::uint32_t first = halo.receives[0].first;
  for (std::size_t k = 0; k < images.source.size(); ++k) {
    const std::uint32_t s = images.source[k], g = first + static_cast<std::uint32_t>(k);
    p.force[s] += p.force[g];
    if (tangential) p.torque[s] += p.torque[g];
  }
  // Then the copies' contributions, by rank: the same order on every run with the same ranks.
  for (std::size_t m = 1; m < halo.sends.size(); ++m) {
    const double* b = (*receive_buffers_)[m].data();
    for (const std::uint32_t s : halo.sends[m].source) {
      Vec3 f;
      b = get(b, f);
      p.force[s] += f;
      if (!tangential) continue;
      b = get(b, f);
      p.torque[s] += f;
    }
  }
}

void Communicator::reverse_send(const Halo& halo, const std::vector<std::uint32_t>& ghosts,
                                const std::vector<double>& payload, std::size_t width,
                                std::vector<std::uint32_t>& arrived, std::vector<double>& arrived_payload) {
  arrived.clear();
  arrived_payload.clear();
  // Per receive m (> 0): records of its copies, each [slot within the receive, payload...].
  const std::size_t record = width + 1;
  std::vector<std::vector<double>> out_records(halo.receives.size());
  for (std::size_t k = 0; k < ghosts.size(); ++k) {
    const std::uint32_t g = ghosts[k];
    const auto it = std::upper_bound(halo.receives.begin() + 1, halo.receives.end(), g,
                                     [](std::uint32_t x, const Halo::Receive& r) { return x < r.first; });
    const auto m = static_cast<std::size_t>(it - halo.receives.begin()) - 1;
    out_records[m].push_back(static_cast<double>(g - halo.receives[m].first));
    out_records[m].insert(out_records[m].end(), payload.begin() + static_cast<std::ptrdiff_t>(k * width),
                          payload.begin() + static_cast<std::ptrdiff_t>((k + 1) * width));
  }
  // Sizes first: the receiving rank knows whom to expect (the ranks it sends ghosts to), not how many.
  const std::size_t n_receives = halo.receives.size(), n_sends = halo.sends.size();
  std::vector<std::uint64_t> out_sizes(n_receives), in_sizes(n_sends);
  std::vector<Outgoing> out;
  std::vector<Incoming> in;
  for (std::size_t m = 1; m < n_receives; ++m) {
    out_sizes[m] = out_records[m].size();
    out.push_back({halo.receives[m].rank, &out_sizes[m], sizeof(std::uint64_t)});
  }
  for (std::size_t m = 1; m < n_sends; ++m) in.push_back({halo.sends[m].rank, &in_sizes[m], sizeof(std::uint64_t)});
  exchange(out, in);
  std::vector<std::vector<double>> in_records(n_sends);
  out.clear();
  in.clear();
  for (std::size_t m = 1; m < n_receives; ++m) {
    if (out_records[m].empty()) continue;
    out.push_back({halo.receives[m].rank, out_records[m].data(), out_records[m].size() * sizeof(double)});
    traffic_->records += out_records[m].size() * sizeof(double);
  }
  for (std::size_t m = 1; m < n_sends; ++m) {
    if (in_sizes[m] == 0) continue;
    in_records[m].resize(in_sizes[m]);
    in.push_back({halo.sends[m].rank, in_records[m].data(), in_records[m].size() * sizeof(double)});
  }
  exchange(out, in);
  for (std::size_t m = 1; m < n_sends; ++m) {
    for (std::size_t at = 0; at < in_records[m].size(); at += record) {
      arrived.push_back(halo.sends[m].source[static_cast<std::size_t>(in_records[m][at])]);
      arrived_payload.insert(arrived_payload.end(), in_records[m].begin() + static_cast<std::ptrdiff_t>(at + 1),
                             in_records[m].begin() + static_cast<std::ptrdiff_t>(at + record));
    }
  }
}

void drop_images(Particles& p, Halo& halo) {
  Halo::Receive& images = halo.receives[0];
  p.resize_ghosts(p.n_ghost() - images.count);
  images.count = 0;
  halo.sends[0].source.clear();
  halo.sends[0].shift.clear();
}

void build_periodic_ghosts(Particles& p, const Box& box, double width, Halo& halo, Wrap wrap) {
  Communicator::serial().build_ghosts(p, box, width, OwnershipMap::single(box.lx), halo, wrap);
}

}  // namespace bagnold::parallel
