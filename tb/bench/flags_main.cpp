// SPDX-License-Identifier: Apache-2.0
// The bare loop of one model built with a given set of Verilator flags (scripts/verilator-flags):
// prints simulated cycles per second.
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
    double best = 0;
    for (int rep = 0; rep < 3; ++rep) {
        helios::bench::Bare<HELIOS_FLAGS_MODEL> b;
        HELIOS_FLAGS_STIM<HELIOS_FLAGS_MODEL> s;
        decltype(s)::setup(b.m());
        b.run(s, 4);
        b.m().rst = 0;
        const auto t0 = std::chrono::steady_clock::now();
        b.run(s, cycles);
        const double sec =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        best = std::max(best, static_cast<double>(cycles) / sec);
    }
    std::printf("%.0f\n", best);
    return 0;
}
