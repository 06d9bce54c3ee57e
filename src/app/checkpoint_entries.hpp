// SPDX-License-Identifier: MIT
// Reading a checkpoint's named arrays: a missing one, or one that should hold one value and does
// not, is damage (io::BadCheckpoint naming the file and the entry).
#pragma once

#include <string>

#include "bagnold/io/checkpoint_file.hpp"

namespace bagnold::app {

template <class Map>
const auto& need_entry(const Map& map, const std::string& key, const std::string& path) {
  const auto it = map.find(key);
  if (it == map.end()) throw io::BadCheckpoint(path + ": damaged checkpoint (no " + key + ")");
  return it->second;
}

template <class Map>
auto scalar_entry(const Map& map, const std::string& key, const std::string& path) {
  const auto& values = need_entry(map, key, path);
  if (values.size() != 1) throw io::BadCheckpoint(path + ": damaged checkpoint (" + key + " is not one value)");
  return values[0];
}

}  // namespace bagnold::app
