// SPDX-License-Identifier: MIT
#include "text.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace bagnold::config::detail {

std::string format_number(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  // Plain digits for the sizes of a scene, an exponent beyond them ("1e+12", "2e-05").
  const double magnitude = std::abs(value);
  const bool plain = magnitude == 0.0 || (magnitude >= 1e-4 && magnitude < 1e10);
  std::array<char, 32> buffer{};
  const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value,
                                    plain ? std::chars_format::fixed : std::chars_format::scientific);
  return std::string(buffer.data(), result.ptr);
}

std::string toml_float(double value) {
  std::string text = format_number(value);
  if (text.find_first_of(".eni") == std::string::npos) text += ".0";
  return text;
}

std::string toml_string(std::string_view text) {
  std::string quoted = "\"";
  for (const char c : text) {
    switch (c) {
      case '"':
        quoted += "\\\"";
        break;
      case '\\':
        quoted += "\\\\";
        break;
      case '\n':
        quoted += "\\n";
        break;
      case '\t':
        quoted += "\\t";
        break;
      case '\r':
        quoted += "\\r";
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) {
          std::array<char, 8> escape{};
          std::snprintf(escape.data(), escape.size(), "\\u%04x", static_cast<unsigned>(c));
          quoted += escape.data();
        } else {
          quoted += c;
        }
    }
  }
  return quoted + "\"";
}

namespace {

std::string describe_whole(const toml::node& node) {
  if (const auto* s = node.as_string()) return toml_string(s->get());
  if (const auto* f = node.as_floating_point()) return toml_float(f->get());
  if (const auto* i = node.as_integer()) return std::to_string(i->get());
  if (const auto* b = node.as_boolean()) return b->get() ? "true" : "false";
  if (node.is_table()) return "a table";
  if (const auto* a = node.as_array()) {
    // Element by element: toml++'s own printer breaks long arrays over several lines.
    std::string out = "[";
    for (std::size_t k = 0; k < a->size(); ++k) out += (k ? ", " : "") + describe_whole(*a->get(k));
    return out + "]";
  }
  std::ostringstream out;
  if (const auto* d = node.as_date()) {
    out << d->get();
  } else if (const auto* t = node.as_time()) {
    out << t->get();
  } else if (const auto* dt = node.as_date_time()) {
    out << dt->get();
  }
  return out.str();
}

}  // namespace

std::string describe(const toml::node& node) {
  // An error is one line of readable length, whatever the value.
  constexpr std::size_t kLongest = 80;
  std::string text = describe_whole(node);
  if (text.size() > kLongest) text = text.substr(0, kLongest - 3) + "...";
  return text;
}

}  // namespace bagnold::config::detail
