// SPDX-License-Identifier: MIT
#include "bagnold/io/snapshot_file.hpp"

#include <algorithm>
#include <charconv>
#include <filesystem>
#include <sstream>
#include <map>
#include <stdexcept>

#include "bagnold/io/atomic_file.hpp"
#include "hdf5_handle.hpp"
#include "write_error.hpp"

namespace bagnold::io {

namespace {

void check(bool ok, const std::string& path, const std::string& what) {
  if (!ok && disk_full(path)) throw std::runtime_error(write_failure(path, ENOSPC));
  if (!ok) throw std::runtime_error(path + ": cannot write snapshot (" + what + ")");
}

// Writes rows `rows` (one per local particle, `width` values each) of a total x width dataset.
template <class T>
void write_rows(hid_t group, const std::string& name, hid_t type, std::uint64_t total, std::size_t width,
                const std::vector<std::uint64_t>& rows, const std::vector<T>& values, hid_t dxpl,
                const std::string& path) {
  const hsize_t dims[2] = {total, width};
  const int rank = width == 1 ? 1 : 2;
  Handle file_space(H5Screate_simple(rank, dims, nullptr), H5Sclose);
  Handle set(H5Dcreate2(group, name.c_str(), type, file_space.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
             H5Dclose);
  check(set.ok(), path, "dataset " + name);
  std::vector<hsize_t> coords;
  coords.reserve(rows.size() * width * rank);
  for (std::uint64_t row : rows)
    for (std::size_t c = 0; c < width; ++c) {
      coords.push_back(row);
      if (rank == 2) coords.push_back(c);
    }
  const hsize_t count = rows.size() * width;
  Handle memory(H5Screate_simple(1, &count, nullptr), H5Sclose);
  if (count == 0) {
    H5Sselect_none(file_space.get());
    H5Sselect_none(memory.get());
  } else {
    check(H5Sselect_elements(file_space.get(), H5S_SELECT_SET, count, coords.data()) >= 0, path, name);
  }
  check(H5Dwrite(set.get(), type, memory.get(), file_space.get(), dxpl, values.data()) >= 0, path, name);
}

std::vector<std::int64_t> steps_in(hid_t snapshots) {
  std::vector<std::int64_t> steps;
  H5Literate(snapshots, H5_INDEX_NAME, H5_ITER_INC, nullptr,
             [](hid_t, const char* name, const H5L_info_t*, void* out) -> herr_t {
               static_cast<std::vector<std::int64_t>*>(out)->push_back(std::stoll(name));
               return 0;
             },
             &steps);
  std::sort(steps.begin(), steps.end());
  return steps;
}

double read_time(hid_t snapshots, std::int64_t step) {
  Handle group(H5Gopen2(snapshots, std::to_string(step).c_str(), H5P_DEFAULT), H5Gclose);
  Handle attr(H5Aopen(group.get(), "time", H5P_DEFAULT), H5Aclose);
  double time = 0.0;
  H5Aread(attr.get(), H5T_NATIVE_DOUBLE, &time);
  return time;
}

std::uint64_t read_rows(hid_t snapshots, std::int64_t step) {
  Handle set(H5Dopen2(snapshots, (std::to_string(step) + "/id").c_str(), H5P_DEFAULT), H5Dclose);
  Handle space(H5Dget_space(set.get()), H5Sclose);
  return static_cast<std::uint64_t>(H5Sget_simple_extent_npoints(space.get()));
}

// The shortest text that reads back as the same double: a time in the XDMF file is the time of
// its snapshot, not one rounded to an ostream's 6 digits.
std::string exact(double value) {
  char text[32];
  const auto end = std::to_chars(text, text + sizeof text, value).ptr;
  return {text, end};
}

// Replaces an attribute of the root group (a file appended to already has it).
void replace_attribute(hid_t file, const std::string& name) {
  if (H5Aexists(file, name.c_str()) > 0) H5Adelete(file, name.c_str());
}

// XDMF 3 temporal collection: one Polyvertex grid per step, data items pointing into the HDF5 file.
void write_xdmf(const std::string& xmf_path, const std::string& h5_name,
                const std::vector<std::pair<std::int64_t, std::pair<double, std::uint64_t>>>& frames) {
  std::ostringstream out;
  {
    out << "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n <Domain>\n"
        << "  <Grid Name=\"particles\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
    for (const auto& [step, info] : frames) {
      const auto [time, n] = info;
      const std::string where = h5_name + ":/snapshots/" + std::to_string(step) + "/";
      auto item = [&](const std::string& name, const std::string& dims, const char* type, int precision) {
        return "     <DataItem Dimensions=\"" + dims + "\" NumberType=\"" + type + "\" Precision=\"" +
               std::to_string(precision) + "\" Format=\"HDF\">" + where + name + "</DataItem>\n";
      };
      const std::string n1 = std::to_string(n), n3 = n1 + " 3";
      out << "   <Grid Name=\"step " << step << "\" GridType=\"Uniform\">\n"
          << "    <Time Value=\"" << exact(time) << "\"/>\n"
          << "    <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << n << "\"/>\n"
          << "    <Geometry GeometryType=\"XYZ\">\n" << item("position", n3, "Float", 8) << "    </Geometry>\n";
      for (const char* v : {"velocity", "spin"})
        out << "    <Attribute Name=\"" << v << "\" AttributeType=\"Vector\" Center=\"Node\">\n"
            << item(v, n3, "Float", 8) << "    </Attribute>\n";
      out << "    <Attribute Name=\"id\" AttributeType=\"Scalar\" Center=\"Node\">\n"
          << item("id", n1, "UInt", 8) << "    </Attribute>\n"
          << "    <Attribute Name=\"frozen\" AttributeType=\"Scalar\" Center=\"Node\">\n"
          << item("frozen", n1, "UChar", 1) << "    </Attribute>\n"
          << "    <Attribute Name=\"diameter\" AttributeType=\"Scalar\" Center=\"Node\">\n"
          << item("diameter", n1, "Float", 8) << "    </Attribute>\n   </Grid>\n";
    }
    out << "  </Grid>\n </Domain>\n</Xdmf>\n";
  }
  write_file_atomic(xmf_path, out.str());
}

}  // namespace

void append_snapshot(const std::string& h5_path, const std::string& xmf_path, const SnapshotFrame& frame,
                     MPI_Comm comm) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  int parallel = 0, rank = 0;
  MPI_Initialized(&parallel);
  if (parallel) MPI_Comm_rank(comm, &rank);
  std::vector<std::pair<std::int64_t, std::pair<double, std::uint64_t>>> frames;
  {
    Handle fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
    if (parallel) H5Pset_fapl_mpio(fapl.get(), comm, MPI_INFO_NULL);
    const bool exists = std::filesystem::exists(h5_path);
    Handle h5(exists ? H5Fopen(h5_path.c_str(), H5F_ACC_RDWR, fapl.get())
                     : H5Fcreate(h5_path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl.get()),
              H5Fclose);
    check(h5.ok(), h5_path, exists ? "open" : "create");
    Handle snapshots(exists ? H5Gopen2(h5.get(), "snapshots", H5P_DEFAULT)
                            : H5Gcreate2(h5.get(), "snapshots", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                     H5Gclose);
    check(snapshots.ok(), h5_path, "group /snapshots");
    for (const auto& [key, value] : frame.attributes) {
      replace_attribute(h5.get(), key);
      check(write_string_attribute(h5.get(), key, value), h5_path, "attribute " + key);
    }
    for (const auto& [key, values] : frame.numbers) {
      replace_attribute(h5.get(), key);
      check(write_number_attribute(h5.get(), key, values), h5_path, "attribute " + key);
    }
    const std::string name = std::to_string(frame.step);
    if (H5Lexists(snapshots.get(), name.c_str(), H5P_DEFAULT) > 0) H5Ldelete(snapshots.get(), name.c_str(), H5P_DEFAULT);
    Handle group(H5Gcreate2(snapshots.get(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose);
    check(group.ok(), h5_path, "group /snapshots/" + name);
    {
      Handle space(H5Screate(H5S_SCALAR), H5Sclose);
      Handle attr(H5Acreate2(group.get(), "time", H5T_NATIVE_DOUBLE, space.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
      check(attr.ok() && H5Awrite(attr.get(), H5T_NATIVE_DOUBLE, &frame.time) >= 0, h5_path, "time");
    }
    Handle dxpl(H5Pcreate(H5P_DATASET_XFER), H5Pclose);
    if (parallel) H5Pset_dxpl_mpio(dxpl.get(), H5FD_MPIO_COLLECTIVE);
    const std::vector<double> diameter(frame.id.size(), frame.diameter);
    write_rows(group.get(), "id", H5T_NATIVE_UINT64, frame.total, 1, frame.id, frame.id, dxpl.get(), h5_path);
    write_rows(group.get(), "position", H5T_NATIVE_DOUBLE, frame.total, 3, frame.id, frame.position, dxpl.get(), h5_path);
    write_rows(group.get(), "velocity", H5T_NATIVE_DOUBLE, frame.total, 3, frame.id, frame.velocity, dxpl.get(), h5_path);
    write_rows(group.get(), "spin", H5T_NATIVE_DOUBLE, frame.total, 3, frame.id, frame.spin, dxpl.get(), h5_path);
    write_rows(group.get(), "frozen", H5T_NATIVE_UINT8, frame.total, 1, frame.id, frame.frozen, dxpl.get(), h5_path);
    write_rows(group.get(), "diameter", H5T_NATIVE_DOUBLE, frame.total, 1, frame.id, diameter, dxpl.get(), h5_path);
    if (rank == 0)
      for (std::int64_t step : steps_in(snapshots.get()))
        frames.push_back({step, {read_time(snapshots.get(), step), read_rows(snapshots.get(), step)}});
  }
  if (rank == 0) write_xdmf(xmf_path, std::filesystem::path(h5_path).filename().string(), frames);
}

}  // namespace bagnold::io
