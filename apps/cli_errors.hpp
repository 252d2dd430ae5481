#pragma once
// Exit statuses of the fluidize command line (the table in README.md and `fluidize --help`).
namespace fluidize::cli {
inline constexpr int exit_ok = 0;       // done: end time, settled, steady, sweep complete, --max-steps reached
inline constexpr int exit_failure = 1;  // the run failed: a guard stopped it, or a write failed
inline constexpr int exit_usage = 2;    // bad command line, case file, checkpoint or output directory
// Stopped by SIGINT or SIGTERM after writing its checkpoint: 128 + the signal (130, 143), the
// shell's convention, so a batch script can tell an interrupted run from a finished one.
inline constexpr int exit_signal_base = 128;

// The table above as `fluidize --help` prints it.
inline constexpr const char* exit_status_table =
    "Exit status:\n"
    "  0    done (end time, settled, steady, sweep complete, --max-steps reached)\n"
    "  1    the run failed: a guard stopped it (state in failure_checkpoint.h5) or a write failed\n"
    "  2    bad command line, case file, restart checkpoint or output directory; nothing was run\n"
    "  130  stopped by SIGINT (Ctrl-C), 143 by SIGTERM, after writing checkpoint.h5\n";
}  // namespace fluidize::cli
