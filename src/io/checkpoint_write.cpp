// SPDX-License-Identifier: MIT
// write_checkpoint: every rank writes its slabs into one file with parallel HDF5 (collective
// MPI-IO), then hashes its share of the file's blocks; rank 0 writes the block table and the
// header, fsyncs and renames. Sketch and reasons: docs/checkpoints.md.
#include <fcntl.h>
#include <hdf5.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "bagnold/io/checkpoint_file.hpp"
#include "checkpoint_integrity.hpp"
#include "hdf5_handle.hpp"
#include "write_error.hpp"

namespace bagnold::io {

namespace {

// Rank 0's attributes and one-rank arrays, and the names of the distributed arrays (their values
// left out), as bytes: what every rank must pass alike to HDF5's collective metadata calls.
class Bytes {
 public:
  std::string text;
  void word(std::uint64_t v) { text.append(reinterpret_cast<const char*>(&v), sizeof v); }
  void string(const std::string& s) {
    word(s.size());
    text += s;
  }
  template <class T>
  void array(const std::vector<T>& v) {
    word(v.size());
    text.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
  }
  std::uint64_t word_at(std::size_t& at) const {
    std::uint64_t v = 0;
    std::memcpy(&v, text.data() + at, sizeof v);
    at += sizeof v;
    return v;
  }
  std::string string_at(std::size_t& at) const {
    const std::size_t n = word_at(at);
    at += n;
    return text.substr(at - n, n);
  }
  template <class T>
  std::vector<T> array_at(std::size_t& at) const {
    std::vector<T> v(word_at(at));
    if (!v.empty()) std::memcpy(v.data(), text.data() + at, v.size() * sizeof(T));
    at += v.size() * sizeof(T);
    return v;
  }
};

std::string pack_plan(const CheckpointData& d) {
  Bytes b;
  b.word(d.attributes.size());
  for (const auto& [k, v] : d.attributes) b.string(k), b.string(v);
  auto arrays = [&](const auto& map) {
    b.word(map.size());
    for (const auto& [k, v] : map) {
      const bool slab = d.distributed.contains(k);
      const auto c = d.columns.find(k);
      b.string(k);
      b.word(slab);
      b.word(c == d.columns.end() ? 1 : c->second);
      b.array(slab ? std::decay_t<decltype(v)>{} : v);
    }
  };
  arrays(d.reals);
  arrays(d.integers);
  return b.text;
}

CheckpointData unpack_plan(const std::string& text) {
  Bytes b{text};
  CheckpointData d;
  std::size_t at = 0;
  for (std::uint64_t n = b.word_at(at); n > 0; --n) {
    std::string k = b.string_at(at);
    d.attributes[k] = b.string_at(at);
  }
  auto arrays = [&](auto& map) {
    using Values = typename std::decay_t<decltype(map)>::mapped_type;
    for (std::uint64_t n = b.word_at(at); n > 0; --n) {
      const std::string k = b.string_at(at);
      if (b.word_at(at) != 0) d.distributed.insert(k);
      d.columns[k] = b.word_at(at);
      map[k] = b.array_at<typename Values::value_type>(at);
    }
  };
  arrays(d.reals);
  arrays(d.integers);
  return d;
}

// "disk full writing PATH.tmp" for a full disk (whichever layer saw it), else PATH: cannot write
// checkpoint (why).
std::string failure(const std::string& path, int error, const std::string& what = {}) {
  const std::string tmp = path + ".tmp";
  if (error == ENOSPC || error == EDQUOT || disk_full(tmp)) return "disk full writing " + tmp;
  return path + ": cannot write checkpoint (" + (!what.empty() ? what : error ? std::strerror(error) : "I/O error") + ")";
}

// One array as the file holds it: `total` values, this rank's `count` of them from `first`.
struct Extent {
  std::uint64_t first = 0, count = 0, total = 0;
};

// An upper bound of the file's size, so that its space can be reserved before HDF5 writes: the
// values, twice the attribute text, and for HDF5's own records 2 KiB per object and 64 KiB.
std::uint64_t size_bound(const CheckpointData& plan, const std::map<std::string, Extent>& extents) {
  std::uint64_t bytes = kHeaderBytes + (64 << 10), objects = 6;
  for (const auto& [k, v] : plan.attributes) bytes += 2 * (k.size() + v.size()), ++objects;
  for (const auto& [k, e] : extents) bytes += 8 * e.total, ++objects;
  bytes += 2048 * objects;
  return bytes + 8 * (bytes / kBlockBytes + 1);
}

// An empty HDF5 file behind a zeroed user block, built in memory by HDF5's core driver: rank 0
// writes it and reserves the whole file's space before HDF5 opens it on the disk. On a full disk
// the reservation fails here, cleanly, and HDF5 never meets a write that fails: one that did left
// it a half-closed file, which it closed again at exit and crashed on.
std::string create_reserved(const std::string& path, std::uint64_t bound) {
  const std::string tmp = path + ".tmp";
  Handle create(H5Pcreate(H5P_FILE_CREATE), H5Pclose);
  H5Pset_userblock(create.get(), kHeaderBytes);
  Handle access(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
  H5Pset_fapl_core(access.get(), 1 << 16, false);
  std::vector<char> image;
  {
    Handle h5(H5Fcreate("checkpoint skeleton (in memory)", H5F_ACC_TRUNC, create.get(), access.get()), H5Fclose);
    const ssize_t size = h5.ok() && H5Fflush(h5.get(), H5F_SCOPE_GLOBAL) >= 0 ? H5Fget_file_image(h5.get(), nullptr, 0) : -1;
    image.resize(kHeaderBytes + static_cast<std::size_t>(std::max<ssize_t>(size, 0)));
    if (size <= 0 || H5Fget_file_image(h5.get(), image.data() + kHeaderBytes, static_cast<std::size_t>(size)) != size)
      return "cannot build the checkpoint in memory (HDF5 failed)";
  }
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd < 0) return failure(path, errno, "cannot create " + tmp + ": " + std::strerror(errno));
  int error = 0;
  if (::pwrite(fd, image.data(), image.size(), 0) != static_cast<ssize_t>(image.size())) error = errno ? errno : EIO;
  // Not every file system can reserve (EOPNOTSUPP): there the write goes on unreserved.
  if (error == 0 && ::fallocate(fd, FALLOC_FL_KEEP_SIZE, 0, static_cast<off_t>(bound)) != 0 && errno != EOPNOTSUPP &&
      errno != ENOSYS)
    error = errno;
  ::close(fd);
  return error == 0 ? "" : failure(path, error);
}

template <class T>
bool write_dataset(hid_t group, const std::string& name, hid_t type, const std::vector<T>& values, const Extent& e,
                   std::size_t columns, bool slab, const Group& ranks, hid_t dxpl) {
  // The shape from what all ranks share; a slab that does not hold whole rows is refused.
  const bool rows = columns > 1 && e.total % columns == 0;
  const std::uint64_t c = rows ? columns : 1;
  const bool aligned = e.first % c == 0 && e.count % c == 0;
  const hsize_t dims[2] = {e.total / c, c};
  Handle space(H5Screate_simple(rows ? 2 : 1, dims, nullptr), H5Sclose);
  Handle dcpl(H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
  H5Pset_fill_time(dcpl.get(), H5D_FILL_TIME_NEVER);  // every value is written once, by its rank
  H5Pset_obj_track_times(dcpl.get(), false);
  Handle set(H5Dcreate2(group, name.c_str(), type, space.get(), H5P_DEFAULT, dcpl.get(), H5P_DEFAULT), H5Dclose);
  if (!set.ok()) return false;
  if (e.total == 0) return true;  // the same on every rank: all skip the collective write
  const bool mine = (slab || ranks.rank() == 0) && aligned;
  const hsize_t start[2] = {e.first / c, 0}, count[2] = {e.count / c, c};
  const hsize_t memory_count = mine ? e.count : 0;
  Handle memory(H5Screate_simple(1, &memory_count, nullptr), H5Sclose);
  if (mine && e.count > 0) {
    H5Sselect_hyperslab(space.get(), H5S_SELECT_SET, start, nullptr, count, nullptr);
  } else {
    H5Sselect_none(space.get());
    H5Sselect_none(memory.get());
  }
  return H5Dwrite(set.get(), type, memory.get(), space.get(), dxpl, values.data()) >= 0 && aligned;
}

}  // namespace

std::uint64_t payload_bytes(const CheckpointData& d) {
  std::uint64_t bytes = 0;
  for (const auto& [k, v] : d.attributes) bytes += k.size() + v.size();
  for (const auto& [k, v] : d.reals) bytes += k.size() + 8 * v.size();
  for (const auto& [k, v] : d.integers) bytes += k.size() + 8 * v.size();
  return bytes;
}

void write_checkpoint(const std::string& path, const CheckpointData& data, MPI_Comm comm) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  const Group ranks(comm);
  const std::string tmp = path + ".tmp";
  auto fail = [&](const std::string& line) {
    if (ranks.rank() == 0) std::remove(tmp.c_str());
    const bool kept = std::filesystem::exists(path);
    throw std::runtime_error(line + (kept ? "; the previous checkpoint is kept" : ""));
  };
  std::string plan_text = ranks.rank() == 0 ? pack_plan(data) : std::string{};
  ranks.broadcast(plan_text);
  const CheckpointData plan = unpack_plan(plan_text);

