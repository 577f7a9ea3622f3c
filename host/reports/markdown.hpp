// SPDX-License-Identifier: Apache-2.0
// Markdown tables and number formatting for the generated parts of docs/.
#pragma once

#include <string>
#include <vector>

namespace helios::reports {

// 19236 -> "19,236"; negative numbers keep their sign.
std::string grouped(long long v);
// Fixed decimals, grouped thousands: fixed(3333.3, 1) -> "3,333.3".
std::string fixed(double v, int decimals);
std::string percent(double part, double whole);

// A GitHub-flavoured table: `align` holds 'l' or 'r' per column.
class Table {
public:
    Table(std::vector<std::string> header, std::string align);
    void row(std::vector<std::string> cells);
    std::string str() const;

private:
    std::vector<std::string> header_;
    std::string align_;
    std::vector<std::vector<std::string>> rows_;
};

}  // namespace helios::reports
