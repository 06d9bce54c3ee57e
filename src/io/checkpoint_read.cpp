// SPDX-License-Identifier: MIT
// CheckpointReader: verified first (each rank its share), then opened by every rank alone,
// read-only, with HDF5's default driver: reads of slabs need nothing collective, so a rank that
// meets damage the checksums cannot see (a file sealed by the fuzzer) fails alone instead of
// leaving the others waiting in a collective call.
#include <hdf5.h>

#include <cstring>

#include "bagnold/io/checkpoint_file.hpp"
#include "checkpoint_integrity.hpp"
#include "hdf5_handle.hpp"

namespace bagnold::io {

namespace {

std::vector<std::string> member_names(hid_t group) {
  std::vector<std::string> names;
  H5Literate(group, H5_INDEX_NAME, H5_ITER_INC, nullptr,
             [](hid_t, const char* name, const H5L_info_t*, void* out) -> herr_t {
               static_cast<std::vector<std::string>*>(out)->emplace_back(name);
               return 0;
             },
             &names);
  return names;
}

std::string read_string_attribute(hid_t object, const std::string& name, const std::string& path) {
  Handle attr(H5Aopen(object, name.c_str(), H5P_DEFAULT), H5Aclose);
  if (!attr.ok()) throw BadCheckpoint(path + ": not a bagnold checkpoint (no attribute " + name + ")");
  Handle type(H5Aget_type(attr.get()), H5Tclose);
  // One more byte than stored: a string written without its terminator keeps its last character.
  const std::size_t size = H5Tget_size(type.get()) + 1;
  std::string value(size, '\0');
  Handle memory(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(memory.get(), size);
  if (H5Aread(attr.get(), memory.get(), value.data()) < 0)
    throw BadCheckpoint(path + ": damaged checkpoint (attribute " + name + ")");
  value.resize(std::strlen(value.c_str()));
  return value;
}

std::optional<std::uint64_t> count_of(hid_t group, const std::string& name) {
  if (H5Lexists(group, name.c_str(), H5P_DEFAULT) <= 0) return std::nullopt;
  Handle set(H5Dopen2(group, name.c_str(), H5P_DEFAULT), H5Dclose);
  Handle space(H5Dget_space(set.get()), H5Sclose);
  const hssize_t n = set.ok() ? H5Sget_simple_extent_npoints(space.get()) : -1;
  if (n < 0) return std::nullopt;
  return static_cast<std::uint64_t>(n);
}

template <class T>
std::vector<T> read_values(hid_t group, const std::string& name, hid_t type, std::uint64_t first, std::uint64_t count,
                           const std::string& path) {
  const std::string damaged = path + ": damaged checkpoint (dataset " + name + " unreadable)";
  Handle set(H5Dopen2(group, name.c_str(), H5P_DEFAULT), H5Dclose);
  if (!set.ok()) throw BadCheckpoint(path + ": damaged checkpoint (no " + name + ")");
  Handle space(H5Dget_space(set.get()), H5Sclose);
  const hssize_t stored = H5Sget_simple_extent_npoints(space.get());
  // Stored uncompressed: a dataset claiming more values than its storage holds is damaged, and
  // must not make us allocate what it claims.
  if (stored < 0 || H5Dget_storage_size(set.get()) < static_cast<hsize_t>(stored) * sizeof(T)) throw BadCheckpoint(damaged);
  const auto n = static_cast<std::uint64_t>(stored);
  if (count == CheckpointReader::kAll) count = first <= n ? n - first : 0;
  if (first > n || count > n - first)
    throw BadCheckpoint(path + ": damaged checkpoint (" + name + " holds " + std::to_string(n) + " values, not " +
                        std::to_string(first + count) + ")");
  hsize_t dims[2] = {0, 1};
  const int rank = H5Sget_simple_extent_ndims(space.get());
  if (rank < 1 || rank > 2 || H5Sget_simple_extent_dims(space.get(), dims, nullptr) < 0) throw BadCheckpoint(damaged);
  const hsize_t columns = rank == 2 ? dims[1] : 1;
  if (columns == 0 || first % columns != 0 || count % columns != 0)
    throw BadCheckpoint(path + ": damaged checkpoint (" + name + " has rows of " + std::to_string(columns) + ")");
  std::vector<T> v(static_cast<std::size_t>(count));
  if (count == 0) return v;
  const hsize_t start[2] = {first / columns, 0}, rows[2] = {count / columns, columns};
  H5Sselect_hyperslab(space.get(), H5S_SELECT_SET, start, nullptr, rows, nullptr);
  const hsize_t memory_count = count;
  Handle memory(H5Screate_simple(1, &memory_count, nullptr), H5Sclose);
  if (H5Dread(set.get(), type, memory.get(), space.get(), H5P_DEFAULT, v.data()) < 0) throw BadCheckpoint(damaged);
  return v;
}

}  // namespace

CheckpointReader::CheckpointReader(const std::string& path, MPI_Comm comm) : path_(path) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  format_ = verify_checkpoint(path, Group(comm));
  file_ = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (file_ < 0) throw BadCheckpoint(path + ": cannot open (truncated or damaged)");
  try {
    if (read_string_attribute(file_, "format", path) != "bagnold checkpoint")
      throw BadCheckpoint(path + ": not a bagnold checkpoint");
    Handle attrs(H5Gopen2(file_, "attributes", H5P_DEFAULT), H5Gclose);
    reals_ = H5Gopen2(file_, "reals", H5P_DEFAULT);
    integers_ = H5Gopen2(file_, "integers", H5P_DEFAULT);
    if (!attrs.ok() || reals_ < 0 || integers_ < 0) throw BadCheckpoint(path + ": damaged checkpoint (groups)");
    H5O_info_t info;
    if (H5Oget_info2(attrs.get(), &info, H5O_INFO_NUM_ATTRS) < 0) throw BadCheckpoint(path + ": damaged checkpoint (attributes)");
    for (hsize_t k = 0; k < info.num_attrs; ++k) {
      char name[256] = {};
      H5Aget_name_by_idx(attrs.get(), ".", H5_INDEX_NAME, H5_ITER_INC, k, name, sizeof name, H5P_DEFAULT);
      attributes_[name] = read_string_attribute(attrs.get(), name, path);
    }
  } catch (...) {
    close();
    throw;
  }
}

CheckpointReader::~CheckpointReader() { close(); }

void CheckpointReader::close() {
  if (reals_ >= 0) H5Gclose(reals_);
  if (integers_ >= 0) H5Gclose(integers_);
  if (file_ >= 0) H5Fclose(file_);
  reals_ = integers_ = file_ = -1;
}

std::optional<std::uint64_t> CheckpointReader::real_count(const std::string& name) const { return count_of(reals_, name); }

std::optional<std::uint64_t> CheckpointReader::integer_count(const std::string& name) const {
  return count_of(integers_, name);
}

std::vector<double> CheckpointReader::reals(const std::string& name, std::uint64_t first, std::uint64_t count) const {
  return read_values<double>(reals_, name, H5T_NATIVE_DOUBLE, first, count, path_);
}

std::vector<std::uint64_t> CheckpointReader::integers(const std::string& name, std::uint64_t first,
                                                      std::uint64_t count) const {
  return read_values<std::uint64_t>(integers_, name, H5T_NATIVE_UINT64, first, count, path_);
}

CheckpointData CheckpointReader::read_all() const {
  CheckpointData d;
  d.attributes = attributes_;
  for (const auto& name : member_names(reals_)) d.reals[name] = reals(name);
  for (const auto& name : member_names(integers_)) d.integers[name] = integers(name);
  return d;
}

CheckpointData read_checkpoint(const std::string& path) { return CheckpointReader(path, MPI_COMM_SELF).read_all(); }

CheckpointData read_checkpoint_attributes(const std::string& path) {
  CheckpointData d;
  d.attributes = CheckpointReader(path, MPI_COMM_SELF).attributes();
  return d;
}

}  // namespace bagnold::io
