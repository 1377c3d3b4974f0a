#pragma once
// Reading JSON text into nlohmann::json with errors a user can act on.
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

namespace hic::io {

// Parses `text`; a syntax error throws InputError with Location.file = label and a message
// naming the line and column: "invalid JSON at line 3, column 7: ...".
nlohmann::json parse_json_text(std::string_view text, const std::string& label);

// Reads the whole file at `path` and parses it. A file that cannot be opened or read is an
// InputError (the user named a wrong path), not an IoError.
nlohmann::json read_json_file(const std::string& path);

// "a number", "a string", "an object", ... for messages.
std::string json_kind(const nlohmann::json& value);

}  // namespace hic::io
