#include "algebra/impedance_parser.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <numbers>
#include <optional>

#include "common/did_you_mean.h"
#include "common/error.h"

namespace hic {

namespace {

enum class TokenKind { Number, Identifier, Plus, Minus, Star, Slash, Caret, LParen, RParen, End };

struct Token {
  TokenKind kind = TokenKind::End;
  std::string_view text;
  int column = 1;  // 1-based
  double value = 0.0;
};

[[noreturn]] void fail(const std::string& message, int column) {
  throw InputError(message, Location{{}, {}, column});
}

bool is_identifier_start(char c) {
  return std::isalpha(static_cast<unsigned char>(c)) || c == '_';
}
bool is_identifier_char(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
}
bool is_digit(char c) {
  return c >= '0' && c <= '9';
}

// One whole UTF-8 character starting at text[i], for the "unexpected character" message.
std::string_view character_at(std::string_view text, std::size_t i) {
  const auto lead = static_cast<unsigned char>(text[i]);
  const std::size_t length = lead < 0x80 ? 1 : lead < 0xE0 ? 2 : lead < 0xF0 ? 3 : 4;
  return text.substr(i, length);
}

// digits [. digits] [(e|E) [+-] digits], or . digits [...]
std::size_t number_length(std::string_view text, std::size_t start) {
  std::size_t i = start;
  while (i < text.size() && is_digit(text[i])) ++i;
  if (i < text.size() && text[i] == '.') {
    ++i;
    while (i < text.size() && is_digit(text[i])) ++i;
  }
  if (i < text.size() && (text[i] == 'e' || text[i] == 'E')) {
    std::size_t j = i + 1;
    if (j < text.size() && (text[j] == '+' || text[j] == '-')) ++j;
    if (j >= text.size() || !is_digit(text[j])) {
      fail("malformed number '" + std::string(text.substr(start, j - start)) +
               "': the exponent after 'e' needs digits",
           static_cast<int>(start) + 1);
    }
    while (j < text.size() && is_digit(text[j])) ++j;
    i = j;
  }
  return i - start;
}

Token number_token(std::string_view text, std::size_t start) {
  const std::string_view digits = text.substr(start, number_length(text, start));
  Token token{TokenKind::Number, digits, static_cast<int>(start) + 1, 0.0};
  const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), token.value);
  if (ec != std::errc() || end != digits.data() + digits.size() || !std::isfinite(token.value)) {
    fail("number '" + std::string(digits) + "' is out of range", token.column);
  }
  return token;
}

std::optional<TokenKind> operator_kind(char c) {
  switch (c) {
    case '+':
      return TokenKind::Plus;
    case '-':
      return TokenKind::Minus;
    case '*':
      return TokenKind::Star;
    case '/':
      return TokenKind::Slash;
    case '^':
      return TokenKind::Caret;
    case '(':
      return TokenKind::LParen;
    case ')':
      return TokenKind::RParen;
    default:
      return std::nullopt;
  }
}

std::vector<Token> tokenize(std::string_view text) {
  std::vector<Token> tokens;
  std::size_t i = 0;
  int end_column = 1;  // just past the last non-blank character
  while (i < text.size()) {
    const char c = text[i];
    if (std::isspace(static_cast<unsigned char>(c))) {
      ++i;
      continue;
    }
    const int column = static_cast<int>(i) + 1;
    if (is_digit(c) || (c == '.' && i + 1 < text.size() && is_digit(text[i + 1]))) {
      tokens.push_back(number_token(text, i));
    } else if (is_identifier_start(c)) {
      std::size_t j = i + 1;
      while (j < text.size() && is_identifier_char(text[j])) ++j;
      tokens.push_back({TokenKind::Identifier, text.substr(i, j - i), column, 0.0});
    } else if (const auto kind = operator_kind(c)) {
      tokens.push_back({*kind, text.substr(i, 1), column, 0.0});
    } else {
      fail("unexpected character '" + std::string(character_at(text, i)) + "'", column);
    }
    i += tokens.back().text.size();
    end_column = static_cast<int>(i) + 1;
  }
  tokens.push_back({TokenKind::End, "", end_column, 0.0});
  return tokens;
}

// The degree as stored (exact zeros dropped, none below Polynomial's relative tolerance): it
// bounds the work of every later operation, whereas degree() can hide a long tail of small
// coefficients ("7^32 + s^32" has degree() 0 next to 7^32, yet its 32nd power holds 1025 terms).
int degree_of(const Rational& z) {
  const auto stored = [](const Polynomial& p) {
    return static_cast<int>(p.coefficients().size()) - 1;
  };
  return std::max(stored(z.num()), stored(z.den()));
}

