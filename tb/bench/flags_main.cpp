// SPDX-License-Identifier: Apache-2.0
// The bare loop of one model built with a given set of Verilator flags (scripts/verilator-flags):
// prints simulated cycles per CPU-second of the process (all its threads) and per wall second.
#include <time.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>

#include "bare.hpp"
// The model's header, V<top>.h, from the model's class name.
#define HELIOS_FLAGS_STR2(x) #x
#define HELIOS_FLAGS_STR(m) HELIOS_FLAGS_STR2(m.h)
#include HELIOS_FLAGS_STR(HELIOS_FLAGS_MODEL)

int main(int argc, char** argv) {
    const uint64_t cycles = argc > 1 ? std::strtoull(argv[1], nullptr, 10) : 1'000'000;
    // CPU time holds on a loaded machine; wall time is what a model built with --threads buys.
    const auto cpu_now = [] {
        timespec t{};
        clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
        return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
    };
    double best_cpu = 0, best_wall = 0;
    for (int rep = 0; rep < 3; ++rep) {
        helios::bench::Bare<HELIOS_FLAGS_MODEL> b;
        HELIOS_FLAGS_STIM<HELIOS_FLAGS_MODEL> s;
        decltype(s)::setup(b.m());
        b.run(s, 4);
        b.m().rst = 0;
        const double c0 = cpu_now();
        const auto t0 = std::chrono::steady_clock::now();
        b.run(s, cycles);
        const double wall =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        const double cpu = cpu_now() - c0;
        best_cpu = std::max(best_cpu, static_cast<double>(cycles) / cpu);
        best_wall = std::max(best_wall, static_cast<double>(cycles) / wall);
    }
    std::printf("%.0f %.0f\n", best_cpu, best_wall);
    return 0;
}
