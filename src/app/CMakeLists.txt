# SPDX-License-Identifier: MIT
target_sources(bagnold PRIVATE main.cpp run_chute.cpp run_shear_box.cpp scene_json.cpp resources.cpp start_state.cpp
                               state_checkpoint.cpp stop_request.cpp thermo.cpp version.cpp)
