#pragma once
#include <functional>

namespace hic::cli {
// Runs a subcommand and maps every exception to the documented exit codes (exit_codes.h),
// printing the message on stderr as "hic-sim: error: <file>: <pointer>: <message>".
int guarded(const std::function<int()>& body);
}  // namespace hic::cli
