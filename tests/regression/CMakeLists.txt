# SPDX-License-Identifier: MIT
# Physics against stored references: each test says which run produced its reference.
add_test(NAME regression.default_chute
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_default_chute.py $<TARGET_FILE:bagnold>
                 ${PROJECT_SOURCE_DIR}/input)
set_tests_properties(regression.default_chute PROPERTIES LABELS regression TIMEOUT 900)
add_test(NAME regression.speed_accuracy
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_speed_accuracy.py $<TARGET_FILE:bagnold>
                 ${PROJECT_SOURCE_DIR}/input)
set_tests_properties(regression.speed_accuracy PROPERTIES LABELS regression TIMEOUT 600)
add_test(NAME regression.shear_box
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_shear_box.py $<TARGET_FILE:bagnold>
                 ${PROJECT_SOURCE_DIR}/input)
set_tests_properties(regression.shear_box PROPERTIES LABELS regression TIMEOUT 600)
add_test(NAME regression.kernels
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_kernels.py $<TARGET_FILE:bagnold> ${PROJECT_SOURCE_DIR}/input)
set_tests_properties(regression.kernels PROPERTIES LABELS regression TIMEOUT 600)
