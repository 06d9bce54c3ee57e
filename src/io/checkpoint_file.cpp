// SPDX-License-Identifier: MIT
#include "bagnold/io/checkpoint_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string_view>

#include "hdf5_handle.hpp"
#include "write_error.hpp"

namespace bagnold::io {

namespace {

// The file opens with a 512-byte HDF5 user block that HDF5 itself never reads:
//   "bagnold checkpoint\nformat <version>\nbytes <file size>\nfnv1a64 <hash of bytes 512..end>\n"
// The reader checks it before HDF5 parses a single byte, so a truncated or damaged file is refused
// by us and never reaches HDF5's decoder, which is not hardened against malformed files.
constexpr hsize_t kHeaderBytes = 512;
constexpr char kMagic[] = "bagnold checkpoint\n";

// FNV-1a, 64 bit.
class Checksum {
 public:
  void add(const void* data, std::size_t bytes) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t k = 0; k < bytes; ++k) hash_ = (hash_ ^ p[k]) * 1099511628211ULL;
  }
  std::uint64_t value() const { return hash_; }

 private:
  std::uint64_t hash_ = 14695981039346656037ULL;
};

// Size and checksum of everything after the header; false on a read error.
bool body_digest(int fd, std::uint64_t& bytes, std::uint64_t& hash) {
  Checksum c;
  std::vector<char> buffer(1 << 16);
  bytes = kHeaderBytes;
  for (off_t at = kHeaderBytes;;) {
    const ssize_t got = ::pread(fd, buffer.data(), buffer.size(), at);
    if (got < 0) return false;
    if (got == 0) break;
    c.add(buffer.data(), static_cast<std::size_t>(got));
    at += got;
    bytes += static_cast<std::uint64_t>(got);
  }
  hash = c.value();
  return true;
}

std::string header_text(std::int64_t version, std::uint64_t bytes, std::uint64_t hash) {
  char text[kHeaderBytes] = {};
  std::snprintf(text, sizeof text, "%sformat %lld\nbytes %llu\nfnv1a64 %016llx\n", kMagic,
                static_cast<long long>(version), static_cast<unsigned long long>(bytes),
                static_cast<unsigned long long>(hash));
  return std::string(text, sizeof text);
}

// Whether the first 64 KiB hold "bagnold checkpoint" (the format attribute of every version), read
// as bytes: HDF5 is not asked to parse a file we have not verified.
bool mentions_magic(int fd) {
  std::vector<char> head(1 << 16);
  const ssize_t got = ::pread(fd, head.data(), head.size(), 0);
  if (got <= 0) return false;
  const std::string_view bytes(head.data(), static_cast<std::size_t>(got));
  return bytes.find(std::string_view(kMagic, sizeof kMagic - 2)) != std::string_view::npos;
}

