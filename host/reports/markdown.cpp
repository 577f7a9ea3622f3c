// SPDX-License-Identifier: Apache-2.0
// Markdown tables and number formatting for the generated parts of docs/.
#include "markdown.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace helios::reports {

std::string grouped(long long v) {
    std::string digits = std::to_string(v < 0 ? -v : v);
    std::string out;
    for (size_t i = 0; i < digits.size(); ++i) {
        if (i && (digits.size() - i) % 3 == 0) out += ',';
        out += digits[i];
    }
    return v < 0 ? "-" + out : out;
}

std::string fixed(double v, int decimals) {
    const double scale = std::pow(10.0, decimals);
    const double r = std::round(std::fabs(v) * scale) / scale;
    const auto whole = static_cast<long long>(std::floor(r));
    std::string s = grouped(whole);
    if (decimals > 0) {
        char frac[32];
        std::snprintf(frac, sizeof frac, "%.*f", decimals, r - static_cast<double>(whole));
        s += std::string(frac).substr(1);
    }
    return v < 0 && r != 0 ? "-" + s : s;
}

std::string percent(double part, double whole) {
    return whole > 0 ? fixed(100.0 * part / whole, 1) + " %" : "-";
}

Table::Table(std::vector<std::string> header, std::string align)
    : header_(std::move(header)), align_(std::move(align)) {
    if (align_.size() != header_.size()) throw std::logic_error("Table: one alignment per column");
}

void Table::row(std::vector<std::string> cells) {
    if (cells.size() != header_.size()) throw std::logic_error("Table: wrong number of cells");
    rows_.push_back(std::move(cells));
}

std::string Table::str() const {
    auto line = [](const std::vector<std::string>& cells) {
        std::string s = "|";
        for (const auto& c : cells) s += " " + c + " |";
        return s + "\n";
    };
    std::string s = line(header_) + "|";
    for (char a : align_) s += a == 'r' ? "---:|" : "---|";
    s += "\n";
    for (const auto& r : rows_) s += line(r);
    return s;
}

}  // namespace helios::reports
