// SPDX-License-Identifier: MIT
// A shear-box run's state (ed/shear_box_state.hpp) <-> the checkpoint file's arrays, and the
// checks a restart makes before it continues one. The checkpoint has the attribute kind =
// "shear_box"; per-particle arrays are in the engine's present order (x, y, z interleaved).
#pragma once

#include <string>

#include "bagnold/config/scene.hpp"
#include "bagnold/ed/shear_box_state.hpp"
#include "bagnold/io/checkpoint_file.hpp"

namespace bagnold::app {

// The axes of the shear box, as its files state them.
inline constexpr const char* kShearBoxFrame =
    "x flow (u_x = shear_rate (y - L/2)), y gradient (Lees-Edwards: the images above and below slide by "
    "+-shear_rate L t in x), z vorticity; a cube of side box_length, periodic";

// The state's arrays and the scene's attributes (scene, fingerprint, kind); the caller adds
// how the run was started and how far it is.
io::CheckpointData shear_box_checkpoint(const config::Scene& scene, const ed::ShearBoxState& state);

// Throws io::BadCheckpoint (exit 2) when an entry is missing or does not fit the others.
ed::ShearBoxState shear_box_state_from_checkpoint(const io::CheckpointData& data, const std::string& path);

}  // namespace bagnold::app
