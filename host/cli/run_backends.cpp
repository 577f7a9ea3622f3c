// SPDX-License-Identifier: Apache-2.0
// The registry of back ends, and the build's list.
#include "run_backends.hpp"

#include <cstdint>
#include <stdexcept>

#include "helios/golden/system_device.hpp"
#include "helios/tb/system/rtl_device.hpp"

namespace helios::app {

void BackendRegistry::add(const std::string& name, const std::string& description,
                          DeviceFactory make) {
    entries_[name] = Entry{description, std::move(make)};
}

std::vector<std::string> BackendRegistry::names() const {
    std::vector<std::string> n;
    for (const auto& [k, v] : entries_) n.push_back(k);
    return n;
}

const std::string& BackendRegistry::description(const std::string& name) const {
    return entries_.at(name).description;
}

std::unique_ptr<sw::system::Device> BackendRegistry::make(const std::string& name,
                                                          const BackendOptions& options) const {
    const auto it = entries_.find(name);
    if (it == entries_.end()) {
        std::string known;
        for (const auto& [k, v] : entries_) known += (known.empty() ? "" : ", ") + k;
        throw std::runtime_error("back end '" + name + "' is not in this build (it has: " + known +
                                 ")");
    }
    return it->second.make(options);
}

BackendRegistry default_backends() {
    BackendRegistry r;
    r.add("golden", "the golden models (golden/system), no RTL, faster than a camera",
          [](const BackendOptions&) { return std::make_unique<golden::GoldenDevice>(); });
    r.add("rtl",
          "the verilated system top (tb/system): registers, interrupts, SRAM and UART, clock by "
          "clock",
          [](const BackendOptions& o) {
              tb::system::RtlDeviceOptions ro;
              ro.trace_path = o.trace;
              if (o.trace_frames) {
                  ro.trace_first = o.trace_frames->first;
                  ro.trace_last = o.trace_frames->second;
              } else if (!o.trace.empty()) {
                  ro.trace_first = 0;
                  ro.trace_last = UINT64_MAX;
              }
              return std::make_unique<tb::system::RtlDevice>(ro);
          });
    return r;
}

std::vector<std::string> backend_names(const std::string& value) {
    if (value == "both") return {"golden", "rtl"};
    const auto comma = value.find(',');
    if (comma == std::string::npos) return {value};
    const std::string a = value.substr(0, comma), b = value.substr(comma + 1);
    if (a.empty() || b.empty() || b.find(',') != std::string::npos)
        throw std::runtime_error("--backend '" + value +
                                 "': give one back end, 'both', or two names as A,B");
    return {a, b};
}

}  // namespace helios::app
