// SPDX-License-Identifier: MIT
// Fuzz target: any bytes as a scene file. The parser must either accept the text (and then the
// resolved scene must print and warn without fault) or refuse it with one InputError line that
// names the file. Anything else (a crash, another exception, a multi-line message) is a finding.
#include <cstdint>
#include <cstdlib>
#include <cstdio>
#include <string>

#include "bagnold/config/load.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const bagnold::config::Scene scene = bagnold::config::parse_scene(text, "fuzz.toml");
    (void)bagnold::config::to_toml(scene);
    (void)bagnold::config::scene_warnings(scene);
  } catch (const bagnold::config::InputError& e) {
    const std::string message = e.what();
    if (message.rfind("fuzz.toml", 0) != 0 || message.find('\n') != std::string::npos) {
      std::fprintf(stderr, "bad message: %s\n", message.c_str());
      std::abort();
    }
  }
  return 0;
}
