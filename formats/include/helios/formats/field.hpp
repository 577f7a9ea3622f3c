// SPDX-License-Identifier: Apache-2.0
// A bit field of a hardware word: its place, its width, and packing that refuses what does not fit.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>

namespace helios::formats {

// Bits [Lsb + Width - 1 : Lsb] of a word. Every word format of the project is a set of these,
// and rtl/common/helios_formats.vh is generated from the same definitions
// (formats/tools/gen_formats_vh.cpp), so the C++ and the RTL cannot disagree on a bit. Packing
// (get, put) needs the field inside the low 64 bits; wider buses (the PE result bus) use only
// the place.
template <unsigned Lsb, unsigned Width>
struct Field {
    static_assert(Width >= 1, "a field has at least one bit");
    static constexpr unsigned lsb = Lsb;
    static constexpr unsigned width = Width;
    static constexpr unsigned msb = Lsb + Width - 1;

    static constexpr uint64_t max() {
        static_assert(Lsb + Width <= 64, "packing needs the field inside a 64-bit word");
        return Width == 64 ? ~uint64_t{0} : (uint64_t{1} << Width) - 1;
    }
    static constexpr uint64_t get(uint64_t word) { return (word >> Lsb) & max(); }
    static constexpr bool fits(uint64_t value) { return value <= max(); }
    // The field's bits of `value` in place; higher bits of value are dropped (the RTL's
    // truncating assignment). Use put_checked where a value that does not fit is a bug.
    static constexpr uint64_t put(uint64_t value) { return (value & max()) << Lsb; }
    static uint64_t put_checked(uint64_t value, const char* what) {
        if (!fits(value))
            throw std::out_of_range(std::string("helios::formats: ") + what + " = " +
                                    std::to_string(value) + " does not fit " +
                                    std::to_string(Width) + " bits");
        return put(value);
    }
};

// A field whose place depends on run-time widths (the parametric priority-queue word).
struct DynField {
    unsigned lsb = 0;
    unsigned width = 1;
    constexpr uint64_t max() const {
        return width >= 64 ? ~uint64_t{0} : (uint64_t{1} << width) - 1;
    }
    constexpr uint64_t get(uint64_t word) const { return (word >> lsb) & max(); }
    constexpr bool fits(uint64_t value) const { return value <= max(); }
    constexpr uint64_t put(uint64_t value) const { return (value & max()) << lsb; }
};

}  // namespace helios::formats
