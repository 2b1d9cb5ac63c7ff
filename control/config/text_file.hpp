#pragma once
// The one way the host-side configuration loaders (CAN section, controller,
// output table, footstep plan) read their file: the whole text, then the
// loader's own parser, with "cannot open" or the parser's message prefixed
// by the path so every error names its file. Host only (iostreams).
#include <fstream>
#include <sstream>
#include <string>

namespace wbc::config {

/// Reads `path` into `text`; false with "path: cannot open" in `error`.
inline bool ReadTextFile(const std::string& path, std::string& text, std::string& error) {
  std::ifstream in(path);
  if (!in) {
    error = path + ": cannot open";
    return false;
  }
  std::stringstream buffer;
  buffer << in.rdbuf();
  text = buffer.str();
  return true;
}

/// ReadTextFile, then parse(text, error); a parse error gets "path: " in front.
template <class Parse>
bool ParseTextFile(const std::string& path, std::string& error, Parse&& parse) {
  std::string text;
  if (!ReadTextFile(path, text, error)) return false;
  if (!parse(text, error)) {
    error = path + ": " + error;
    return false;
  }
  return true;
}

}  // namespace wbc::config
