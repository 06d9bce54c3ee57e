// SPDX-License-Identifier: MIT
// What profiles.h5 holds (DESIGN.md, output): the profiles of all samples, one dataset each,
// with the scene and the conventions as attributes. io::write_profiles writes it.
#pragma once

#include <string>

#include "bagnold/diagnostics/chute_statistics.hpp"
#include "bagnold/io/profiles.hpp"

namespace bagnold::diagnostics {

io::ProfileFile profile_file(const Reduced& r, const std::string& scene_toml);

}  // namespace bagnold::diagnostics
