# SPDX-License-Identifier: MIT
bagnold_module(core particles.cpp)
