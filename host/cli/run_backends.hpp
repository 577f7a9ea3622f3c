// SPDX-License-Identifier: Apache-2.0
// The back ends `helios run --backend` can drive: a name, a description and a factory each.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "helios/sw/system/device.hpp"

namespace helios::app {

// What a back end may need from the command line beyond the settings (which the main loop
// writes through Device::configure).
struct BackendOptions {
    std::string trace;  // FST file to write, empty for none (a co-simulation only)
    // Frames [first, last] to trace, 0-based inclusive; all frames when absent.
    std::optional<std::pair<uint64_t, uint64_t>> trace_frames;
};

using DeviceFactory = std::function<std::unique_ptr<sw::system::Device>(const BackendOptions&)>;

class BackendRegistry {
public:
    void add(const std::string& name, const std::string& description, DeviceFactory make);
    bool has(const std::string& name) const { return entries_.count(name) != 0; }
    std::vector<std::string> names() const;
    const std::string& description(const std::string& name) const;
    // Throws std::runtime_error (one line) for a name that is not registered.
    std::unique_ptr<sw::system::Device> make(const std::string& name,
                                             const BackendOptions& options) const;

private:
    struct Entry {
        std::string description;
        DeviceFactory make;
    };
    std::map<std::string, Entry> entries_;
};

// Every back end this build has: "golden" always; "rtl" where the verilated system top is
// built (tb/system registers it in this function when it exists).
BackendRegistry default_backends();

// --backend VALUE as the devices to run: one name, or two compared in lockstep, the first the
// reference ("both" = golden,rtl; "A,B" for any two registered names).
std::vector<std::string> backend_names(const std::string& value);

}  // namespace helios::app
