// SPDX-License-Identifier: MIT
#include "bagnold/io/json_file.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <stdexcept>

namespace bagnold::io {

void write_json_atomic(const std::string& path, const nlohmann::json& value) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::trunc);
    out << value.dump(2) << '\n';
    out.flush();
    if (!out) throw std::runtime_error(path + ": cannot write (" + std::strerror(errno) + ")");
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0)
    throw std::runtime_error(path + ": cannot rename into place (" + std::strerror(errno) + ")");
}

}  // namespace bagnold::io