// Refuses a file whose header is missing, from another format, or disagrees with its body.
void verify_header(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY);
  if (fd < 0) throw BadCheckpoint(path + ": cannot open (" + std::strerror(errno) + ")");
  struct Closer {
    int fd;
    ~Closer() { ::close(fd); }
  } closer{fd};
  char text[kHeaderBytes + 1] = {};
  const ssize_t got = ::pread(fd, text, kHeaderBytes, 0);
  if (got < 0) throw BadCheckpoint(path + ": cannot read (" + std::strerror(errno) + ")");
  if (std::strncmp(text, "\x89HDF", 4) == 0) {
    // HDF5 without our header: a version 1 checkpoint (no user block) carries its root attribute
    // format = "bagnold checkpoint" near the start; any other HDF5 file is someone else's.
    if (!mentions_magic(fd))
      throw BadCheckpoint(path + ": not a bagnold checkpoint (an HDF5 file without bagnold's header)");
    throw BadCheckpoint(path + ": checkpoint format version 1, this bagnold reads versions " +
                        std::to_string(kOldestCheckpointFormat) + " to " + std::to_string(kCheckpointFormat));
  }
  if (got < static_cast<ssize_t>(sizeof kMagic - 1) || std::strncmp(text, kMagic, sizeof kMagic - 1) != 0)
    throw BadCheckpoint(path + ": not a bagnold checkpoint");
  long long version = -1;
  unsigned long long bytes = 0, hash = 0;
  const char* fields = text + sizeof kMagic - 1;
  if (std::sscanf(fields, "format %lld", &version) != 1)
    throw BadCheckpoint(path + ": damaged checkpoint (header)");
  if (version < kOldestCheckpointFormat || version > kCheckpointFormat)
    throw BadCheckpoint(path + ": checkpoint format version " + std::to_string(version) +
                        ", this bagnold reads versions " + std::to_string(kOldestCheckpointFormat) + " to " +
                        std::to_string(kCheckpointFormat));
  // Parsed, then compared byte for byte with the header those values give: nothing else passes.
  if (std::sscanf(fields, "format %*d\nbytes %llu\nfnv1a64 %llx", &bytes, &hash) != 2 ||
      header_text(version, bytes, hash) != std::string(text, kHeaderBytes))
    throw BadCheckpoint(path + ": damaged checkpoint (header)");
  std::uint64_t actual_bytes = 0, actual_hash = 0;
  if (!body_digest(fd, actual_bytes, actual_hash)) throw BadCheckpoint(path + ": cannot read");
  if (actual_bytes != bytes)
    throw BadCheckpoint(path + ": truncated or damaged checkpoint (" + std::to_string(actual_bytes) +
                        " bytes, the header says " + std::to_string(bytes) + ")");
  if (actual_hash != hash) throw BadCheckpoint(path + ": checksum mismatch (the file is damaged)");
}

// Writes the header of a closed file; false on failure.
bool seal(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDWR);
  if (fd < 0) return false;
  std::uint64_t bytes = 0, hash = 0;
  bool ok = body_digest(fd, bytes, hash);
  const std::string header = header_text(kCheckpointFormat, bytes, hash);
  ok = ok && ::pwrite(fd, header.data(), header.size(), 0) == static_cast<ssize_t>(header.size());
  ok = ::fsync(fd) == 0 && ok;  // the data must be on disk before the rename makes it the checkpoint
  ::close(fd);
  return ok;
}

