// SPDX-License-Identifier: MIT
// Without libFuzzer (g++ builds, CI): runs the fuzz target once on each file named on the command
// line or found in the directories named, so the seed corpus and every crash found so far are
// replayed as a test, under the sanitizers in the asan preset.
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

int main(int argc, char** argv) {
  std::size_t runs = 0;
  const auto replay = [&](const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    const std::vector<char> bytes{std::istreambuf_iterator<char>(in), {}};
    LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
    ++runs;
  };
  for (int k = 1; k < argc; ++k) {
    if (!std::filesystem::is_directory(argv[k])) {
      replay(argv[k]);
      continue;
    }
    for (const auto& entry : std::filesystem::recursive_directory_iterator(argv[k]))
      if (entry.is_regular_file()) replay(entry.path());
  }
  std::printf("replayed %zu inputs without a fault\n", runs);
  return runs > 0 ? 0 : 1;
}
