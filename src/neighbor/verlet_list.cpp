// SPDX-License-Identifier: MIT
#include "bagnold/neighbor/verlet_list.hpp"

#include <algorithm>
#include <numeric>
#include <utility>

#include "bagnold/core/reorder.hpp"

namespace bagnold::neighbor {

void build_verlet_list(const Particles& p, double cutoff, bool keep_tangential, CellGrid& grid,
                       VerletList& list, const ImageSlots& images) {
  grid.build(p.position, p.size(), cutoff);
  const auto dims = grid.dims();
  const auto& members = grid.members();
  const double cutoff2 = cutoff * cutoff;
  const auto n_images = static_cast<std::uint32_t>(images.source.size());
  const std::uint32_t end_image = images.first + n_images;
  std::vector<std::uint32_t> image_first, image_slot;  // the image entries, kept aside until the end

  list.offset.assign(p.n_owned + 1, 0);
  list.image_offset.assign(p.n_owned + 1, 0);
  list.second.clear();
  for (std::size_t i = 0; i < p.n_owned; ++i) {
    list.offset[i] = static_cast<std::uint32_t>(list.second.size());
    list.image_offset[i] = static_cast<std::uint32_t>(image_slot.size());
    const Vec3 ri = p.position[i];
    const auto c = grid.coords_of(ri);
    for (int dz = -1; dz <= 1; ++dz) {
      const int cz = c[2] + dz;
      if (cz < 0 || cz >= dims[2]) continue;
      for (int dy = -1; dy <= 1; ++dy) {
        const int cy = c[1] + dy;
        if (cy < 0 || cy >= dims[1]) continue;
        for (int dx = -1; dx <= 1; ++dx) {
          const int cx = c[0] + dx;
          if (cx < 0 || cx >= dims[0]) continue;
          const int cell = grid.index(cx, cy, cz);
          for (std::uint32_t m = grid.begin(cell); m < grid.begin(cell + 1); ++m) {
            const std::uint32_t j = members[m];
            if (p.id[j] <= p.id[i] || (p.frozen[i] && p.frozen[j])) continue;
            if (norm2(ri - p.position[j]) < cutoff2) list.second.push_back(j);
          }
        }
      }
    }
    // Ascending partner order makes the force sum independent of the cell traversal.
    const auto begin = list.second.begin() + list.offset[i];
    std::sort(begin, list.second.end());
    // The images go aside; the slots after them move down by their count (drop_images).
    auto kept = begin;
    for (auto it = begin; it != list.second.end(); ++it) {
      if (*it >= images.first && *it < end_image) {
        image_first.push_back(static_cast<std::uint32_t>(i));
        image_slot.push_back(*it);
      } else {
        *kept++ = *it < end_image ? *it : *it - n_images;
      }
    }
    list.second.erase(kept, list.second.end());
  }
  list.direct = list.second.size();
  list.offset[p.n_owned] = static_cast<std::uint32_t>(list.direct);
  list.image_offset[p.n_owned] = static_cast<std::uint32_t>(image_slot.size());
  for (auto& o : list.image_offset) o += static_cast<std::uint32_t>(list.direct);
  list.first.resize(list.direct);
  for (std::size_t i = 0; i < p.n_owned; ++i)
    std::fill(list.first.begin() + list.offset[i], list.first.begin() + list.offset[i + 1], i);
  list.first.insert(list.first.end(), image_first.begin(), image_first.end());
  list.image_shift.resize(image_slot.size());
  for (std::size_t m = 0; m < image_slot.size(); ++m) {
    list.second.push_back(images.source[image_slot[m] - images.first]);
    list.image_shift[m] = images.shift[image_slot[m] - images.first];
  }
  list.touching.assign(list.pairs(), 0);
  if (keep_tangential) list.u_t.assign(list.pairs(), Vec3{});
  else list.u_t.clear();
}

void pack_contacts(const Particles& p, const VerletList& list, ContactBook& book) {
  book.offset.assign(p.n_owned + 1, 0);
  book.partner_id.clear();
  book.u_t.clear();
  const bool has_u = !list.u_t.empty();
  const auto pack = [&](std::uint32_t begin, std::uint32_t end) {
    for (std::uint32_t k = begin; k < end; ++k) {
      if (!list.touching[k]) continue;
      book.partner_id.push_back(p.id[list.second[k]]);
      book.u_t.push_back(has_u ? list.u_t[k] : Vec3{});
    }
  };
  for (std::size_t i = 0; i < p.n_owned; ++i) {
    book.offset[i] = static_cast<std::uint32_t>(book.size());
    pack(list.offset[i], list.offset[i + 1]);
    pack(list.image_offset[i], list.image_offset[i + 1]);
  }
  book.offset[p.n_owned] = static_cast<std::uint32_t>(book.size());
}

void unpack_contacts(const ContactBook& book, const Particles& p, VerletList& list) {
  const bool has_u = !list.u_t.empty();
  const auto find = [&](std::uint32_t b, std::uint32_t begin, std::uint32_t end) {
    for (std::uint32_t k = begin; k < end; ++k) {
      if (p.id[list.second[k]] != book.partner_id[b]) continue;
      list.touching[k] = 1;
      if (has_u) list.u_t[k] = book.u_t[b];
      return true;
    }
    return false;
  };
  for (std::size_t i = 0; i < p.n_owned; ++i)
    for (std::uint32_t b = book.offset[i]; b < book.offset[i + 1]; ++b)
      if (!find(b, list.offset[i], list.offset[i + 1])) find(b, list.image_offset[i], list.image_offset[i + 1]);
}

void ContactBook::permute(const std::vector<std::uint32_t>& order) {
  // A scratch that trades buffers with this book, as in reorder(): no fresh memory at every build.
  static thread_local ContactBook out;
  out.offset.assign(order.size() + 1, 0);
  out.partner_id.clear();
  out.u_t.clear();
  for (std::size_t k = 0; k < order.size(); ++k) {
    out.offset[k] = static_cast<std::uint32_t>(out.size());
    for (std::uint32_t b = offset[order[k]]; b < offset[order[k] + 1]; ++b) {
      out.partner_id.push_back(partner_id[b]);
      out.u_t.push_back(u_t[b]);
    }
  }
  out.offset[order.size()] = static_cast<std::uint32_t>(out.size());
  std::swap(*this, out);
}

std::vector<std::uint32_t> spatial_order(const Particles& p, double cell) {
  CellGrid grid;
  grid.build(p.position, p.n_owned, cell);
  return {grid.members().begin(), grid.members().end()};
}


void permute_owned(Particles& p, const std::vector<std::uint32_t>& order) {
  p.clear_ghosts();
  reorder(p.id, order);
  reorder(p.position, order);
  reorder(p.velocity, order);
  reorder(p.spin, order);
  reorder(p.force, order);
  reorder(p.torque, order);
  reorder(p.kick, order);
  reorder(p.spin_kick, order);
  reorder(p.frozen, order);
}

}  // namespace bagnold::neighbor
