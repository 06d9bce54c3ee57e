# SPDX-License-Identifier: MIT
bagnold_module(io atomic_file.cpp checkpoint_file.cpp json_file.cpp profiles.cpp snapshot_file.cpp)
