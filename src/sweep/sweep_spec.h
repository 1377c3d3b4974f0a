#pragma once
// The sweep data model (docs/sweep.md): which scenario(s), which parameters vary and how,
// what each variant records. Plain structs filled by sweep/sweep_loader.h; nothing here reads
// files. Every struct from the file keeps `pointer`, its JSON pointer, for later messages.
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace hic::sweep {

// One base scenario: a file (path relative to the sweep file) or an inline object.
struct BaseScenario {
  std::string label;        // the `scenario` column when there are several; else the name
  std::string file;         // label for messages: the scenario's path, or "<sweep>#/scenario"
  nlohmann::json document;  // parsed once, shared by every variant
  std::string pointer;
};

// A swept parameter with a fixed list of values: `values`, `linspace` [low, high, n] or
// `logspace` [low, high, n] (geometric spacing between the values themselves).
struct GridParameter {
  std::string name;
  std::vector<double> values;
  std::string pointer;
};

// A random parameter: `uniform` [low, high], `normal` [mean, sd], `log_uniform` [low, high].
struct RandomParameter {
  enum class Law { Uniform, Normal, LogUniform };
  std::string name;
  Law law = Law::Uniform;
  double a = 0.0, b = 0.0;
  std::string pointer;
};

struct RandomBlock {
  std::uint64_t seed = 0;
  std::int64_t samples = 1;     // draws; 1 with no random parameters
  bool latin_hypercube = false;  // stratified: each parameter's n strata used once
  std::vector<RandomParameter> parameters;
};

// A parameter computed per variant from the others (muparser syntax, docs/expressions.md).
struct DerivedParameter {
  std::string name;
  std::string expression;
  std::string pointer;
};

// The metric groups of docs/sweep.md, all on by default.
struct MetricSet {
  bool outcome = true;        // status, message, end time, end stage
  bool stages = true;         // stage entry times
  bool final_values = true;   // final x, v, F per axis; plant values; joint tracking
  bool stage_metrics = true;  // docs/metrics.md, per stage and axis
  bool duality = true;        // check-duality's verdicts, continuous and sampled-data
  bool wall_time = true;
};

struct TraceOption {
  bool keep = false;
  int every = 1;  // controller samples per trace row
};

struct SweepSpec {
  std::string file;  // the sweep file's path as given
  std::string name;
  std::string description;
  std::vector<BaseScenario> scenarios;
  enum class Combine { Product, Zip };
  Combine combine = Combine::Product;
  std::vector<GridParameter> grid;
  RandomBlock random;
  std::vector<DerivedParameter> derived;
  MetricSet metrics;
  TraceOption trace;
  // Hash of everything that decides the rows (sweep document and base scenarios): outputs of
  // different sweeps are never mixed by --resume or merge.
  std::uint64_t fingerprint = 0;
};

}  // namespace hic::sweep
