# SPDX-License-Identifier: MIT
target_sources(bagnold PRIVATE main.cpp run_chute.cpp scene_json.cpp thermo.cpp version.cpp)
