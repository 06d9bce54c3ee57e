# SPDX-License-Identifier: MIT
bagnold_module(config load.cpp schema.cpp validate.cpp warnings.cpp resolve.cpp to_toml.cpp compare.cpp suggest.cpp text.cpp)
