#pragma once
// Ctrl-C and SIGTERM stop a study between chunks of work, so that every finished chunk is
// kept in the checkpoint and `--resume` goes on from there.

#include <stdexcept>

namespace cdpr::engine {

/// Thrown when a study stopped on a signal (or a test's simulated interruption).
class Interrupted : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Installs the SIGINT/SIGTERM handlers (idempotent).
void install_interrupt_handlers();
/// True once a stop was requested.
bool interrupt_requested();
/// Requests a stop (what the signal handler does); clear_interrupt() undoes it.
void request_interrupt();
void clear_interrupt();
/// Throws Interrupted (and clears the request) when a stop was requested: called between
/// stages, so that a Ctrl-C outside the point evaluations stops the study too.
void throw_if_interrupted();

}  // namespace cdpr::engine
