// SPDX-License-Identifier: MIT
#include "version.hpp"

#include <CLI/Version.hpp>
#include <Eigen/Core>
#include <hdf5.h>
#include <metis.h>
#include <mpi.h>
#include <spdlog/fmt/fmt.h>
#include <spdlog/version.h>
#include <toml++/toml.h>

#include "bagnold/dem/pair_loop.hpp"
#include "bagnold/version.hpp"

namespace bagnold::app {

namespace {
std::string kernel_names() {
  std::string names;
  for (const dem::Kernel& k : dem::kernels()) names += (names.empty() ? "" : ", ") + std::string(k.name);
  return names;
}
}  // namespace

std::string version_text() {
  char mpi[MPI_MAX_LIBRARY_VERSION_STRING];
  int len = 0;
  MPI_Get_library_version(mpi, &len);
  std::string mpi_line(mpi, static_cast<std::size_t>(len));
  mpi_line = mpi_line.substr(0, mpi_line.find_first_of(",\n"));
  unsigned h5_major = 0, h5_minor = 0, h5_release = 0;
  H5get_libversion(&h5_major, &h5_minor, &h5_release);
  return fmt::format(
      "bagnold {}\n"
      "  MPI      {}\n"
      "  HDF5     {}.{}.{} (parallel)\n"
      "  METIS    {}.{}.{}\n"
      "  Eigen    {}.{}.{}\n"
      "  toml++   {}.{}.{}\n"
      "  CLI11    {}\n"
      "  spdlog   {}.{}.{}\n"
      "  compiler {} {}\n"
      "  kernels  {} (the pair loop's; BAGNOLD_KERNEL=NAME chooses one, else the fastest the CPU runs)\n",
      kVersion, mpi_line, h5_major, h5_minor, h5_release, METIS_VER_MAJOR, METIS_VER_MINOR,
      METIS_VER_SUBMINOR, EIGEN_WORLD_VERSION, EIGEN_MAJOR_VERSION, EIGEN_MINOR_VERSION,
      TOML_LIB_MAJOR, TOML_LIB_MINOR, TOML_LIB_PATCH, CLI11_VERSION, SPDLOG_VER_MAJOR,
      SPDLOG_VER_MINOR, SPDLOG_VER_PATCH,
#if defined(__clang__)
      "clang",
#else
      "g++",
#endif
      __VERSION__, kernel_names());
}

}  // namespace bagnold::app