  // Each distributed array's place: its values before this rank's (MPI_Exscan) and in all.
  std::vector<std::string> slab_names;
  std::vector<std::uint64_t> counts;
  auto local_count = [&](const std::string& k) -> std::uint64_t {
    if (const auto r = data.reals.find(k); r != data.reals.end()) return r->second.size();
    if (const auto i = data.integers.find(k); i != data.integers.end()) return i->second.size();
    return 0;
  };
  for (const std::string& k : plan.distributed) slab_names.push_back(k), counts.push_back(local_count(k));
  const std::vector<std::uint64_t> before = ranks.exclusive_sums(counts), totals = ranks.sums(counts);
  std::map<std::string, Extent> extents;
  for (std::size_t s = 0; s < slab_names.size(); ++s) extents[slab_names[s]] = {before[s], counts[s], totals[s]};
  for (const auto& [k, v] : plan.reals)
    if (!plan.distributed.contains(k)) extents[k] = {0, v.size(), v.size()};
  for (const auto& [k, v] : plan.integers)
    if (!plan.distributed.contains(k)) extents[k] = {0, v.size(), v.size()};

  std::string problem = ranks.rank() == 0 ? create_reserved(path, size_bound(plan, extents)) : "";
  if (const std::string line = ranks.agree(problem); !line.empty()) fail(line);

