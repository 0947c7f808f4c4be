// The threads a solving sub-command runs on: --threads N (0: all
// processors), at most the processors the process may use
// (base/thread_policy.hpp), with a note on stderr when N asked for more.
#pragma once

namespace alidade::cli {

int thread_count(const char* command, int requested);

}  // namespace alidade::cli
