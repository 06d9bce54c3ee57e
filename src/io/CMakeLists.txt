# SPDX-License-Identifier: MIT
bagnold_module(io atomic_file.cpp checkpoint_integrity.cpp checkpoint_read.cpp checkpoint_write.cpp json_file.cpp profiles.cpp snapshot_file.cpp)
