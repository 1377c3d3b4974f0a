#include "cli/common_options.h"

#include <iostream>

#include "hic/version.h"

namespace hic::cli {

std::string version_line() {
  return std::string("hic-sim ") + hic::kVersion;
}

void add_common_options(CLI::App* sub, CommonOptions& options) {
  sub->set_version_flag("--version", version_line());
  CLI::Option* quiet =
      sub->add_flag("-q,--quiet", options.quiet, "Print results only (no report for people)");
  sub->add_flag("-v,--verbose", options.verbose, "Also say what is being done (on stderr)")
      ->excludes(quiet);
}

void verbose_note(const CommonOptions& options, const std::string& message) {
  if (options.verbose) std::cerr << "hic-sim: " << message << '\n';
}

}  // namespace hic::cli