// The degree cap (kMaxImpedanceDegree), checked after every operation at its operator.
const Rational& capped(const Rational& z, int column) {
  if (degree_of(z) > kMaxImpedanceDegree) {
    fail("the result has degree " + std::to_string(degree_of(z)) + "; at most " +
             std::to_string(kMaxImpedanceDegree) + " is allowed",
         column);
  }
  return z;
}

bool starts_operand(TokenKind kind) {
  return kind == TokenKind::Number || kind == TokenKind::Identifier || kind == TokenKind::LParen;
}

// Recursive descent, one function per precedence level:
//   expression := term (('+' | '-') term)*
//   term       := unary (('*' | '/') unary)*
//   unary      := ('+' | '-') unary | power      (read as a loop: any number of signs)
//   power      := primary ['^' exponent]
//   exponent   := ['+' | '-'] integer | '(' ['+' | '-'] integer ')'
//   primary    := number | name | '(' expression ')'
class Parser {
 public:
  Parser(std::string_view text, const std::map<std::string, double, std::less<>>& parameters)
      : tokens_(tokenize(text)), parameters_(parameters) {}

  Rational parse() {
    if (peek().kind == TokenKind::End) fail("empty expression", peek().column);
    Rational result = expression();
    if (peek().kind == TokenKind::RParen) fail("unexpected ')'", peek().column);
    if (peek().kind != TokenKind::End) {
      fail("unexpected '" + std::string(peek().text) + "'", peek().column);
    }
    return result.reduced();
  }

 private:
  const Token& peek() const { return tokens_[pos_]; }
  const Token& advance() { return tokens_[pos_++]; }
  bool at(TokenKind kind) const { return peek().kind == kind; }

  Rational expression() {
    Rational result = term();
    while (at(TokenKind::Plus) || at(TokenKind::Minus)) {
      const Token& op = advance();
      const Rational rhs = term();
      result = op.kind == TokenKind::Plus ? result + rhs : result - rhs;
      capped(result, op.column);
    }
    return result;
  }

  Rational term() {
    Rational result = unary();
    while (at(TokenKind::Star) || at(TokenKind::Slash)) {
      const Token& op = advance();
      const Rational rhs = unary();
      if (op.kind == TokenKind::Star) {
        result *= rhs;
      } else {
        if (rhs.is_zero()) fail("division by an identically zero expression", op.column);
        result /= rhs;
      }
      capped(result, op.column);
    }
    return result;
  }

  // A loop, not recursion: a million leading signs cost no stack.
  Rational unary() {
    bool negative = false;
    while (at(TokenKind::Plus) || at(TokenKind::Minus)) {
      negative = negative != (advance().kind == TokenKind::Minus);
    }
    return negative ? -power() : power();
  }

  Rational power() {
    Rational base = primary();
    if (at(TokenKind::Caret)) {
      const Token& caret = advance();
      const int n = exponent();
      if (n < 0 && base.is_zero()) {
        fail("negative power of an identically zero expression", caret.column);
      }
      // Checked before the power is formed: (s^32 + 1)^32 never allocates degree 1024.
      if (static_cast<long>(degree_of(base)) * std::abs(n) > kMaxImpedanceDegree) {
        fail("the power has degree " + std::to_string(degree_of(base) * std::abs(n)) +
                 "; at most " + std::to_string(kMaxImpedanceDegree) + " is allowed",
             caret.column);
      }
      base = base.pow(n);
      if (at(TokenKind::Caret)) {
        fail("chained '^' is ambiguous; use parentheses, e.g. (s^2)^3", peek().column);
      }
    }
    if (starts_operand(peek().kind)) {
      const std::string left(tokens_[pos_ - 1].text), right(peek().text);
      fail("expected an operator between '" + left + "' and '" + right + "'; write " + left + "*" +
               right,
           peek().column);
    }
    return base;
  }

  Rational primary() {
    const Token& token = peek();
    switch (token.kind) {
      case TokenKind::Number:
        advance();
        return Rational::constant(token.value);
      case TokenKind::Identifier:
        advance();
        return name(token);
      case TokenKind::LParen: {
        const Token& open = advance();
        if (++depth_ > kMaxImpedanceNesting) {
          fail("parentheses nested more than " + std::to_string(kMaxImpedanceNesting) + " deep",
               open.column);
        }
        Rational inner = expression();
        if (!at(TokenKind::RParen)) unclosed(open);
        advance();
        --depth_;
        return inner;
      }
      default:
        missing_operand();
    }
  }

