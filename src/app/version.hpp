// SPDX-License-Identifier: MIT
#pragma once
#include <string>
namespace bagnold::app {
// `bagnold --version`: this code and every library it was built with.
std::string version_text();
}  // namespace bagnold::app