  // The HDF5 part, collectively: the same calls on every rank; values from their owners.
  bool ok = true;
  {
    Handle access(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
    if (ranks.mpi()) H5Pset_fapl_mpio(access.get(), comm, MPI_INFO_NULL);
    Handle h5(H5Fopen(tmp.c_str(), H5F_ACC_RDWR, access.get()), H5Fclose);
    Handle dxpl(H5Pcreate(H5P_DATASET_XFER), H5Pclose);
    if (ranks.mpi()) H5Pset_dxpl_mpio(dxpl.get(), H5FD_MPIO_COLLECTIVE);
    ok = h5.ok() && write_string_attribute(h5.get(), "format", "bagnold checkpoint") &&
         write_string_attribute(h5.get(), "format_version", std::to_string(kCheckpointFormat));
    Handle attrs(H5Gcreate2(h5.get(), "attributes", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose);
    for (const auto& [k, v] : plan.attributes) ok = write_string_attribute(attrs.get(), k, v) && ok;
    auto arrays = [&](const char* group_name, const auto& plan_map, const auto& local_map, hid_t type) {
      Handle group(H5Gcreate2(h5.get(), group_name, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose);
      for (const auto& [k, v] : plan_map) {
        const bool slab = plan.distributed.contains(k);
        const auto local = local_map.find(k);
        const auto& values = slab ? (local != local_map.end() ? local->second : v) : v;
        ok = write_dataset(group.get(), k, type, values, extents.at(k), plan.columns.at(k), slab, ranks, dxpl.get()) && ok;
      }
    };
    arrays("reals", plan.reals, data.reals, H5T_NATIVE_DOUBLE);
    arrays("integers", plan.integers, data.integers, H5T_NATIVE_UINT64);
  }  // H5Fclose: collective
  if (const std::string line = ranks.agree(ok ? "" : failure(path, 0, "HDF5 failed")); !line.empty()) fail(line);

  // The block table: each rank hashes its share of what all ranks wrote, and flushes its writes
  // to the disk (on a cluster, each node holds its own ranks' writes).
  std::uint64_t end = 0;
  if (ranks.rank() == 0) {
    struct stat st {};
    end = ::stat(tmp.c_str(), &st) == 0 ? static_cast<std::uint64_t>(st.st_size) : 0;
  }
  ranks.broadcast(end);
  const std::uint64_t blocks = block_count(end, kBlockBytes);
  const BlockShare share = block_share(blocks, ranks.rank(), ranks.size());
  std::vector<std::uint64_t> hashes;
  {
    const int fd = ::open(tmp.c_str(), O_RDONLY);
    ok = fd >= 0 && hash_blocks(fd, end, kBlockBytes, share, hashes) && ::fsync(fd) == 0;
    problem = ok ? "" : failure(path, errno);
    if (fd >= 0) ::close(fd);
  }
  hashes.resize(share.end - share.first);
  std::vector<int> share_counts(static_cast<std::size_t>(ranks.size()));
  for (int r = 0; r < ranks.size(); ++r) {
    const BlockShare s = block_share(blocks, r, ranks.size());
    share_counts[static_cast<std::size_t>(r)] = static_cast<int>(s.end - s.first);
  }
  const std::vector<std::uint64_t> table = ranks.gather(hashes, share_counts);
  if (const std::string line = ranks.agree(problem); !line.empty()) fail(line);

  if (ranks.rank() == 0) {
    const int fd = ::open(tmp.c_str(), O_WRONLY);
    // The data must be on disk before the rename makes it the checkpoint.
    ok = fd >= 0 && write_table_and_header(fd, end, kBlockBytes, table) && ::fsync(fd) == 0;
    int error = errno;
    if (fd >= 0) ::close(fd);
    if (ok && std::rename(tmp.c_str(), path.c_str()) != 0) ok = false, error = errno;
    problem = ok ? "" : failure(path, error);
  }
  if (const std::string line = ranks.agree(problem); !line.empty()) fail(line);
}

bool seal_checkpoint(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDWR);
  if (fd < 0) return false;
  struct stat st {};
  bool ok = ::fstat(fd, &st) == 0;
  const std::uint64_t end = std::max<std::uint64_t>(kHeaderBytes, static_cast<std::uint64_t>(ok ? st.st_size : 0));
  std::vector<std::uint64_t> table;
  ok = ok && hash_blocks(fd, end, kBlockBytes, {0, block_count(end, kBlockBytes)}, table) &&
       write_table_and_header(fd, end, kBlockBytes, table);
  ::close(fd);
  return ok;
}

}  // namespace bagnold::io
