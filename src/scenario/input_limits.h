#pragma once
// The documented limits on scenario input (docs/reliability.md, "Input limits") that the
// loader checks itself; the expression languages keep theirs (kMaxImpedanceDegree,
// kMaxImpedanceNesting in algebra/impedance_parser.h, expr::kMaxNameLength), the JSON reader
// kMaxJsonDepth (json/json_document.h). Each bound is also in schemas/scenario.schema.json.
#include <cstddef>
#include <cstdint>

namespace hic::scenario {

// output.every: one trace row per `every` controller samples. A million samples per row is
// far beyond any useful decimation and keeps the value an int.
inline constexpr std::int64_t kMaxOutputEvery = 1'000'000;

// solver.substeps: rk4 steps per controller interval (4 right-hand sides each); 10,000 at
// 1 kHz is a 0.1 us step, finer than double-precision time resolves over long runs.
inline constexpr std::int64_t kMaxSubsteps = 10'000;

// noise.components: sines in a noise multisine; each costs a sin() per sample and 24 bytes.
inline constexpr std::int64_t kMaxNoiseComponents = 10'000;

// Seeds are any integer 0 .. 2^63 - 1 (read as int64, used as uint64).
inline constexpr std::int64_t kMaxSeed = INT64_MAX;

// Scenario and stage names (checked before the schema's patterns, whose std::regex recurses
// once per character): the same bound as parameter and latch names, expr::kMaxNameLength.
inline constexpr std::size_t kMaxScenarioNameLength = 100;

// controller.delay_samples (and a design file's delay_samples): each sample of delay is a
// state of the sampled loop, whose Kalman decomposition is cubic in the states; 50 samples
// (50 ms at 1 kHz) keep one analysis in milliseconds.
inline constexpr std::int64_t kMaxDelaySamples = 50;

}  // namespace hic::scenario
