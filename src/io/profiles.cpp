// SPDX-License-Identifier: MIT
#include "bagnold/io/profiles.hpp"

#include <cerrno>
#include <cstdio>
#include <stdexcept>

#include "bagnold/io/atomic_file.hpp"
#include "hdf5_handle.hpp"
#include "write_error.hpp"

namespace bagnold::io {

namespace {

void check(bool ok, const std::string& path, const std::string& what) {
  if (ok) return;
  std::remove(path.c_str());  // the temporary: the profiles in place stay as they were
  if (disk_full(path)) throw std::runtime_error(write_failure(path, ENOSPC));
  throw std::runtime_error(path + ": cannot write profiles (" + what + ")");
}

void write_string_attribute(hid_t object, const std::string& name, const std::string& value,
                            const std::string& path) {
  check(io::write_string_attribute(object, name, value), path, "attribute " + name);
}

}  // namespace

void write_profiles(const std::string& path, const ProfileFile& file, MPI_Comm comm) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  int parallel = 0, rank = 0;
  MPI_Initialized(&parallel);
  if (parallel) MPI_Comm_rank(comm, &rank);
  // Written whole into a temporary, renamed over path once closed: a reader, or a run stopped
  // while writing, never meets half a file. No creation times: the same profiles give the same
  // bytes (a restarted run is compared with an uninterrupted one byte for byte).
  const std::string tmp = path + ".tmp";
  {
    Handle fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
    if (parallel) H5Pset_fapl_mpio(fapl.get(), comm, MPI_INFO_NULL);
    Handle h5(H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl.get()), H5Fclose);
    check(h5.get() >= 0, tmp, "create");
    for (const auto& [name, value] : file.attributes) write_string_attribute(h5.get(), name, value, tmp);
    for (const auto& [name, values] : file.numbers)
      check(write_number_attribute(h5.get(), name, values), tmp, "attribute " + name);

    Handle lcpl(H5Pcreate(H5P_LINK_CREATE), H5Pclose);
    H5Pset_create_intermediate_group(lcpl.get(), 1);
    Handle dcpl(H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
    H5Pset_obj_track_times(dcpl.get(), false);
    Handle dxpl(H5Pcreate(H5P_DATASET_XFER), H5Pclose);
    if (parallel) H5Pset_dxpl_mpio(dxpl.get(), H5FD_MPIO_COLLECTIVE);
    for (const Dataset& d : file.datasets) {
      std::vector<hsize_t> dims(d.shape.begin(), d.shape.end());
      hsize_t size = 1;
      for (hsize_t n : dims) size *= n;
      check(size == d.values.size() && !dims.empty(), tmp, d.name + ": shape does not match values");
      Handle space(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr), H5Sclose);
      Handle set(H5Dcreate2(h5.get(), d.name.c_str(), H5T_NATIVE_DOUBLE, space.get(), lcpl.get(), dcpl.get(),
                            H5P_DEFAULT), H5Dclose);
      check(set.get() >= 0, tmp, "dataset " + d.name);
      // Collective write; ranks other than 0 contribute an empty selection.
      Handle memory(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr), H5Sclose);
      if (rank != 0) {
        H5Sselect_none(memory.get());
        H5Sselect_none(space.get());
      }
      check(H5Dwrite(set.get(), H5T_NATIVE_DOUBLE, memory.get(), space.get(), dxpl.get(), d.values.data()) >= 0,
            tmp, "dataset " + d.name);
      if (!d.description.empty()) write_string_attribute(set.get(), "description", d.description, tmp);
    }
    check(H5Fflush(h5.get(), H5F_SCOPE_GLOBAL) >= 0, tmp, "flush");
  }
  if (parallel) MPI_Barrier(comm);  // every rank's part is in the file before it takes the name
  if (rank == 0) rename_into_place(tmp, path);
}

}  // namespace bagnold::io
