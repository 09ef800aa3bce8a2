#pragma once
// Ctrl-C for long commands: the first SIGINT asks the running stage to stop (its Progress
// reports cancelled, the stage throws privmap::Cancelled and leaves no partial output); a
// second one ends the process at once, as a terminal user expects.

namespace privmap::batch {

/// Installs the SIGINT and SIGTERM handler (once per process).
void stopOnInterrupt();

/// Whether SIGINT or SIGTERM arrived since stopOnInterrupt().
bool interrupted() noexcept;

}  // namespace privmap::batch
