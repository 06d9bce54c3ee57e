// SPDX-License-Identifier: MIT
// How a failed write is told to the user (not a public header): a full disk is named as such,
// whichever layer (stdio, HDF5, MPI-IO) saw it, since that is what the user can act on.
#pragma once

#include <sys/statvfs.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <string>

namespace bagnold::io {

// Whether the file system holding `path` (or its folder) has no block left for us. HDF5 and MPI-IO
// report a failed write without errno; the free space tells a full disk from other failures.
inline bool disk_full(const std::string& path) {
  std::filesystem::path folder = std::filesystem::path(path).parent_path();
  if (folder.empty()) folder = ".";
  struct statvfs fs {};
  return ::statvfs(folder.c_str(), &fs) == 0 && fs.f_bavail * fs.f_frsize < (64u << 10);
}

// "disk full writing PATH" for ENOSPC and EDQUOT (or no space left), else "PATH: cannot write (why)".
inline std::string write_failure(const std::string& path, int error, const std::string& what = {}) {
  if (error == ENOSPC || error == EDQUOT || disk_full(path)) return "disk full writing " + path;
  const std::string why = !what.empty() ? what : error != 0 ? std::strerror(error) : "I/O error";
  return path + ": cannot write (" + why + ")";
}

}  // namespace bagnold::io
