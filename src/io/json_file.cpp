// SPDX-License-Identifier: MIT
#include "bagnold/io/json_file.hpp"

#include "bagnold/io/atomic_file.hpp"

namespace bagnold::io {

void write_json_atomic(const std::string& path, const nlohmann::json& value) {
  write_file_atomic(path, value.dump(2) + '\n');
}

}  // namespace bagnold::io
