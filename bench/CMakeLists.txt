# Benchmarks (Google Benchmark). Speed targets are measured here, never in unit tests.
