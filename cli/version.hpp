// The version of alidade (the CMake project's version, ALIDADE_VERSION), as
// `alidade --version` prints it and the reports record it.
#pragma once

namespace alidade::cli {

#ifndef ALIDADE_VERSION
#error "ALIDADE_VERSION is defined by cli/CMakeLists.txt"
#endif
inline constexpr const char* kVersion = ALIDADE_VERSION;

}  // namespace alidade::cli
