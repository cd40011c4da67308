// Small text helpers shared by the line-oriented file readers (CSV profiles, Sea-Bird .cnv,
// CSV currents).
#pragma once

#include <cctype>
#include <charconv>
#include <optional>
#include <string_view>

namespace glidekit::io {

/// `s` without leading and trailing white space (space, tab, CR, LF, VT, FF).
inline std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

/// A whole field (white space around it allowed, one leading '+') as a number, or nothing if
/// anything else is in it or it is out of range. "nan" and "inf" parse: the readers reject
/// them as non-finite, with the column's name. No allocation (std::from_chars).
inline std::optional<double> to_double(std::string_view s) {
  s = trim(s);
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  if (s.empty()) return std::nullopt;
  double v = 0.0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size()) return std::nullopt;
  return v;
}

}  // namespace glidekit::io
