# SPDX-License-Identifier: MIT
bagnold_module(ed bond_order.cpp cell_grid.cpp engine.cpp measurements.cpp packing.cpp
               shear_box.cpp wn_distribution.cpp)
