// SPDX-License-Identifier: Apache-2.0
// One run of a tb/icarus bench under vvp and the same stimulus on the verilated model: the two
// lines they print must be equal.
#pragma once

#include <cstdint>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>

#include "bare.hpp"

namespace helios::bench {

// The line tb/icarus/<core>_tb.v prints after `cycles` clocks past reset (vvp's own output, its
// first line). Throws if vvp cannot be run or prints nothing.
inline std::string icarus_line(const std::string& vvp_file, uint64_t cycles) {
    const std::string cmd = "vvp -n " + vvp_file + " +cycles=" + std::to_string(cycles);
    std::unique_ptr<std::FILE, int (*)(std::FILE*)> p(popen(cmd.c_str(), "r"), pclose);
    if (!p) throw std::runtime_error("cannot run " + cmd);
    std::string out;
    char buf[256];
    while (std::fgets(buf, sizeof buf, p.get())) out += buf;
    const int rc = pclose(p.release());
    if (rc != 0) throw std::runtime_error(cmd + " exited with status " + std::to_string(rc));
    out = out.substr(0, out.find('\n'));
    if (out.empty()) throw std::runtime_error(cmd + " printed nothing");
    return out;
}

// What the verilated model gives on the Icarus bench's stimulus: four reset cycles, then
// `cycles` clocks, in the bench's format.
template <class M, template <class> class Stim>
std::string verilator_line(uint64_t cycles) {
    Bare<M> b;
    Stim<M> s;
    Stim<M>::setup(b.m());
    b.run(s, 4);
    b.m().rst = 0;
    b.run(s, cycles);
    return "cycles=" + std::to_string(cycles) + " " + s.counts();
}

}  // namespace helios::bench
