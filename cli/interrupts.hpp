// SIGINT and SIGTERM (docs/command-line.md, "Exit status").
//
// main() calls handle_interrupts() before anything else: both signals are
// caught and handed to a thread of their own. When one arrives, the
// cleanup of the live InterruptCleanup runs with the signal number (a command removes its
// partial output set and says so), then the process ends by the signal with
// its default action, so a shell sees status 128 + number (130 for SIGINT,
// 143 for SIGTERM). Without a live InterruptCleanup the process ends by the
// signal at once.
#pragma once

#include <functional>

namespace alidade::cli {

void handle_interrupts();

// Registers `cleanup` for its lifetime (one at a time); the destructor
// waits for a cleanup that is running.
class InterruptCleanup {
 public:
  explicit InterruptCleanup(std::function<void(int signal)> cleanup);
  ~InterruptCleanup();
  InterruptCleanup(const InterruptCleanup&) = delete;
  InterruptCleanup& operator=(const InterruptCleanup&) = delete;
};

// "SIGINT", "SIGTERM".
const char* interrupt_name(int signal);

}  // namespace alidade::cli
