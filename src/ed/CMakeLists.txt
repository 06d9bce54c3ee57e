# SPDX-License-Identifier: MIT
bagnold_module(ed bond_order.cpp box_state.cpp cell_grid.cpp engine.cpp engine_state.cpp measurements.cpp packing.cpp
               shear_box.cpp shear_box_state.cpp wn_distribution.cpp)
# Q6 and the other definitions shared with the chute diagnostics.
target_link_libraries(bagnold_ed PUBLIC bagnold_diagnostics)
# The pair-test loop (engine.cpp) vectorises only if sqrt need not set errno and a division may be
# evaluated for lanes whose result is then discarded; neither changes any result.
target_compile_options(bagnold_ed PRIVATE -fno-math-errno -fno-trapping-math)
