#pragma once
// The words bash reads from one line of a script, for the Slurm harness: far faster than
// forking `bash -n`, and stricter (it returns the words, not only "it parses"). Handles what
// the generated scripts use: blanks between words, '...' (literal), "..." (\ escapes $ ` " \;
// ${...} and $(...) kept as written), unquoted \x, ${...} and $(...) kept as written, and a
// '#' at the start of a word (the rest is a comment). Anything else that would make bash read
// more than one simple command (; & | < > ( ) `) gives nullopt.
#include <optional>
#include <string>
#include <vector>

namespace hic::fuzz {

inline std::optional<std::vector<std::string>> shell_words(const std::string& line) {
  std::vector<std::string> words;
  std::string word;
  bool in_word = false;
  std::size_t i = 0;
  // Copies ${...} or $(...) from i (at '$') through its closing bracket; false if unclosed.
  const auto expansion = [&](std::string& out) {
    const char open = line[i + 1];
    const char close = open == '{' ? '}' : ')';
    int depth = 0;
    for (std::size_t k = i + 1; k < line.size(); ++k) {
      if (line[k] == open) ++depth;
      if (line[k] == close && --depth == 0) {
        out += line.substr(i, k + 1 - i);
        i = k + 1;
        return true;
      }
    }
    return false;
  };
  while (i < line.size()) {
    const char c = line[i];
    if (c == ' ' || c == '\t') {
      if (in_word) words.push_back(word);
      word.clear();
      in_word = false;
      ++i;
    } else if (c == '#' && !in_word) {
      break;
    } else if (c == '\'') {
      const std::size_t end = line.find('\'', i + 1);
      if (end == std::string::npos) return std::nullopt;
      word += line.substr(i + 1, end - i - 1);
      in_word = true;
      i = end + 1;
    } else if (c == '"') {
      in_word = true;
      ++i;
      while (true) {
        if (i >= line.size()) return std::nullopt;
        const char d = line[i];
        if (d == '"') {
          ++i;
          break;
        }
        if (d == '`') return std::nullopt;
        if (d == '\\' && i + 1 < line.size() &&
            (line[i + 1] == '$' || line[i + 1] == '`' || line[i + 1] == '"' || line[i + 1] == '\\')) {
          word += line[i + 1];
          i += 2;
        } else if (d == '$' && i + 1 < line.size() && (line[i + 1] == '{' || line[i + 1] == '(')) {
          if (!expansion(word)) return std::nullopt;
        } else {
          word += d;
          ++i;
        }
      }
    } else if (c == '\\') {
      if (i + 1 >= line.size()) return std::nullopt;
      word += line[i + 1];
      in_word = true;
      i += 2;
    } else if (c == '$' && i + 1 < line.size() && (line[i + 1] == '{' || line[i + 1] == '(')) {
      if (!expansion(word)) return std::nullopt;
      in_word = true;
    } else if (c == ';' || c == '&' || c == '|' || c == '<' || c == '>' || c == '(' || c == ')' ||
               c == '`' || static_cast<unsigned char>(c) < 0x20) {
      return std::nullopt;
    } else {
      word += c;
      in_word = true;
      ++i;
    }
  }
  if (in_word) words.push_back(word);
  return words;
}

}  // namespace hic::fuzz
