// SIGINT and SIGTERM (see interrupts.hpp).
#include "cli/interrupts.hpp"

#include <pthread.h>
#include <signal.h>

#include <cstdlib>
#include <mutex>
#include <thread>

namespace alidade::cli {
namespace {

std::mutex cleanup_mutex;
std::function<void(int)> registered_cleanup;

sigset_t interrupt_signals() {
  sigset_t signals;
  sigemptyset(&signals);
  sigaddset(&signals, SIGINT);
  sigaddset(&signals, SIGTERM);
  return signals;
}

// The signal's default action on this thread (the only one where it is unblocked).
[[noreturn]] void end_by(int signal) {
  ::signal(signal, SIG_DFL);
  sigset_t only;
  sigemptyset(&only);
  sigaddset(&only, signal);
  pthread_sigmask(SIG_UNBLOCK, &only, nullptr);
  ::raise(signal);
  std::_Exit(128 + signal);
}

void wait_for_interrupts() {
  const sigset_t signals = interrupt_signals();
  int signal = 0;
  while (sigwait(&signals, &signal) != 0) {
  }
  const std::lock_guard lock(cleanup_mutex);  // held until the end: no new cleanup starts
  if (registered_cleanup) registered_cleanup(signal);
  end_by(signal);
}

}  // namespace

void handle_interrupts() {
  const sigset_t signals = interrupt_signals();
  pthread_sigmask(SIG_BLOCK, &signals, nullptr);
  std::thread(wait_for_interrupts).detach();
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
