#pragma once
// printf-formatted text for messages, reports and written files: the one formatting helper of
// coupling/, its command line and verify/. The text is as long as the format makes it.
#include <cstdio>
#include <string>

namespace proppant {

// format_value("N=%g", 16.0), format_value("%s at %.3g s", what, t).
template <class... Args>
std::string format_value(const char* printf_format, Args... args) {
  const int n = std::snprintf(nullptr, 0, printf_format, args...);
  if (n <= 0) return {};
  std::string s(static_cast<std::size_t>(n), '\0');
  std::snprintf(s.data(), s.size() + 1, printf_format, args...);
  return s;
}

// A number as %g writes it, with `significant` digits: num(0.25) = "0.25", num(x, 9).
inline std::string num(double v, int significant = 6) { return format_value("%.*g", significant, v); }

}  // namespace proppant