template <class T>
bool write_array(hid_t group, const std::string& name, const std::vector<T>& v, hid_t type, std::size_t columns) {
  const hsize_t n = v.size();
  const bool rows = columns > 1 && n % columns == 0;
  const hsize_t dims[2] = {rows ? n / columns : n, columns};
  Handle space(H5Screate_simple(rows ? 2 : 1, dims, nullptr), H5Sclose);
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
  // Stored uncompressed: a dataset claiming more values than its storage holds is damaged, and
  // must not make us allocate what it claims.
  if (n < 0 || H5Dget_storage_size(set.get()) < static_cast<hsize_t>(n) * sizeof(T))
    throw BadCheckpoint(path + ": damaged checkpoint (dataset " + name + " unreadable)");
  std::vector<T> v(static_cast<std::size_t>(n));
  if (n > 0 && H5Dread(set.get(), type, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()) < 0)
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

[[noreturn]] void fail_write(const std::string& path, int error, const std::string& what) {
  const std::string tmp = path + ".tmp";
  const std::string kept = std::filesystem::exists(path) ? "; the previous checkpoint is kept" : "";
  std::string line = error == ENOSPC || error == EDQUOT || disk_full(tmp)
                         ? "disk full writing " + tmp
                         : path + ": cannot write checkpoint (" + what + ")";
  std::remove(tmp.c_str());
  throw std::runtime_error(line + kept);
}

// The checkpoint as bytes, header included: built by HDF5's core driver in memory, without a
// backing store. HDF5 never writes to the disk itself: a flush that fails on a full disk leaves it
// a half-closed file, which it closes again at exit and crashes on.
std::vector<char> checkpoint_image(const CheckpointData& data) {
  Handle create(H5Pcreate(H5P_FILE_CREATE), H5Pclose);
  H5Pset_userblock(create.get(), kHeaderBytes);
  Handle access(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
  H5Pset_fapl_core(access.get(), 1 << 20, false);
  Handle h5(H5Fcreate("checkpoint (in memory)", H5F_ACC_TRUNC, create.get(), access.get()), H5Fclose);
  bool ok = h5.ok() && write_string_attribute(h5.get(), "format", "bagnold checkpoint") &&
            write_string_attribute(h5.get(), "format_version", std::to_string(kCheckpointFormat));
  {
    Handle attrs(H5Gcreate2(h5.get(), "attributes", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose);
    for (const auto& [k, v] : data.attributes) ok = ok && write_string_attribute(attrs.get(), k, v);
    Handle reals(H5Gcreate2(h5.get(), "reals", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose);
    auto columns = [&](const std::string& name) {
      const auto it = data.columns.find(name);
      return it == data.columns.end() ? std::size_t{1} : it->second;
    };
    for (const auto& [k, v] : data.reals) ok = ok && write_array(reals.get(), k, v, H5T_NATIVE_DOUBLE, columns(k));
    Handle ints(H5Gcreate2(h5.get(), "integers", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose);
    for (const auto& [k, v] : data.integers) ok = ok && write_array(ints.get(), k, v, H5T_NATIVE_UINT64, columns(k));
  }
  ok = ok && H5Fflush(h5.get(), H5F_SCOPE_GLOBAL) >= 0;
  // The image starts at the superblock: the user block it reserves is ours to put in front.
  const ssize_t size = ok ? H5Fget_file_image(h5.get(), nullptr, 0) : -1;
  std::vector<char> bytes(kHeaderBytes + static_cast<std::size_t>(std::max<ssize_t>(size, 0)));
  if (size <= 0 || H5Fget_file_image(h5.get(), bytes.data() + kHeaderBytes, static_cast<std::size_t>(size)) != size)
    throw std::runtime_error("cannot build the checkpoint in memory (HDF5 failed)");
  Checksum body;
  body.add(bytes.data() + kHeaderBytes, bytes.size() - kHeaderBytes);
  const std::string header = header_text(kCheckpointFormat, bytes.size(), body.value());
  std::memcpy(bytes.data(), header.data(), header.size());
  return bytes;
}

}  // namespace

void write_checkpoint(const std::string& path, const CheckpointData& data) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  const std::vector<char> bytes = checkpoint_image(data);
  const std::string tmp = path + ".tmp";
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd < 0) fail_write(path, errno, std::string("cannot create ") + tmp + ": " + std::strerror(errno));
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t put = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (put < 0 && errno == EINTR) continue;
    if (put <= 0) break;
    done += static_cast<std::size_t>(put);
  }
  // The data must be on disk before the rename makes it the checkpoint.
  const bool ok = done == bytes.size() && ::fsync(fd) == 0;
  const int error = errno;
  ::close(fd);
  if (!ok) fail_write(path, error, std::strerror(error));
  if (std::rename(tmp.c_str(), path.c_str()) != 0) fail_write(path, errno, std::strerror(errno));
}

bool seal_checkpoint(const std::string& path) { return seal(path); }

namespace {

// The verified file's attributes, and its arrays where `arrays`.
CheckpointData read(const std::string& path, bool arrays) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  if (!std::filesystem::exists(path)) throw BadCheckpoint(path + ": no such checkpoint");
  if (!std::filesystem::is_regular_file(path)) throw BadCheckpoint(path + ": not a file");
  verify_header(path);
  Handle h5(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
  if (!h5.ok()) throw BadCheckpoint(path + ": cannot open (truncated or damaged)");
  if (read_string_attribute(h5.get(), "format", path) != "bagnold checkpoint")
    throw BadCheckpoint(path + ": not a bagnold checkpoint");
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
    if (!arrays) return data;
    for (const auto& name : member_names(reals.get()))
      data.reals[name] = read_array<double>(reals.get(), name, H5T_NATIVE_DOUBLE, path);
    for (const auto& name : member_names(ints.get()))
      data.integers[name] = read_array<std::uint64_t>(ints.get(), name, H5T_NATIVE_UINT64, path);
  }
  return data;
}

}  // namespace

CheckpointData read_checkpoint(const std::string& path) { return read(path, true); }

CheckpointData read_checkpoint_attributes(const std::string& path) { return read(path, false); }

}  // namespace bagnold::io
