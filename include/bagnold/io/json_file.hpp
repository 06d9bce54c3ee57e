// SPDX-License-Identifier: MIT
// JSON output (summary.json), written atomically: a reader never sees half a file.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace bagnold::io {

// Writes to path + ".tmp", flushes, renames over path. Throws std::runtime_error on failure.
void write_json_atomic(const std::string& path, const nlohmann::json& value);

}  // namespace bagnold::io
