#pragma once
// Exit status of every hic-sim subcommand, decided here and nowhere else.
namespace hic::cli {
inline constexpr int kExitOk = 0;        // everything checked passed
inline constexpr int kExitFailed = 1;    // a design check failed, traces differ, a run failed
inline constexpr int kExitBadInput = 2;  // input could not be read or is invalid; usage error
inline constexpr int kExitIoError = 3;   // the machine refused: disk full, no permission
}  // namespace hic::cli
