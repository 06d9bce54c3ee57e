# SPDX-License-Identifier: MIT
bagnold_module(io json_file.cpp)
