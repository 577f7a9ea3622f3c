// SPDX-License-Identifier: Apache-2.0
// The registry of back ends, and the build's list.
#include "run_backends.hpp"

#include <stdexcept>

#include "helios/golden/system_device.hpp"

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
    // The verilated system top registers here as "rtl" once tb/system provides its Device.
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
