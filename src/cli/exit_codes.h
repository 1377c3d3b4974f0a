#pragma once
// Exit status of every hic-sim subcommand, decided here and nowhere else; the table is
// docs/reliability.md, "Exit codes", and every --help ends with kExitCodesFooter.
namespace hic::cli {
inline constexpr int kExitOk = 0;        // everything checked passed
inline constexpr int kExitFailed = 1;    // a design check failed, traces differ, a run failed
inline constexpr int kExitBadInput = 2;  // input could not be read or is invalid; usage error
inline constexpr int kExitIoError = 3;   // the machine refused: disk full, no permission, EFBIG
// `run`: the end time came while a stage still waited on its transitions (a guard never
// fired). The simulation is complete and its trace kept under its final name, but the task
// did not end as the scenario planned: not 0 (a script's `&&` must not take it for success),
// not 1 (nothing failed: the physics ran to the end time).
inline constexpr int kExitEndedWaiting = 4;
// A bug in hic-sim (an exception no input should cause); the message asks to report it.
// 70 is EX_SOFTWARE of <sysexits.h>, so it cannot be mistaken for 1-3.
inline constexpr int kExitInternal = 70;
// Stopped by SIGINT or SIGTERM (the trace kept as FILE.incomplete): 128 + the signal number,
// the shell's convention, so 130 for SIGINT and 143 for SIGTERM.
inline constexpr int kExitSignalBase = 128;
inline constexpr int exit_for_signal(int signal_number) { return kExitSignalBase + signal_number; }

inline constexpr const char* kExitCodesFooter =
    "Exit codes (all subcommands): 0 ok, 1 check failed / traces differ / run failed,\n"
    "2 bad input or usage, 3 I/O error, 4 run reached its end time while a guard waited,\n"
    "70 internal error (a bug: please report it),\n"
    "130/143 interrupted by SIGINT/SIGTERM. See docs/reliability.md.";
}  // namespace hic::cli
