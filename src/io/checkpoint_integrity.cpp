// SPDX-License-Identifier: MIT
#include "checkpoint_integrity.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string_view>

#include "bagnold/io/checkpoint_file.hpp"

namespace bagnold::io {

namespace {

constexpr char kMagic[] = "bagnold checkpoint\n";

struct Closer {
  int fd;
  ~Closer() {
    if (fd >= 0) ::close(fd);
  }
};

bool read_exactly(int fd, void* into, std::size_t bytes, std::uint64_t at) {
  auto* p = static_cast<char*>(into);
  while (bytes > 0) {
    const ssize_t got = ::pread(fd, p, bytes, static_cast<off_t>(at));
    if (got < 0 && errno == EINTR) continue;
    if (got <= 0) return false;
    p += got;
    at += static_cast<std::uint64_t>(got);
    bytes -= static_cast<std::size_t>(got);
  }
  return true;
}

bool write_exactly(int fd, const void* from, std::size_t bytes, std::uint64_t at) {
  const auto* p = static_cast<const char*>(from);
  while (bytes > 0) {
    const ssize_t put = ::pwrite(fd, p, bytes, static_cast<off_t>(at));
    if (put < 0 && errno == EINTR) continue;
    if (put <= 0) return false;
    p += put;
    at += static_cast<std::uint64_t>(put);
    bytes -= static_cast<std::size_t>(put);
  }
  return true;
}

// Formats 2 and 3: size and hash of everything after the header; false on a read error.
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

std::string legacy_header_text(long long version, std::uint64_t bytes, std::uint64_t hash) {
  char text[kHeaderBytes] = {};
  std::snprintf(text, sizeof text, "%sformat %lld\nbytes %llu\nfnv1a64 %016llx\n", kMagic, version,
                static_cast<unsigned long long>(bytes), static_cast<unsigned long long>(hash));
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

std::string versions_read() {
  return "this bagnold reads versions " + std::to_string(kOldestCheckpointFormat) + " to " +
         std::to_string(kCheckpointFormat);
}

// This rank's verdict on the file ("" if it found nothing wrong).
std::string local_verdict(const std::string& path, const Group& group, long long& version) {
  if (!std::filesystem::exists(path)) return path + ": no such checkpoint";
  if (!std::filesystem::is_regular_file(path)) return path + ": not a file";
  const int fd = ::open(path.c_str(), O_RDONLY);
  if (fd < 0) return path + ": cannot open (" + std::strerror(errno) + ")";
  const Closer closer{fd};
  char text[kHeaderBytes + 1] = {};
  const ssize_t got = ::pread(fd, text, kHeaderBytes, 0);
  if (got < 0) return path + ": cannot read (" + std::strerror(errno) + ")";
  if (std::strncmp(text, "\x89HDF", 4) == 0) {
    // HDF5 without our header: a version 1 checkpoint (no user block) carries its root attribute
    // format = "bagnold checkpoint" near the start; any other HDF5 file is someone else's.
    if (!mentions_magic(fd)) return path + ": not a bagnold checkpoint (an HDF5 file without bagnold's header)";
    return path + ": checkpoint format version 1, " + versions_read();
  }
  if (got < static_cast<ssize_t>(sizeof kMagic - 1) || std::strncmp(text, kMagic, sizeof kMagic - 1) != 0)
    return path + ": not a bagnold checkpoint";
  const char* fields = text + sizeof kMagic - 1;
  if (std::sscanf(fields, "format %lld", &version) != 1) return path + ": damaged checkpoint (header)";
  if (version < kOldestCheckpointFormat || version > kCheckpointFormat)
    return path + ": checkpoint format version " + std::to_string(version) + ", " + versions_read();
  const std::string header(text, kHeaderBytes);
  const auto size = static_cast<std::uint64_t>(std::filesystem::file_size(path));
  if (version < 4) {
    unsigned long long bytes = 0, hash = 0;
    // Parsed, then compared byte for byte with the header those values give: nothing else passes.
    if (std::sscanf(fields, "format %*d\nbytes %llu\nfnv1a64 %llx", &bytes, &hash) != 2 ||
        legacy_header_text(version, bytes, hash) != header)
      return path + ": damaged checkpoint (header)";
    if (size != bytes)
      return path + ": truncated or damaged checkpoint (" + std::to_string(size) + " bytes, the header says " +
             std::to_string(bytes) + ")";
    if (group.rank() != 0) return {};  // one hash over the whole body: one rank computes it
    std::uint64_t actual_bytes = 0, actual_hash = 0;
    if (!body_digest(fd, actual_bytes, actual_hash)) return path + ": cannot read";
    if (actual_bytes != bytes) return path + ": truncated or damaged checkpoint (changed while read)";
    if (actual_hash != hash) return path + ": checksum mismatch (the file is damaged)";
    return {};
  }
  unsigned long long bytes = 0, end = 0, block = 0, hash = 0;
  if (std::sscanf(fields, "format %*d\nbytes %llu\nhdf5_end %llu\nblock_bytes %llu\ntable_fnv1a64 %llx", &bytes, &end,
                  &block, &hash) != 4 ||
      header_text(bytes, end, block, hash) != header || block == 0 || end < kHeaderBytes)
    return path + ": damaged checkpoint (header)";
  const std::uint64_t blocks = block_count(end, block);
  if (bytes / 8 < blocks || end != bytes - 8 * blocks) return path + ": damaged checkpoint (header)";
  if (size != bytes)
    return path + ": truncated or damaged checkpoint (" + std::to_string(size) + " bytes, the header says " +
           std::to_string(bytes) + ")";
  std::vector<std::uint64_t> table(blocks);
  std::vector<unsigned char> raw(8 * blocks);
  if (!read_exactly(fd, raw.data(), raw.size(), end)) return path + ": cannot read";
  for (std::uint64_t k = 0; k < blocks; ++k)
    for (int b = 7; b >= 0; --b) table[k] = (table[k] << 8) | raw[8 * k + static_cast<std::uint64_t>(b)];
  if (table_hash(end, block, table) != hash) return path + ": checksum mismatch (the block table is damaged)";
  const BlockShare share = block_share(blocks, group.rank(), group.size());
  std::vector<std::uint64_t> mine;
  if (!hash_blocks(fd, end, block, share, mine)) return path + ": cannot read";
  for (std::uint64_t k = share.first; k < share.end; ++k)
    if (mine[k - share.first] != table[k])
      return path + ": checksum mismatch in block " + std::to_string(k) + " of " + std::to_string(blocks) +
             " (bytes from " + std::to_string(kHeaderBytes + k * block) + "; the file is damaged)";
  return {};
}

}  // namespace

bool hash_blocks(int fd, std::uint64_t hdf5_end, std::uint64_t block_bytes, BlockShare share,
                 std::vector<std::uint64_t>& hashes) {
  hashes.clear();
  std::vector<char> buffer(static_cast<std::size_t>(std::min<std::uint64_t>(block_bytes, 1 << 20)));
  for (std::uint64_t k = share.first; k < share.end; ++k) {
    const std::uint64_t from = kHeaderBytes + k * block_bytes, to = std::min(hdf5_end, from + block_bytes);
    Checksum c;
    for (std::uint64_t at = from; at < to;) {
      const std::size_t n = static_cast<std::size_t>(std::min<std::uint64_t>(buffer.size(), to - at));
      if (!read_exactly(fd, buffer.data(), n, at)) return false;
      c.add(buffer.data(), n);
      at += n;
    }
    hashes.push_back(c.value());
  }
  return true;
}

std::uint64_t table_hash(std::uint64_t hdf5_end, std::uint64_t block_bytes, const std::vector<std::uint64_t>& table) {
  Checksum c;
  c.add_word(hdf5_end);
  c.add_word(block_bytes);
  for (const std::uint64_t h : table) c.add_word(h);
  return c.value();
}

std::string header_text(std::uint64_t bytes, std::uint64_t hdf5_end, std::uint64_t block_bytes,
                        std::uint64_t table_hash) {
  char text[kHeaderBytes] = {};
  std::snprintf(text, sizeof text, "%sformat 4\nbytes %llu\nhdf5_end %llu\nblock_bytes %llu\ntable_fnv1a64 %016llx\n",
                kMagic, static_cast<unsigned long long>(bytes), static_cast<unsigned long long>(hdf5_end),
                static_cast<unsigned long long>(block_bytes), static_cast<unsigned long long>(table_hash));
  return std::string(text, sizeof text);
}

bool write_table_and_header(int fd, std::uint64_t hdf5_end, std::uint64_t block_bytes,
                            const std::vector<std::uint64_t>& table) {
  std::vector<unsigned char> raw(8 * table.size());
  for (std::size_t k = 0; k < table.size(); ++k)
    for (int b = 0; b < 8; ++b) raw[8 * k + static_cast<std::size_t>(b)] = static_cast<unsigned char>(table[k] >> (8 * b));
  const std::uint64_t bytes = hdf5_end + raw.size();
  const std::string header = header_text(bytes, hdf5_end, block_bytes, table_hash(hdf5_end, block_bytes, table));
  // The file ends with the table: nothing of a longer earlier file stays behind it.
  return write_exactly(fd, raw.data(), raw.size(), hdf5_end) && ::ftruncate(fd, static_cast<off_t>(bytes)) == 0 &&
         write_exactly(fd, header.data(), header.size(), 0);
}

int verify_checkpoint(const std::string& path, const Group& group) {
  std::string verdict;
  long long version = -1;
  try {
    verdict = local_verdict(path, group, version);
  } catch (const std::exception& e) {  // std::filesystem on a file that went away meanwhile
    verdict = path + ": cannot read (" + e.what() + ")";
  }
  verdict = group.agree(verdict);
  if (!verdict.empty()) throw BadCheckpoint(verdict);
  return static_cast<int>(version);
}

}  // namespace bagnold::io