  [[noreturn]] void unclosed(const Token& open) const {
    fail(
        "unbalanced parenthesis: '(' at column " + std::to_string(open.column) + " is never closed",
        open.column);
  }

  [[noreturn]] void missing_operand() const {
    const Token& found = peek();
    if (pos_ == 0) {
      if (found.kind == TokenKind::RParen) fail("unexpected ')'", found.column);
      fail("expected an operand at the start of the expression, found '" + std::string(found.text) +
               "'",
           found.column);
    }
    fail("expected an operand after '" + std::string(tokens_[pos_ - 1].text) + "'", found.column);
  }

  // ['+'|'-'] integer, or the same in parentheses.
  int exponent() {
    std::optional<Token> open;
    if (at(TokenKind::LParen)) open = advance();
    double sign = 1.0;
    if (at(TokenKind::Plus) || at(TokenKind::Minus))
      sign = advance().kind == TokenKind::Minus ? -1 : 1;
    const Token& token = peek();
    if (token.kind == TokenKind::End || !starts_operand(token.kind)) {
      fail("expected an integer exponent after '" + std::string(tokens_[pos_ - 1].text) + "'",
           token.column);
    }
    if (token.kind != TokenKind::Number || token.value != std::floor(token.value)) {
      fail("exponent must be an integer (got '" + std::string(token.text) + "')", token.column);
    }
    if (token.value > kMaxImpedanceExponent) {
      fail("exponent " + std::string(token.text) + " is too large (at most " +
               std::to_string(kMaxImpedanceExponent) + ")",
           token.column);
    }
    advance();
    if (open) {
      if (at(TokenKind::End)) unclosed(*open);
      if (!at(TokenKind::RParen)) {
        fail("exponent must be an integer, such as 2 or (-1)", peek().column);
      }
      advance();
    }
    return static_cast<int>(sign * token.value);
  }

  Rational name(const Token& token) const {
    if (token.text == "s") return Rational::s();
    if (token.text == "pi") return Rational::constant(std::numbers::pi);
    const auto it = parameters_.find(token.text);
    if (it == parameters_.end()) {
      std::vector<std::string> candidates{"s", "pi"};
      for (const auto& [key, value] : parameters_) candidates.push_back(key);
      fail("unknown parameter '" + std::string(token.text) + "'" +
               did_you_mean(token.text, candidates),
           token.column);
    }
    if (!std::isfinite(it->second)) {
      fail("parameter '" + it->first + "' = " + format_number(it->second) +
               " is not a finite number",
           token.column);
    }
    return Rational::constant(it->second);
  }

  std::vector<Token> tokens_;
  std::size_t pos_ = 0;
  int depth_ = 0;  // '(' levels open, for kMaxImpedanceNesting
  const std::map<std::string, double, std::less<>>& parameters_;
};

Polynomial checked_polynomial(const std::vector<double>& descending, const std::string& which) {
  if (descending.empty()) throw InputError(which + " coefficient list is empty");
  if (descending.size() > static_cast<std::size_t>(kMaxImpedanceDegree) + 1) {
    throw InputError(which + " has " + std::to_string(descending.size()) +
                     " coefficients (degree " + std::to_string(descending.size() - 1) +
                     "); at most " + std::to_string(kMaxImpedanceDegree + 1) + " are allowed");
  }
  for (std::size_t i = 0; i < descending.size(); ++i) {
    if (!std::isfinite(descending[i])) {
      throw InputError(which + " coefficient [" + std::to_string(i) + "] (of s^" +
                       std::to_string(descending.size() - 1 - i) + ") is " +
                       format_number(descending[i]) + "; coefficients must be finite");
    }
  }
  return Polynomial::from_descending(descending);
}

}  // namespace

Rational parse_impedance(std::string_view text,
                         const std::map<std::string, double, std::less<>>& parameters) {
  return Parser(text, parameters).parse();
}

Rational from_coefficients(const std::vector<double>& num_desc,
                           const std::vector<double>& den_desc) {
  Polynomial num = checked_polynomial(num_desc, "numerator");
  Polynomial den = checked_polynomial(den_desc, "denominator");
  if (den.is_zero()) throw InputError("denominator coefficients are all zero");
  return Rational(std::move(num), std::move(den)).reduced();
}

}  // namespace hic
