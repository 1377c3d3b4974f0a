#pragma once
// Internal to hic_expr: muparser's syntax errors rewritten for users, with a 1-based column
// and, for unknown names, a did-you-mean suggestion.
#include <string>
#include <string_view>
#include <vector>

#include "common/error.h"

namespace mu {
class ParserError;
}

namespace hic::expr {

// `names` are the variables the expression could have used.
InputError translate_parse_error(const mu::ParserError& error, std::string_view text,
                                 const std::vector<std::string>& names);

}  // namespace hic::expr
