// Test support: a written file's text, and how often a part occurs in a text
// (for checking SVG and report files by their elements).
#pragma once

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace alidade::testing {

inline std::string read_text(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// Occurrences of `part` in `text`, overlapping ones included.
inline int count_occurrences(const std::string& text, const std::string& part) {
  int n = 0;
  for (auto at = text.find(part); at != std::string::npos; at = text.find(part, at + 1)) ++n;
  return n;
}

}  // namespace alidade::testing
