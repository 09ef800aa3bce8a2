#pragma once
// Numbers as text, the same way in every output: shortest round-trip form for data files,
// fixed digits for the summary lines people read.

#include <charconv>
#include <cmath>
#include <cstdio>
#include <limits>
#include <ostream>
#include <string>

namespace privmap {

/// Appends the shortest text that reads back as the same double ("0.1", "2", "1e-07").
inline void appendNumber(std::string& out, double v) {
  char text[32];
  const auto r = std::to_chars(text, text + sizeof text, v);
  out.append(text, r.ptr);
}
/// The same text as a string, for messages.
inline std::string numberText(double v) {
  std::string out;
  appendNumber(out, v);
  return out;
}
inline void putNumber(std::ostream& out, double v) {
  char text[32];
  const auto r = std::to_chars(text, text + sizeof text, v);
  out.write(text, r.ptr - text);
}

/// Appends ",<v>" to a CSV row, or just "," for NaN or infinity (a missing value to pandas and R).
/// A header field or name as CSV needs it: quoted when it holds a comma, a quote or a newline.
inline std::string csvName(const std::string& name) {
  if (name.find_first_of(",\"\n") == std::string::npos) return name;
  std::string q = "\"";
  for (const char c : name) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

/// A missing value of a CSV table (written as an empty field).
inline constexpr double kMissing = std::numeric_limits<double>::quiet_NaN();

inline void appendCsvField(std::string& row, double v) {
  row += ',';
  if (std::isfinite(v)) appendNumber(row, v);
}

/// printf's %.<digits>f.
inline std::string fixed(double v, int digits) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", digits, v);
  return text;
}

/// printf's %.<digits>g: at most `digits` significant digits ("3.16", "1e+06").
inline std::string general(double v, int digits) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*g", digits, v);
  return text;
}

}  // namespace privmap
