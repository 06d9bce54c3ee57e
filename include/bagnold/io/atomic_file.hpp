// SPDX-License-Identifier: MIT
// Whole-file writes that a reader (or a crash) never sees half done: the bytes go to PATH.tmp,
// are flushed to disk, and the temporary is renamed over PATH.
#pragma once

#include <string>
#include <string_view>

namespace bagnold::io {

// Throws std::runtime_error with one line: "disk full writing PATH.tmp" when the disk is full,
// "PATH: cannot write (why)" otherwise; PATH is then untouched and no temporary is left.
void write_file_atomic(const std::string& path, std::string_view bytes);

// Renames a finished temporary over its final name, with the same messages.
void rename_into_place(const std::string& tmp, const std::string& path);

}  // namespace bagnold::io
