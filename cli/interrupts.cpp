// SIGINT and SIGTERM (see interrupts.hpp). The libraries start threads of
// their own before main() (OpenBLAS), so a signal may arrive on any thread:
// its handler writes the signal number to a pipe, and a thread of ours
// reads it and does the work that a handler may not.
#include "alidade/cli/interrupts.hpp"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <cstdlib>
#include <mutex>
#include <thread>

namespace alidade::cli {
namespace {

std::mutex cleanup_mutex;
std::function<void(int)> registered_cleanup;
int signal_pipe[2] = {-1, -1};

// The handler only passes the signal on: write(2) is async-signal-safe.
extern "C" void forward_signal(int signal) {
  const unsigned char number = static_cast<unsigned char>(signal);
  [[maybe_unused]] const ssize_t written = ::write(signal_pipe[1], &number, 1);
}

// The signal's default action, from this thread.
[[noreturn]] void end_by(int signal) {
  ::signal(signal, SIG_DFL);
  ::raise(signal);
  std::_Exit(128 + signal);
}

void wait_for_interrupts() {
  unsigned char number = 0;
  while (::read(signal_pipe[0], &number, 1) != 1) {
  }
  const std::lock_guard lock(cleanup_mutex);  // held until the end: no new cleanup starts
  if (registered_cleanup) registered_cleanup(number);
  end_by(number);
}

}  // namespace

void handle_interrupts() {
  if (::pipe2(signal_pipe, O_CLOEXEC) != 0) return;  // then the signals keep their default
  std::thread(wait_for_interrupts).detach();
  struct sigaction action {};
  action.sa_handler = forward_signal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESTART;
  ::sigaction(SIGINT, &action, nullptr);
  ::sigaction(SIGTERM, &action, nullptr);
}

InterruptCleanup::InterruptCleanup(std::function<void(int)> cleanup) {
  const std::lock_guard lock(cleanup_mutex);
  registered_cleanup = std::move(cleanup);
}

InterruptCleanup::~InterruptCleanup() {
  const std::lock_guard lock(cleanup_mutex);
  registered_cleanup = nullptr;
}

const char* interrupt_name(int signal) {
  return signal == SIGINT ? "SIGINT" : "SIGTERM";
}

}  // namespace alidade::cli
