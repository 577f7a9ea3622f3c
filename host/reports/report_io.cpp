// SPDX-License-Identifier: Apache-2.0
// Reading report inputs and writing report outputs, each failure one line naming the file.
#include "report_io.hpp"

#include <fstream>
#include <sstream>
#include <stdexcept>

namespace helios::reports {

namespace fs = std::filesystem;

std::string read_text(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in) throw std::runtime_error("cannot read " + file.string());
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

nlohmann::json read_json(const fs::path& file) {
    try {
        return nlohmann::json::parse(read_text(file));
    } catch (const nlohmann::json::exception& e) {  // a syntax error or a number no double holds
        throw std::runtime_error(file.string() + ": not JSON: " + e.what());
    }
}

void write_text(const fs::path& file, const std::string& text) {
    if (file.has_parent_path()) fs::create_directories(file.parent_path());
    const fs::path tmp = file.string() + ".tmp";
    {
        std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
        out << text;
        if (!out.flush()) throw std::runtime_error("cannot write " + tmp.string());
    }
    fs::rename(tmp, file);
}

std::string replace_region(const std::string& page, const std::string& id,
                           const std::string& body) {
    const std::string begin = "<!-- BEGIN GENERATED: " + id + " -->";
    const std::string end = "<!-- END GENERATED: " + id + " -->";
    const size_t b = page.find(begin);
    const size_t e = page.find(end);
    if (b == std::string::npos || e == std::string::npos || e < b)
        throw std::runtime_error("the page has no region '" + id + "' (" + begin + " ... " + end +
                                 ")");
    const size_t from = b + begin.size();
    return page.substr(0, from) + "\n" + body + (body.empty() || body.back() == '\n' ? "" : "\n") +
           page.substr(e);
}

}  // namespace helios::reports
