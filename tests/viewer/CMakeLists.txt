# SPDX-License-Identifier: MIT
# A real viewer opens bagnold's snapshots: ParaView's XDMF readers under pvbatch. ParaView is installed
# on first use (cluster/install_deps.sh --viewer); exit 77, where it cannot be, is a skip.
add_test(NAME viewer.paraview_xdmf
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_paraview.sh $<TARGET_FILE:bagnold> ${PROJECT_SOURCE_DIR}/input
                 ${CMAKE_CURRENT_BINARY_DIR}/paraview)
set_tests_properties(viewer.paraview_xdmf PROPERTIES LABELS viewer TIMEOUT 900 SKIP_RETURN_CODE 77)
