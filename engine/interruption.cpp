#include "engine/interruption.hpp"

#include <atomic>
#include <csignal>

namespace cdpr::engine {

namespace {

std::atomic<bool> g_interrupt{false};

extern "C" void on_signal(int) { g_interrupt.store(true); }

}  // namespace

void install_interrupt_handlers() {
  static const bool installed = [] {
    std::signal(SIGINT, on_signal);
    std::signal(SIGTERM, on_signal);
    return true;
  }();
  (void)installed;
}

bool interrupt_requested() { return g_interrupt.load(); }
void request_interrupt() { g_interrupt.store(true); }
void clear_interrupt() { g_interrupt.store(false); }

void throw_if_interrupted() {
  if (g_interrupt.exchange(false)) {
    throw Interrupted("interrupted between stages: finished stages are kept in the output folder's "
                      ".checkpoint; run the same command with --resume to go on");
  }
}

}  // namespace cdpr::engine
