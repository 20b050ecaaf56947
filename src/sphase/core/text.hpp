#pragma once
// Short, printable excerpts of user input for error messages: a 100 kB key or a multi-line
// expression is quoted by its first few dozen characters on one line, never in full.
#include <cstdio>
#include <string>
#include <string_view>

namespace sphase {

/// At most `max_chars` characters of `text`, control characters escaped (\n, \t, \xNN) so the
/// excerpt stays on one line, and "..." plus the total length when it was cut.
inline std::string excerpt(std::string_view text, std::size_t max_chars = 60) {
  std::string out;
  std::size_t n = 0;
  for (char c : text) {
    if (n++ >= max_chars) {
      out += "... (" + std::to_string(text.size()) + " characters)";
      return out;
    }
    const auto u = static_cast<unsigned char>(c);
    if (c == '\n') out += "\\n";
    else if (c == '\t') out += "\\t";
    else if (c == '\r') out += "\\r";
    else if (u < 0x20 || u == 0x7f) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02x", u);
      out += buf;
    } else {
      out += c;
    }
  }
  return out;
}

}  // namespace sphase
