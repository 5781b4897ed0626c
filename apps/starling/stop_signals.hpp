#pragma once
// SIGINT (Ctrl-C) and SIGTERM for `starling run`, on one machine and on an MPI job's rank 0:
// the first asks the runner to stop cleanly (a line being written is finished; runs in progress
// are dropped and redone by --resume); the handler then resets, so a second one ends the process
// at once (at worst a torn last line, which --resume drops).

#include <atomic>

namespace starling::cli {

// The signal caught, or 0; the runner polls it (RunnerOptions::interrupt).
extern std::atomic<int> stop_signal;

void catch_stop_signals();

}  // namespace starling::cli
