#pragma once
// Internal to hic_expr: the one muparser configuration every expression is compiled with,
// so that Expression and check_expression accept exactly the same language.
#include <string>
#include <string_view>
#include <vector>

namespace mu {
class Parser;
}

namespace hic::expr {

inline constexpr std::string_view kPiName = "pi";

// Replaces muparser's default constants (_pi, _e) by `pi` and adds clamp and step.
void configure(mu::Parser& parser);

// A parser configured as above, to copy: muparser's constructor and configure() define its
// functions, operators and constants one by one, about twice what a copy costs. Never
// evaluated, so threads may copy it at once.
const mu::Parser& configured_parser();

// Every function name of the configured language, sorted.
const std::vector<std::string>& function_names();

// Sets `text` on a configured parser whose variables are already defined and forces the
// parse, so that every error surfaces here. Throws hic::InputError with the 1-based column;
// `names` are the variables, for did-you-mean suggestions.
void compile(mu::Parser& parser, std::string_view text, const std::vector<std::string>& names);

}  // namespace hic::expr
