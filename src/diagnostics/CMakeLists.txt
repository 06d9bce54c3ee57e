# SPDX-License-Identifier: MIT
bagnold_module(diagnostics bins.cpp q6.cpp chute_statistics.cpp profiles.cpp bulk.cpp energy_balance.cpp flow_state.cpp
               profile_file.cpp)
target_link_libraries(bagnold_diagnostics PUBLIC bagnold_dem bagnold_io)
