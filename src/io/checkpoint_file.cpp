// SPDX-License-Identifier: MIT
#include "bagnold/io/checkpoint_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "hdf5_handle.hpp"

namespace bagnold::io {

namespace {

// FNV-1a over names and raw bytes, in the map's (sorted) order.
class Checksum {
 public:
  void add(const void* data, std::size_t bytes) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t k = 0; k < bytes; ++k) hash_ = (hash_ ^ p[k]) * 1099511628211ULL;
  }
  void add(const std::string& s) { add(s.data(), s.size() + 1); }
  std::uint64_t value() const { return hash_; }

 private:
  std::uint64_t hash_ = 14695981039346656037ULL;
};

std::uint64_t checksum(const CheckpointData& d) {
  Checksum c;
  for (const auto& [k, v] : d.attributes) { c.add(k); c.add(v); }
  for (const auto& [k, v] : d.reals) { c.add(k); c.add(v.data(), v.size() * sizeof(double)); }
  for (const auto& [k, v] : d.integers) { c.add(k); c.add(v.data(), v.size() * sizeof(std::uint64_t)); }
  return c.value();
}

template <class T>
bool write_array(hid_t group, const std::string& name, const std::vector<T>& v, hid_t type) {
  const hsize_t n = v.size();
  Handle space(H5Screate_simple(1, &n, nullptr), H5Sclose);
  Handle set(H5Dcreate2(group, name.c_str(), type, space.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
             H5Dclose);
  return set.ok() && (n == 0 || H5Dwrite(set.get(), type, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()) >= 0);
}

template <class T>
std::vector<T> read_array(hid_t group, const std::string& name, hid_t type, const std::string& path) {
  Handle set(H5Dopen2(group, name.c_str(), H5P_DEFAULT), H5Dclose);
  if (!set.ok()) throw BadCheckpoint(path + ": damaged checkpoint (dataset " + name + " unreadable)");
  Handle space(H5Dget_space(set.get()), H5Sclose);
  const hssize_t n = H5Sget_simple_extent_npoints(space.get());
  std::vector<T> v(static_cast<std::size_t>(std::max<hssize_t>(n, 0)));
  if (n < 0 || (n > 0 && H5Dread(set.get(), type, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()) < 0))
    throw BadCheckpoint(path + ": damaged checkpoint (dataset " + name + " unreadable)");
  return v;
}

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

void fail_write(const std::string& path, const std::string& what) {
  throw std::runtime_error(path + ": cannot write checkpoint (" + what + "); the previous one is kept");
}

}  // namespace

void write_checkpoint(const std::string& path, const CheckpointData& data) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  const std::string tmp = path + ".tmp";
  {
    Handle h5(H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose);
    if (!h5.ok()) fail_write(path, std::string("cannot create ") + tmp + ": " + std::strerror(errno));
    bool ok = write_string_attribute(h5.get(), "format", "bagnold checkpoint") &&
              write_string_attribute(h5.get(), "format_version", std::to_string(kCheckpointFormat)) &&
              write_string_attribute(h5.get(), "checksum", std::to_string(checksum(data)));
    Handle attrs(H5Gcreate2(h5.get(), "attributes", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose);
    for (const auto& [k, v] : data.attributes) ok = ok && write_string_attribute(attrs.get(), k, v);
    Handle reals(H5Gcreate2(h5.get(), "reals", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose);
    for (const auto& [k, v] : data.reals) ok = ok && write_array(reals.get(), k, v, H5T_NATIVE_DOUBLE);
    Handle ints(H5Gcreate2(h5.get(), "integers", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose);
    for (const auto& [k, v] : data.integers) ok = ok && write_array(ints.get(), k, v, H5T_NATIVE_UINT64);
    ok = ok && H5Fflush(h5.get(), H5F_SCOPE_GLOBAL) >= 0;
    if (!ok) {
      std::remove(tmp.c_str());
      fail_write(path, "HDF5 write failed, disk full?");
    }
  }
  // The data must be on disk before the rename makes it the checkpoint.
  const int fd = ::open(tmp.c_str(), O_RDONLY);
  const bool synced = fd >= 0 && ::fsync(fd) == 0;
  if (fd >= 0) ::close(fd);
  if (!synced || std::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    std::remove(tmp.c_str());
    fail_write(path, why);
  }
}

CheckpointData read_checkpoint(const std::string& path) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  if (!std::filesystem::exists(path)) throw BadCheckpoint(path + ": no such checkpoint");
  if (H5Fis_hdf5(path.c_str()) <= 0) throw BadCheckpoint(path + ": not an HDF5 file (truncated or damaged)");
  Handle h5(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
  if (!h5.ok()) throw BadCheckpoint(path + ": cannot open (truncated or damaged)");
  if (read_string_attribute(h5.get(), "format", path) != "bagnold checkpoint")
    throw BadCheckpoint(path + ": not a bagnold checkpoint");
  const std::string version = read_string_attribute(h5.get(), "format_version", path);
  if (version != std::to_string(kCheckpointFormat))
    throw BadCheckpoint(path + ": checkpoint format version " + version + ", this bagnold reads version " +
                        std::to_string(kCheckpointFormat));
  CheckpointData data;
  {
    Handle attrs(H5Gopen2(h5.get(), "attributes", H5P_DEFAULT), H5Gclose);
    Handle reals(H5Gopen2(h5.get(), "reals", H5P_DEFAULT), H5Gclose);
    Handle ints(H5Gopen2(h5.get(), "integers", H5P_DEFAULT), H5Gclose);
    if (!attrs.ok() || !reals.ok() || !ints.ok()) throw BadCheckpoint(path + ": damaged checkpoint (groups)");
    H5O_info_t info;
    H5Oget_info2(attrs.get(), &info, H5O_INFO_NUM_ATTRS);
    for (hsize_t k = 0; k < info.num_attrs; ++k) {
      char name[256] = {};
      H5Aget_name_by_idx(attrs.get(), ".", H5_INDEX_NAME, H5_ITER_INC, k, name, sizeof name, H5P_DEFAULT);
      data.attributes[name] = read_string_attribute(attrs.get(), name, path);
    }
    for (const auto& name : member_names(reals.get()))
      data.reals[name] = read_array<double>(reals.get(), name, H5T_NATIVE_DOUBLE, path);
    for (const auto& name : member_names(ints.get()))
      data.integers[name] = read_array<std::uint64_t>(ints.get(), name, H5T_NATIVE_UINT64, path);
  }
  if (read_string_attribute(h5.get(), "checksum", path) != std::to_string(checksum(data)))
    throw BadCheckpoint(path + ": checksum mismatch (the file is damaged)");
  return data;
}

}  // namespace bagnold::io
