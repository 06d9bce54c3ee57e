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
  const auto [fast, middle, slow] = grid.axes();
  const double cutoff2 = cutoff * cutoff;
  const auto n_images = static_cast<std::uint32_t>(images.source.size());
  // Plain pointers and branch-free scans: a push_back may alias any vector's data pointer, and
  // whether a candidate is kept (lower id? both frozen? within the cutoff?) is close to a coin toss.
  const std::uint64_t* const id = p.id.data();
  const Vec3* const position = p.position.data();
  const std::uint8_t* const frozen = p.frozen.data();
  const std::uint32_t* const member = grid.members().data();
  const std::size_t most = 27 * static_cast<std::size_t>(grid.fullest());  // one particle's candidates
  std::vector<std::uint32_t>& second = list.second;
  std::vector<std::uint32_t> image_slot;  // the image entries' partners, kept aside until the end
  std::size_t count = 0, n_aside = 0;

  list.offset.assign(p.n_owned + 1, 0);
  list.image_offset.assign(p.n_owned + 1, 0);
  for (std::size_t i = 0; i < p.n_owned; ++i) {
    list.offset[i] = static_cast<std::uint32_t>(count);
    list.image_offset[i] = static_cast<std::uint32_t>(n_aside);
    if (second.size() < count + most) second.resize(2 * (count + most));
    if (image_slot.size() < n_aside + most) image_slot.resize(2 * (n_aside + most));
    std::uint32_t* const out = second.data() + count;
    std::size_t n = 0;
    const Vec3 ri = position[i];
    const std::uint64_t id_i = id[i];
    const bool frozen_i = frozen[i] != 0;
    const auto c = grid.coords_of(ri);
    // The neighbour cells as 9 runs of up to 3 along the fastest axis.
    std::array<int, 3> at = c;
    at[fast] = std::max(c[fast] - 1, 0);
    const int run = std::min(c[fast] + 1, dims[fast] - 1) - at[fast];
    for (int ds = -1; ds <= 1; ++ds) {
      at[slow] = c[slow] + ds;
      if (at[slow] < 0 || at[slow] >= dims[slow]) continue;
      for (int dm = -1; dm <= 1; ++dm) {
        at[middle] = c[middle] + dm;
        if (at[middle] < 0 || at[middle] >= dims[middle]) continue;
        const int first_cell = grid.index(at[0], at[1], at[2]);
        for (std::uint32_t m = grid.begin(first_cell); m < grid.begin(first_cell + run + 1); ++m) {
          const std::uint32_t j = member[m];
          const bool keep = (id[j] > id_i) & !(frozen_i & (frozen[j] != 0)) & (norm2(ri - position[j]) < cutoff2);
          out[n] = j;
          n += keep;
        }
      }
    }
    // Ascending partner order makes the force sum independent of the cell traversal.
    std::sort(out, out + n);
    // The images go aside.
    std::size_t kept = 0;
    for (std::size_t k = 0; k < n; ++k) {
      const std::uint32_t j = out[k];
      const bool image = j - images.first < n_images;  // unsigned: false below first too
      image_slot[n_aside] = j;
      n_aside += image;
      out[kept] = j;
      kept += !image;
    }
    count += kept;
  }
  second.resize(count);
  list.direct = count;
  list.offset[p.n_owned] = static_cast<std::uint32_t>(count);
  list.image_offset[p.n_owned] = static_cast<std::uint32_t>(n_aside);
  for (auto& o : list.image_offset) o += static_cast<std::uint32_t>(count);
  list.first.resize(count + n_aside);
  for (std::size_t i = 0; i < p.n_owned; ++i) {
    std::fill(list.first.begin() + list.offset[i], list.first.begin() + list.offset[i + 1], i);
    std::fill(list.first.begin() + list.image_offset[i], list.first.begin() + list.image_offset[i + 1], i);
  }
  list.image_shift.resize(n_aside);
  for (std::size_t m = 0; m < n_aside; ++m) {
    second.push_back(images.source[image_slot[m] - images.first]);
    list.image_shift[m] = images.shift[image_slot[m] - images.first];
  }
  list.touching.assign(list.pairs(), 0);
  // Sized here, not in the force loop: that is compiled for several instruction sets
  // (dem/pair_loop.hpp), and a vector's out-of-line growth code instantiated there could be linked
  // from its AVX-512 copy.
  list.overlapping.resize(list.pairs());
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
