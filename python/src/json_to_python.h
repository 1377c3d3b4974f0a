#pragma once
// nlohmann::json (and ordered_json) -> Python objects: objects become dicts (in the JSON's
// key order), arrays lists, numbers int or float, null None. The library's JSON reports
// (run --json, check-duality --json, analyze --json, diff --json) reach Python unchanged.
#include <nlohmann/json.hpp>
#include <pybind11/pybind11.h>

namespace hicsim {

template <class Json>
pybind11::object to_python(const Json& j) {
  namespace py = pybind11;
  switch (j.type()) {
    case nlohmann::json::value_t::null:
      return py::none();
    case nlohmann::json::value_t::boolean:
      return py::bool_(j.template get<bool>());
    case nlohmann::json::value_t::number_integer:
      return py::int_(j.template get<std::int64_t>());
    case nlohmann::json::value_t::number_unsigned:
      return py::int_(j.template get<std::uint64_t>());
    case nlohmann::json::value_t::number_float:
      return py::float_(j.template get<double>());
    case nlohmann::json::value_t::string:
      return py::str(j.template get_ref<const std::string&>());
    case nlohmann::json::value_t::array: {
      py::list out;
      for (const auto& item : j) out.append(to_python(item));
      return out;
    }
    case nlohmann::json::value_t::object: {
      py::dict out;
      for (auto it = j.begin(); it != j.end(); ++it) out[py::str(it.key())] = to_python(it.value());
      return out;
    }
    default:  // binary, discarded: never produced by hic-sim's reports
      return py::none();
  }
}

}  // namespace hicsim
