// Simulation speed (docs/performance.md): simulated seconds per wall second ("realtime_x")
// and wall time per controller sample ("per_sample"), for the one-DOF Fig. 5 and Fig. 6
// scenarios and the peg-in-the-hole task, with no trace and with the trace written to a
// temporary CSV file through io::TraceWriter (as `hic-sim run -o FILE` does).
#include <benchmark/benchmark.h>

#include <unistd.h>
#include <cstdio>
#include <string>

#include "io/scenario_loader.h"
#include "io/trace_writer.h"
#include "engine/simulation.h"

namespace {

class WriterSink final : public hic::sim::TraceSink {
 public:
  explicit WriterSink(hic::io::TraceWriter& writer) : writer_(writer) {}
  void row(double t, std::string_view stage, const double* values) override {
    writer_.row(t, stage, values);
  }

 private:
  hic::io::TraceWriter& writer_;
};

void simulate(benchmark::State& state, const char* file, bool trace) {
  const hic::scenario::Scenario s =
      hic::io::load_scenario(std::string(HIC_SOURCE_DIR) + "/" + file);
  const std::string path = "/tmp/hic_bench_" + std::to_string(getpid()) + ".csv";
  double simulated = 0.0, samples = 0.0;
  for (auto _ : state) {
    hic::sim::Simulation simulation(s);
    hic::sim::RunSummary summary;
    if (trace) {
      hic::io::TraceWriter writer(path, simulation.trace_columns());
      WriterSink sink(writer);
      summary = simulation.run(&sink, s.output.every);
      writer.finish();
    } else {
      summary = simulation.run(nullptr, s.output.every);
    }
    if (!summary.outcome.ok()) state.SkipWithError(summary.outcome.message.c_str());
    simulated += summary.simulated_time;
    samples += static_cast<double>(summary.samples);
  }
  std::remove(path.c_str());
  state.counters["realtime_x"] = benchmark::Counter(simulated, benchmark::Counter::kIsRate);
  state.counters["per_sample"] =
      benchmark::Counter(samples, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void BM_fig5(benchmark::State& state) {
  simulate(state, "scenarios/fig5_resistive_position.json", state.range(0) != 0);
}
void BM_fig6(benchmark::State& state) {
  simulate(state, "scenarios/fig6_capacitive_notch.json", state.range(0) != 0);
}
void BM_peg_in_hole(benchmark::State& state) {
  simulate(state, "scenarios/peg_in_hole.json", state.range(0) != 0);
}

// Arg 0: no trace; 1: trace written.
BENCHMARK(BM_fig5)->ArgName("trace")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_fig6)->ArgName("trace")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_peg_in_hole)->ArgName("trace")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
