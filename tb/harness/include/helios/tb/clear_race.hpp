// SPDX-License-Identifier: Apache-2.0
// The clear-versus-set rule of sticky status bits, tested at the one edge that decides it.
#pragma once

#include <cstdint>
#include <optional>

namespace helios::tb {

// docs/framing.md section 2: err_clear_i at the edge that raises a flag leaves the flag set.
// Finding that edge by hand needs each core's pipeline depth; instead a first run of `make()`
// counts the edges until `flags(bench)` turns non-zero, and a second, identical run (same seed,
// same stimulus) raises err_clear_i for exactly that edge. The result is the flags seen after it
// in the first run and in the second; nullopt if none rose within max_edges, or if the second
// run differs from the first before the clear.
struct ClearRace {
    uint64_t raised = 0;       // the flags after the edge, without a clear
    uint64_t after_clear = 0;  // the same edge with err_clear_i high: equal under the rule
    uint64_t edge = 0;         // edges from construction to the one that raises them
};

template <class MakeBench, class Flags>
std::optional<ClearRace> clear_on_the_raising_edge(MakeBench make, Flags flags,
                                                   uint64_t max_edges) {
    ClearRace r;
    {
        auto b = make();
        while (flags(*b) == 0) {
            if (r.edge == max_edges) return std::nullopt;
            b->sim().tick();
            ++r.edge;
        }
        r.raised = flags(*b);
    }
    if (r.edge == 0) return std::nullopt;
    auto b = make();
    for (uint64_t i = 0; i + 1 < r.edge; ++i) b->sim().tick();
    if (flags(*b) != 0) return std::nullopt;
    b->dut().err_clear_i = 1;
    b->sim().tick();
    b->dut().err_clear_i = 0;
    r.after_clear = flags(*b);
    return r;
}

}  // namespace helios::tb
