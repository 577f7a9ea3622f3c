// SPDX-License-Identifier: Apache-2.0
// Text formatting shared by the harness's failure messages.
#include "helios/tb/format.hpp"

namespace helios::tb {

std::string hex(uint64_t v, int digits) {
    static constexpr char kDigits[] = "0123456789abcdef";
    std::string s;
    do {
        s.insert(s.begin(), kDigits[v & 15]);
        v >>= 4;
    } while (v != 0);
    if (static_cast<int>(s.size()) < digits)
        s.insert(0, static_cast<size_t>(digits) - s.size(), '0');
    return "0x" + s;
}

}  // namespace helios::tb
