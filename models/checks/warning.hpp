// A warning: something in a project or its adjustment that does not stop the
// run but is suspect. Each names the check that raised it and says, in one
// message, where (file:line of the record, where known), what was found and
// the likely cause. The checks of models/checks/ and the rejection guard of
// models/pipeline/ produce them; the adjustment result carries them to
// stderr, result.json ("warnings") and report.txt (docs/troubleshooting.md).
#pragma once

#include "alidade/models/input_error.hpp"

#include <string>
#include <vector>

namespace alidade::models {

struct Warning {
  std::string check;    // the check's name, e.g. "group_rejections" (docs/troubleshooting.md)
  std::string message;  // one sentence or two: where, what, the likely cause
};

using Warnings = std::vector<Warning>;

// "FILE:LINE: " for a known location, "" otherwise (the prefix of InputError).
inline std::string location_prefix(const SourceLocation& where) {
  if (where.file.empty()) return {};
  return where.file + ":" + std::to_string(where.line) + ": ";
}

}  // namespace alidade::models
