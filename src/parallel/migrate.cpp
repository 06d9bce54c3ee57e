// SPDX-License-Identifier: MIT
// Migration: owned particles that the ownership map gives to another rank leave with all that is
// theirs (every owned field of Particles, the half kicks of the step in progress included, and
// their contact-book entries); those that stay keep their order, and arrivals follow them by
// sender rank (so the local order is a function of the previous one and the map: what exact
// restarts rely on).
#include "bagnold/core/reorder.hpp"
#include "bagnold/parallel/communicator.hpp"
#include "bytes.hpp"

namespace bagnold::parallel {

void Communicator::migrate(Particles& p, neighbor::ContactBook& book, const OwnershipMap& map, const Box& box) {
  p.clear_ghosts();
  if (size_ == 1) return;  // one owner for everything: nothing can move
  const std::size_t n = p.n_owned;
  std::vector<std::uint32_t> stay;
  std::vector<std::vector<std::byte>> out(size_);
  for (std::size_t i = 0; i < n; ++i) {
    const int to = map.rank_of(p.position[i]);
    if (to == rank_) {
      stay.push_back(static_cast<std::uint32_t>(i));
      continue;
    }
    ByteWriter w(out[to]);
    w.put(p.id[i]);
    w.put(p.frozen[i]);
    for (const auto* field : {&p.position, &p.velocity, &p.spin, &p.force, &p.torque, &p.kick, &p.spin_kick})
      w.put((*field)[i]);
    w.put(static_cast<std::uint32_t>(book.offset[i + 1] - book.offset[i]));
    for (std::uint32_t b = book.offset[i]; b < book.offset[i + 1]; ++b) {
      w.put(book.partner_id[b]);
      w.put(book.u_t[b]);
    }
  }
  for (int r = 0; r < size_; ++r) traffic_->migrate += out[r].size();

  auto keep = [&](auto& v) { reorder(v, stay); };
  keep(p.id);
  keep(p.position);
  keep(p.velocity);
  keep(p.spin);
  keep(p.force);
  keep(p.torque);
  keep(p.kick);
  keep(p.spin_kick);
  keep(p.frozen);
  book.permute(stay);
  p.n_owned = stay.size();
  p.ghost_source.assign(p.n_owned, -1);

  const auto in = all_to_all(out);
  for (int r = 0; r < size_; ++r) {
    ByteReader reader(in[r]);
    while (!reader.done()) {
      const auto id = reader.get<std::uint64_t>();
      const auto frozen = reader.get<std::uint8_t>();
      Vec3 position = reader.get<Vec3>();
      box.wrap(position);  // it may have crossed a periodic face since the last build
      const Vec3 velocity = reader.get<Vec3>(), spin = reader.get<Vec3>();
      p.add_owned(id, position, velocity, spin, frozen != 0);
      for (auto* field : {&p.force, &p.torque, &p.kick, &p.spin_kick}) field->back() = reader.get<Vec3>();
      const auto entries = reader.get<std::uint32_t>();
      for (std::uint32_t b = 0; b < entries; ++b) {
        book.partner_id.push_back(reader.get<std::uint64_t>());
        book.u_t.push_back(reader.get<Vec3>());
      }
      book.offset.push_back(static_cast<std::uint32_t>(book.partner_id.size()));
    }
  }
}

}  // namespace bagnold::parallel
