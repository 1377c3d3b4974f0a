#pragma once
// Reading a sweep file (docs/sweep.md, schemas/sweep.schema.json) as strictly as a scenario:
// unknown keys with "did you mean", wrong types and ranges, each error a hic::InputError naming
// the file and the JSON pointer. Base scenarios are read and checked once here; a swept or
// derived parameter the base scenario does not define is an error at its pointer.
#include <string>

#include <nlohmann/json.hpp>

#include "sweep/sweep_spec.h"

namespace hic::sweep {

SweepSpec load_sweep(const std::string& path);

// The same for a parsed document; relative scenario paths are resolved against `base_dir`.
SweepSpec parse_sweep(const nlohmann::json& document, const std::string& file_label,
                      const std::string& base_dir);

// Scenarios x grid points x random samples, multiplied factor by factor against the bound so
// that no product overflows: InputError above kMaxVariants. parse_sweep has checked it.
std::int64_t count_variants(const SweepSpec& spec);

}  // namespace hic::sweep
