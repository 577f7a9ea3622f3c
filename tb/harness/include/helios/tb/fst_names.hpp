// SPDX-License-Identifier: Apache-2.0
// The signal names an FST trace declares and those a GTKWave save file shows, so a layout in
// docs/gtkw can be checked against the RTL.
#pragma once

#include <fstream>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "gtkwave/fstapi.h"

namespace helios::tb {

// "top.helios_top.sram_addr_o[19:0]" -> "top.helios_top.sram_addr_o": both sides without a range.
inline std::string strip_range(std::string name) {
    const auto b = name.find_first_of(" [");
    if (b != std::string::npos) name.erase(b);
    return name;
}

// Every variable of the trace as scope.scope.name (no bit range).
inline std::set<std::string> fst_signal_names(const std::string& path) {
    void* ctx = fstReaderOpen(path.c_str());
    if (!ctx) throw std::runtime_error("cannot read FST " + path);
    std::set<std::string> names;
    std::vector<std::string> scope;
    fstReaderIterateHierRewind(ctx);
    while (const fstHier* h = fstReaderIterateHier(ctx)) {
        if (h->htyp == FST_HT_SCOPE) {
            scope.emplace_back(h->u.scope.name);
        } else if (h->htyp == FST_HT_UPSCOPE) {
            if (!scope.empty()) scope.pop_back();
        } else if (h->htyp == FST_HT_VAR) {
            std::string full;
            for (const std::string& s : scope) full += s + ".";
            names.insert(strip_range(full + h->u.var.name));
        }
    }
    fstReaderClose(ctx);
    return names;
}

// The signal lines of a GTKWave save file (not comments, groups, options or format codes).
inline std::vector<std::string> gtkw_signals(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw std::runtime_error("cannot read " + path);
    std::vector<std::string> out;
    for (std::string line; std::getline(in, line);) {
        if (line.empty() || line[0] == '[' || line[0] == '@' || line[0] == '-' || line[0] == '*')
            continue;
        out.push_back(strip_range(line));
    }
    return out;
}

}  // namespace helios::tb
