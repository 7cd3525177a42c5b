#pragma once
// Shared by the antialiasing benchmarks (mip_bench, sat_bench): one lavapipe device, the sum of a
// graph's GPU timestamps, the memcpy bandwidth measured in the same run, and a results table
// printed as ratios after Google Benchmark has run (medians of this process only).
#include "engine/graph/render_graph.h"
#include "engine/memory/allocator.h"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <map>
#include <string>
#include <vector>

namespace texel::bench {

struct Device {
    Context ctx;
    Allocator allocator{ctx};
};

inline Device& device() {
    static Device d;
    return d;
}

// The sum of a run's per-pass GPU times; with TEXEL_BENCH_PASSES set, each pass's time is
// printed too (for finding the slow one).
inline double totalMs(const std::vector<PassTiming>& timings) {
    double sum = 0;
    for (const PassTiming& t : timings) {
        sum += t.ms;
        if (std::getenv("TEXEL_BENCH_PASSES"))
            std::printf("    %-48s %8.3f ms\n", t.name.c_str(), t.ms);
    }
    return sum;
}

// Every iteration's time (ms) of each benchmark, for the ratio table.
inline std::map<std::string, std::vector<double>>& samples() {
    static std::map<std::string, std::vector<double>> s;
    return s;
}

inline void record(benchmark::State& state, const std::string& key, double ms) {
    state.SetIterationTime(ms / 1000.0);
    samples()[key].push_back(ms);
}

// Whether the case `key` recorded any time in this run (--benchmark_filter may leave it out):
// a table prints only the rows that ran, not a median of nothing.
inline bool ran(const std::string& key) {
    const auto it = samples().find(key);
    return it != samples().end() && !it->second.empty();
}

// 0 for a case that did not run.
inline double median(const std::string& key) {
    std::vector<double> v = samples()[key];
    if (v.empty()) return 0;
    std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
    return v[v.size() / 2];
}

// memcpy of 64 MiB: read + write bandwidth in bytes per ms (a memcpy moves 2x its size).
inline void memcpyBenchmark(benchmark::State& state) {
    const size_t bytes = size_t(64) << 20;
    std::vector<char> a(bytes, 1), b(bytes, 2);
    for (auto _ : state) {
        const auto t0 = std::chrono::steady_clock::now();
        std::memcpy(b.data(), a.data(), bytes);
        benchmark::DoNotOptimize(b.data());
        benchmark::ClobberMemory();
        record(state, "memcpy",
               std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0)
                   .count());
    }
}

inline double readWriteBytesPerMs() {
    return 2.0 * double(size_t(64) << 20) / median("memcpy");
}

// CPU time of the whole process (every thread, lavapipe's workers included), in ms.
inline double processCpuMs() {
    timespec t;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return double(t.tv_sec) * 1e3 + double(t.tv_nsec) / 1e6;
}

template <class F> double cpuMs(F&& f) {
    const auto t0 = std::chrono::steady_clock::now();
    f();
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

} // namespace texel::bench
