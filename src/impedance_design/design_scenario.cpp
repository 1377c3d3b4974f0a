#include "impedance_design/design_scenario.h"

#include <cstdio>
#include <filesystem>
#include <fstream>

#include <unistd.h>

#include "analysis/format_shortest.h"
#include "common/error.h"

namespace hic::impedance_design {

nlohmann::json design_scenario_document(const DesignSpec& spec, const std::vector<double>& values,
                                        const EnvironmentCase* environment) {
  nlohmann::json doc = spec.scenario_document;
  std::string what;
  for (std::size_t k = 0; k < values.size(); ++k) {
    doc["parameters"][spec.free[k].name] = values[k];
    what += (k ? ", " : "") + spec.free[k].name + " = " + format_shortest(values[k]);
  }
  doc["controller"]["sample_rate"] = spec.sample_rate;
  if (spec.delay_samples > 0 || doc["controller"].contains("delay_samples"))
    doc["controller"]["delay_samples"] = spec.delay_samples;
  if (environment) {
    for (const auto& [name, value] : environment->values) doc["parameters"][name] = value;
    // The prediction is the response to the command alone (v_e = F_e = 0): a verification run
    // leaves the port environment's sources out, or it would compare two different things.
    if (doc["plant"].value("type", "") == "port" && doc["plant"]["environment"].is_array()) {
      for (auto& env : doc["plant"]["environment"]) {
        env.erase("velocity");
        env.erase("force");
      }
    }
    if (environment->values.empty()) {
      auto& env = doc["plant"]["environment"];
      if (doc["plant"].value("type", "") != "port" || !env.is_array() ||
          env.size() < static_cast<std::size_t>(spec.axis))
        throw InputError("a listed environment impedance can only be simulated on a one-DOF "
                         "port plant", {spec.file, spec.environment.pointer, {}});
      env[static_cast<std::size_t>(spec.axis - 1)]["impedance"] = environment->text;
    }
  }
  if (!doc.contains("$schema")) doc["$schema"] = "../schemas/scenario.schema.json";
  doc["description"] = "Designed by `hic-sim design " + spec.file + "` (" + spec.name + "): " +
                       what + " at " + format_shortest(spec.sample_rate) + " Hz. " +
                       doc.value("description", std::string());
  return doc;
}

void write_text_file(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << text;
    out.flush();
    if (!out) {
      std::error_code ec;
      std::filesystem::remove(tmp, ec);
      throw IoError("cannot write '" + path + "'");
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    throw IoError("cannot write '" + path + "': " + ec.message());
  }
}

}  // namespace hic::impedance_design
