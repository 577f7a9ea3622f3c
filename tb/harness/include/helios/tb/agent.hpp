// SPDX-License-Identifier: Apache-2.0
// The interface every testbench agent implements so a Sim can clock it.
#pragma once

#include <cstdint>

namespace helios::tb {

// Sim calls sample() for every agent just before a rising edge (after eval(), so combinational
// outputs have settled) and drive() just after it. Splitting the two lets every agent see the
// same pre-edge values, whatever order the agents were registered in.
class Agent {
public:
    virtual ~Agent() = default;

    // `cycle` is the number of the rising edge about to happen; a valid/ready handshake occurs
    // at this edge iff both are 1 now.
    virtual void sample(uint64_t cycle) = 0;

    // `cycle` is the number of the next rising edge; set the inputs it will see.
    virtual void drive(uint64_t cycle) = 0;

    // Sim::reset() calls this as it raises rst; agents are then frozen until rst falls, when
    // drive() is called again. Override to put outputs into their reset state (AXI4-Stream wants
    // tvalid low during reset) and to forget protocol state that reset ends.
    virtual void on_reset() {}

    // False for an agent whose sample() (or drive()) does nothing, so Sim does not call it on
    // every cycle. Asked once, when the agent is added.
    virtual bool samples() const { return true; }
    virtual bool drives() const { return true; }
};

}  // namespace helios::tb
