#include "cli/inputs.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <functional>
#include <iostream>
#include <iterator>
#include <map>
#include <set>

#include "common/error.h"
#include "expr/expression.h"
#include "expr/symbol_table.h"
#include "io/builtin_scenarios.h"
#include "io/json_document.h"
#include "io/scenario_loader.h"

namespace hic::cli {
namespace {

bool stdin_taken = false;

std::string shown(const ParamAssignment& p) {
  return "--param '" + p.name + "=" + p.text + "'";
}

std::optional<double> plain_number(const std::string& text) {
  double value = 0.0;
  const char* last = text.data() + text.size();
  const auto [end, error] = std::from_chars(text.data(), last, value);
  if (text.empty() || error != std::errc() || end != last) return std::nullopt;
  return value;
}

// Evaluates the expression assignments into `values`, each once every other assignment it
// reads is known. `values` holds every name an expression may read (the scenario's
// parameters, the numeric overrides).
void resolve_expressions(std::vector<ParamAssignment> pending, scenario::ParameterMap& values) {
  std::set<std::string, std::less<>> waiting;
  for (const auto& p : pending) waiting.insert(p.name);
  while (!pending.empty()) {
    bool progress = false;
    for (auto it = pending.begin(); it != pending.end();) {
      expr::SymbolTable table;
      for (const auto& [name, value] : values) table.define(name, value);
      for (const auto& name : waiting) table.define(name, 0.0);
      std::optional<expr::Expression> e;
      try {
        e.emplace(it->text, table);
      } catch (const InputError& error) {
        throw error.within(shown(*it), "");
      }
      bool ready = true;
      for (const auto& used : e->used_names()) {
        ready = ready && (used == it->name || !waiting.contains(used));
      }
      if (!ready) {
        ++it;
        continue;
      }
      if (waiting.contains(it->name) && std::count(e->used_names().begin(), e->used_names().end(),
                                                   it->name) > 0) {
        throw InputError(shown(*it) + ": the expression uses '" + it->name + "' itself");
      }
      const double value = e->evaluate();
      if (!std::isfinite(value)) {
        throw InputError(shown(*it) + ": the value is not finite");
      }
      values[it->name] = value;
      waiting.erase(it->name);
      it = pending.erase(it);
      progress = true;
    }
    if (!progress) {
      throw InputError(shown(pending.front()) + ": the --param expressions depend on each other " +
                       "in a cycle");
    }
  }
}

}  // namespace

std::string read_stdin_once() {
  if (stdin_taken) throw InputError("'-' (standard input) can stand for one input only");
  stdin_taken = true;
  std::string text{std::istreambuf_iterator<char>(std::cin), std::istreambuf_iterator<char>()};
  if (std::cin.bad()) throw IoError("cannot read standard input");
  return text;
}

std::vector<ParamAssignment> parse_params(const std::vector<std::string>& texts) {
  std::vector<ParamAssignment> out;
  std::set<std::string, std::less<>> seen;
  for (const auto& text : texts) {
    const std::size_t eq = text.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == text.size()) {
      throw InputError("--param '" + text + "': expected NAME=EXPR, e.g. Ke=2000 or Ke=2*K0");
    }
    ParamAssignment p{text.substr(0, eq), text.substr(eq + 1)};
    if (const std::string rule = io::check_user_name(p.name); !rule.empty()) {
      throw InputError("--param '" + text + "': parameter name '" + p.name + "': " + rule);
    }
    if (!seen.insert(p.name).second) {
      throw InputError("--param: parameter '" + p.name + "' is given twice");
    }
    out.push_back(std::move(p));
  }
  return out;
}

scenario::ParameterMap evaluate_params(const std::vector<ParamAssignment>& params) {
  scenario::ParameterMap values;
  std::vector<ParamAssignment> expressions;
  for (const auto& p : params) {
    if (const auto number = plain_number(p.text)) {
      if (!std::isfinite(*number)) throw InputError(shown(p) + ": the value is not finite");
      values[p.name] = *number;
    } else {
      expressions.push_back(p);
    }
  }
  resolve_expressions(std::move(expressions), values);
  return values;
}

scenario::Scenario load_scenario_arg(const std::string& path,
                                     const std::vector<std::string>& param_texts) {
  std::function<scenario::Scenario(const scenario::ParameterMap&)> load;
  if (path.empty()) {
    load = [](const scenario::ParameterMap& o) { return io::load_default_scenario(o); };
  } else {
    const nlohmann::json document = path == "-" ? io::parse_json_text(read_stdin_once(), kStdinLabel)
                                                : io::read_json_file(path);
    const std::string label = path == "-" ? kStdinLabel : path;
    load = [document, label](const scenario::ParameterMap& o) {
      return io::parse_scenario(document, label, o);
    };
  }
  const std::vector<ParamAssignment> params = parse_params(param_texts);
  scenario::ParameterMap numeric;
  std::vector<ParamAssignment> expressions;
  for (const auto& p : params) {
    if (const auto number = plain_number(p.text); number && std::isfinite(*number)) {
      numeric[p.name] = *number;
    } else if (number) {
      throw InputError(shown(p) + ": the value is not finite");
    } else {
      expressions.push_back(p);
    }
  }
  if (expressions.empty()) return load(numeric);
  // First pass: the file's parameters with the numeric overrides, for the expressions to read.
  const scenario::Scenario first = load(numeric);
  scenario::ParameterMap values = first.parameters;
  for (const auto& p : expressions) {
    if (values.contains(p.name)) continue;
    scenario::ParameterMap unknown = numeric;
    unknown[p.name] = 0.0;
    return load(unknown);  // throws: the loader names the unknown parameter, "did you mean"
  }
  resolve_expressions(expressions, values);
  for (const auto& p : expressions) numeric[p.name] = values[p.name];
  return load(numeric);
}

Trace read_trace_arg(const std::string& path) {
  if (path == "-") return parse_trace(read_stdin_once(), kStdinLabel);
  return read_trace(path);
}

}  // namespace hic::cli
