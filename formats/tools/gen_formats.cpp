// SPDX-License-Identifier: Apache-2.0
// Writes rtl/common/helios_formats.vh, the RTL's view of the word formats, from the C++
// definitions.
//
//   helios_gen_formats_vh --write rtl/common/helios_formats.vh   (cmake --build build -t
//   formats-vh) helios_gen_formats_vh --check rtl/common/helios_formats.vh
//
// --check exits 1 if the file differs from what the definitions give (a ctest runs it), so an
// edit on either side alone fails the regression.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "helios/formats/camera.hpp"
#include "helios/formats/color.hpp"
#include "helios/formats/framing.hpp"
#include "helios/formats/harris.hpp"
#include "helios/formats/registers.hpp"
#include "helios/formats/sram.hpp"
#include "helios/formats/tm.hpp"

namespace {

namespace hf = helios::formats;

// A field gives NAME_LSB and NAME_W, a word NAME_W only, a constant NAME itself (a code or an
// index the RTL compares with).
enum class Kind { kField, kWord, kConstant };

struct Entry {
    std::string name;
    unsigned lsb = 0;
    unsigned width = 0;  // the constant's value for kConstant
    Kind kind = Kind::kField;
};

template <class F>
Entry field(const char* name) {
    return {name, F::lsb, F::width, Kind::kField};
}
Entry word(const char* name, unsigned bits) {
    return {name, 0, bits, Kind::kWord};
}
Entry constant(const char* name, unsigned value) {
    return {name, 0, value, Kind::kConstant};
}

struct Section {
    std::string title;
    std::vector<Entry> entries;
};

std::vector<Section> sections() {
    using namespace hf;
    return {
        {"frame_err_o of every raster framer: sticky stream-error flags; overflow_count_o of every "
         "core that drops words (docs/framing.md)",
         {word("FRAME_ERR", framing::kErrBits), field<framing::ErrSofEarly>("FRAME_ERR_SOF_EARLY"),
          field<framing::ErrEolEarly>("FRAME_ERR_EOL_EARLY"),
          field<framing::ErrEolLate>("FRAME_ERR_EOL_LATE"),
          field<framing::ErrSofLate>("FRAME_ERR_SOF_LATE"),
          field<framing::ErrSize>("FRAME_ERR_SIZE"),
          word("OVERFLOW_COUNT", framing::kOverflowCountBits)}},
        {"harris_core m_axis_feat: {strength, x, y}, then the marker {0, count} "
         "(docs/harris.md section 2); m_axis_strength: {0, strength}",
         {word("HARRIS_FEAT", harris::kWordBits), field<harris::FeatY>("HARRIS_FEAT_Y"),
          field<harris::FeatX>("HARRIS_FEAT_X"), field<harris::FeatStrength>("HARRIS_FEAT_S"),
          field<harris::MarkerCount>("HARRIS_MARKER_COUNT"),
          word("HARRIS_STRENGTH", harris::kStrengthWordBits),
          field<harris::StrengthValue>("HARRIS_STRENGTH_S")}},
        {"Inside harris_core: the tag of every pipeline item {in_image, y, x}",
         {word("HARRIS_TAG", harris::kTagBits), field<harris::TagX>("HARRIS_TAG_X"),
          field<harris::TagY>("HARRIS_TAG_Y"), field<harris::TagInImage>("HARRIS_TAG_IN")}},
        {"tm_core m_axis_pair: three 64-bit beats per pair, then the marker (docs/tm.md section 3)",
         {word("TM_BEAT", tm::kBeatBits), field<tm::PairNbrValid>("TM_PAIR_NBRV"),
          field<tm::PairSsd>("TM_PAIR_SSD"), field<tm::PairY2>("TM_PAIR_Y2"),
          field<tm::PairX2>("TM_PAIR_X2"), field<tm::PairY>("TM_PAIR_Y"),
          field<tm::PairX>("TM_PAIR_X"), field<tm::PairNbrLo>("TM_PAIR_NBR_LO"),
          field<tm::PairNbrHi>("TM_PAIR_NBR_HI"), field<tm::MarkerPairs>("TM_MARKER_PAIRS"),
          field<tm::MarkerDropped>("TM_MARKER_DROPPED")}},
        {"Inside tm_core: a PE's result bus and the job tag it carries (docs/tm.md section 5)",
         {word("TM_PE_RES", tm::kPeResBits), field<tm::PeResMeta>("TM_PE_RES_META"),
          field<tm::PeResNbrValid>("TM_PE_RES_NBRV"), field<tm::PeResNbr>("TM_PE_RES_NBR"),
          field<tm::PeResSsd>("TM_PE_RES_SSD"), field<tm::PeResV>("TM_PE_RES_V"),
          field<tm::PeResU>("TM_PE_RES_U"), field<tm::PeNbrDown>("TM_PE_NBR_DOWN"),
          field<tm::PeNbrUp>("TM_PE_NBR_UP"), field<tm::PeNbrRight>("TM_PE_NBR_RIGHT"),
          field<tm::PeNbrLeft>("TM_PE_NBR_LEFT"), word("TM_PE_META", tm::kPeMetaBits),
          field<tm::PeMetaBy>("TM_PE_META_BY"), field<tm::PeMetaBx>("TM_PE_META_BX"),
          field<tm::PeMetaY>("TM_PE_META_Y"), field<tm::PeMetaX>("TM_PE_META_X")}},
        {"Inside tm_core: the dispatcher's SRAM read tag",
         {word("TM_TAG", tm::kTagBits), field<tm::TagWord>("TM_TAG_WORD"),
          field<tm::TagRow>("TM_TAG_ROW"), field<tm::TagTmpl>("TM_TAG_TMPL"),
          field<tm::TagPe>("TM_TAG_PE"), field<tm::TagLast>("TM_TAG_LAST"),
          field<tm::TagOff>("TM_TAG_OFF")}},
        {"Camera pixel RGB565 {R, G, B}; rgb565_to_hsv output {V, S, H} (docs/color.md)",
         {word("RGB565", color::kRgb565Bits), field<color::Rgb565B>("RGB565_B"),
          field<color::Rgb565G>("RGB565_G"), field<color::Rgb565R>("RGB565_R"),
          word("HSV", color::kHsvBits), field<color::HsvH>("HSV_H"), field<color::HsvS>("HSV_S"),
          field<color::HsvV>("HSV_V")}},
        {"streak_finder m_axis: records {color, y, x_start, x_end}, then the frame's end "
         "{dropped, 0, count} (docs/color.md section 3.3)",
         {word("STREAK", color::kStreakWordBits), field<color::StreakXEnd>("STREAK_XE"),
          field<color::StreakXStart>("STREAK_XS"), field<color::StreakY>("STREAK_Y"),
          field<color::StreakColor>("STREAK_COLOR"),
          field<color::FrameEndCount>("STREAK_END_COUNT"),
          field<color::FrameEndDropped>("STREAK_END_DROPPED")}},
        {"Camera front end (docs/camera.md): the sensor word, pattern_i {red row, red column}, the "
         "channel index c of an {R, G, B} word (channel c at [c*DATA_W +: DATA_W]), U4.8 gains",
         {word("CAM_SENSOR", camera::kSensorBits), word("CAM_PATTERN", camera::kPatternBits),
          field<camera::PatternRedX>("CAM_PATTERN_RED_X"),
          field<camera::PatternRedY>("CAM_PATTERN_RED_Y"),
          constant("CAM_BAYER_RGGB", camera::pattern_code(camera::BayerPattern::kRggb)),
          constant("CAM_BAYER_GRBG", camera::pattern_code(camera::BayerPattern::kGrbg)),
          constant("CAM_BAYER_GBRG", camera::pattern_code(camera::BayerPattern::kGbrg)),
          constant("CAM_BAYER_BGGR", camera::pattern_code(camera::BayerPattern::kBggr)),
          constant("CAM_RGB_B", camera::kRgbChannelB), constant("CAM_RGB_G", camera::kRgbChannelG),
          constant("CAM_RGB_R", camera::kRgbChannelR), word("CAM_GAIN", camera::kGainBits),
          constant("CAM_GAIN_FRAC", camera::kGainFracBits),
          constant("CAM_GAIN_ONE", camera::kGainOne)}},
    };
}

std::string formats_vh() {
    std::ostringstream os;
    os << "// SPDX-License-Identifier: Apache-2.0\n"
          "// Word formats that cross a core boundary, as localparams: generated from formats/ "
          "by helios_gen_formats, do not edit.\n"
          "//\n"
          "// `include inside a module body (no include guard: each module needs its own copy).\n"
          "// A field NAME is word[NAME_LSB +: NAME_W]; a word NAME has NAME_W bits; a constant "
          "NAME is a code.\n";
    for (const Section& s : sections()) {
        os << "\n// " << s.title << "\n";
        for (const Entry& e : s.entries) {
            if (e.kind == Kind::kConstant) {
                os << "localparam integer " << e.name << " = " << e.width << ";\n";
                continue;
            }
            if (e.kind == Kind::kField)
                os << "localparam integer " << e.name << "_LSB = " << e.lsb << ";\n";
            os << "localparam integer " << e.name << "_W = " << e.width << ";\n";
        }
    }
    return os.str();
}

std::string hex(uint32_t v, int digits = 3) {
    char b[16];
    std::snprintf(b, sizeof b, "0x%0*X", digits, v);
    return b;
}

const char* access_name(hf::regs::Access a) {
    switch (a) {
        case hf::regs::Access::kRO:
            return "RO";
        case hf::regs::Access::kRW:
            return "RW";
        case hf::regs::Access::kW1C:
            return "W1C";
        case hf::regs::Access::kWO:
            return "WO";
        case hf::regs::Access::kRPop:
            return "RO, pop";
    }
    return "?";
}

// Register offsets (REG_<NAME>), fields (REG_<NAME>_<FIELD>_LSB/_W, _RST for constant resets)
// and the SRAM map, for rtl/system.
std::string regs_vh() {
    namespace hr = hf::regs;
    std::ostringstream os;
    os << "// SPDX-License-Identifier: Apache-2.0\n"
          "// The system top's register map and SRAM map, as localparams: generated from "
          "formats/ by helios_gen_formats, do not edit.\n"
          "//\n"
          "// `include inside a module body. REG_<NAME> is a byte offset; a field is\n"
          "// REG_<NAME>_<FIELD>_LSB +: _W, and _RST is its reset value where that is a "
          "constant.\n\n";
    os << "localparam integer REG_ADDR_W = " << hr::kAddrBits << ";\n";
    os << "localparam integer REG_COLOR_BASE = " << hr::kColorBase << ";\n";
    os << "localparam integer REG_COLOR_STRIDE = " << hr::kColorStride << ";\n";
    os << "localparam integer REG_MAX_COLORS = " << hr::kMaxColors << ";\n";
    os << "localparam integer REG_IRQ_CAUSES = " << hr::kIrqCauses << ";\n";
    os << "localparam integer REG_MODE_HOVER = " << hr::kModeHover << ";\n";
    os << "localparam integer REG_MODE_TARGET = " << hr::kModeTarget << ";\n";
    os << "localparam integer REG_MODE_BOTH = " << hr::kModeBoth << ";\n";
    os << "localparam integer REG_SOURCE_RGB565 = " << hr::kSourceRgb565 << ";\n";
    os << "localparam integer REG_SOURCE_SENSOR = " << hr::kSourceSensor << ";\n";
    for (const hr::RegDesc& r : hr::kRegisters) {
        const std::string name = r.name;
        const bool color = name.rfind("COLOR", 0) == 0;
        if (color && name.substr(0, 6) != "COLOR0") continue;  // one set: offsets by stride
        const std::string reg = color ? "COLOR_" + name.substr(7) : name;
        os << "\n// " << r.name << " (" << access_name(r.access) << "): " << r.doc << "\n";
        os << "localparam integer REG_" << reg << " = 'h" << std::hex << r.offset << std::dec
           << ";\n";
        for (const hr::FieldDesc& f : r.fields) {
            const std::string fn = "REG_" + reg + "_" + f.name;
            os << "localparam integer " << fn << "_LSB = " << f.lsb << ";\n";
            os << "localparam integer " << fn << "_W = " << f.width << ";\n";
            if (f.reset_kind == hr::Reset::kValue)
                os << "localparam [" << f.width - 1 << ":0] " << fn << "_RST = " << f.width << "'d"
                   << f.reset << ";\n";
        }
    }
    namespace hs = hf::sram;
    os << "\n// SRAM map (docs/system.md): the image ring and the pair-list banks.\n";
    os << "localparam integer SRAM_ADDR_W = " << hs::kAddrBits << ";\n";
    os << "localparam integer SRAM_RING_SLOTS_LOG2 = " << hs::kRingSlotsLog2 << ";\n";
    os << "localparam integer SRAM_PAIR_BANK0 = " << hs::kPairBank0 << ";\n";
    os << "localparam integer SRAM_PAIR_BANK_WORDS = " << hs::kPairBankWords << ";\n";
    os << "localparam integer SRAM_PAIR_WORDS = " << hs::kPairWords << ";\n";
    os << "localparam integer SRAM_PAIRS_PER_BANK = " << hs::kPairsPerBank << ";\n";
    os << "localparam integer SRAM_MASK_BANK0 = " << hs::kMaskBank0 << ";\n";
    os << "localparam integer SRAM_MASK_BANK_WORDS = " << hs::kMaskBankWords << ";\n";
    os << "localparam integer SRAM_ROW_WORDS = " << hs::kRowWords << ";\n";
    return os.str();
}

std::string field_reset_text(const hf::regs::FieldDesc& f) {
    namespace hr = hf::regs;
    switch (f.reset_kind) {
        case hr::Reset::kValue:
            return std::to_string(f.reset);
        case hr::Reset::kMaxWidth:
            return "MAX_W";
        case hr::Reset::kMaxHeight:
            return "MAX_H";
        case hr::Reset::kPes:
            return "P";
        case hr::Reset::kColors:
            return "COLORS";
        case hr::Reset::kPqN:
            return "PQ_N";
        case hr::Reset::kSramLat:
            return "SRAM_LAT";
        case hr::Reset::kCamera:
            return "CAMERA";
    }
    return "?";
}

std::string registers_md() {
    namespace hr = hf::regs;
    std::ostringstream os;
    os << "# Register map of `helios_top`\n\n"
          "<!-- Generated from formats/include/helios/formats/registers.hpp by "
          "helios_gen_formats: edit that file, then `cmake --build build -t "
          "formats-generated`. -->\n\n"
          "AXI4-Lite, 32-bit data, "
       << hr::kAddrBits
       << "-bit byte addresses (a 4 KiB window), little-endian. Reserved bits read 0 and "
          "ignore writes. Writes to RO registers are ignored and answered OKAY; reads of WO "
          "registers return 0. An address that is not listed, a color register at or above the "
          "build's COLORS, or a read of an empty FIFO (`RO, pop`) is answered SLVERR. RW "
          "registers honour WSTRB byte by byte; a W1C byte without its strobe is left alone. "
          "`docs/system.md` says when software reads what; `tb/system` tests every register "
          "from this same table (reset value, access, width, reserved bits).\n\n"
          "CONTROL.MODE decides what runs: 0 hover (gray, Harris, the template matcher and the "
          "priority queue as their enables say; the color path off), 1 target (the color path "
          "as COLOR_EN says; Harris and its consumers off), 2 and 3 both (every core as its "
          "enable says). Enables and mode are sampled with each camera frame's first pixel, so "
          "a core sees whole frames only.\n\n"
          "| offset | name | access | reset | description |\n"
          "| --- | --- | --- | --- | --- |\n";
    const hr::BuildParams defaults{};
    for (const hr::RegDesc& r : hr::kRegisters) {
        bool constant = true;
        for (const hr::FieldDesc& f : r.fields) constant &= f.reset_kind == hr::Reset::kValue;
        const std::string reset = constant ? hex(hr::reset_value(r, defaults), 8) : "build";
        os << "| " << hex(r.offset) << " | " << r.name << " | " << access_name(r.access) << " | "
           << reset << " | " << r.doc << " |\n";
    }
    os << "\n## Fields\n";
    for (const hr::RegDesc& r : hr::kRegisters) {
        const std::string name = r.name;
        if (name.rfind("COLOR", 0) == 0 && name.substr(0, 6) != "COLOR0") continue;
        os << "\n### " << (name.rfind("COLOR0", 0) == 0 ? "COLORc" + name.substr(6) : name) << " ("
           << hex(r.offset) << (name.rfind("COLOR0", 0) == 0 ? " + 0x10 c" : "") << ", "
           << access_name(r.access) << ")\n\n"
           << "| bits | field | reset | meaning |\n| --- | --- | --- | --- |\n";
        for (const hr::FieldDesc& f : r.fields) {
            const std::string bits =
                f.width == 1 ? std::to_string(f.lsb)
                             : std::to_string(f.lsb + f.width - 1) + ":" + std::to_string(f.lsb);
            os << "| " << bits << " | " << f.name << " | " << field_reset_text(f) << " | " << f.doc
               << " |\n";
        }
    }
    return os.str();
}

struct Output {
    const char* path;  // relative to the source root
    std::string text;
};

std::vector<Output> outputs() {
    return {{"rtl/common/helios_formats.vh", formats_vh()},
            {"rtl/system/helios_regs.vh", regs_vh()},
            {"docs/registers.md", registers_md()}};
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 3 || (std::string(argv[1]) != "--write" && std::string(argv[1]) != "--check")) {
        std::cerr << "usage: helios_gen_formats --write ROOT | --check ROOT\n";
        return 2;
    }
    const bool write = std::string(argv[1]) == "--write";
    const std::filesystem::path root(argv[2]);
    int rc = 0;
    for (const Output& o : outputs()) {
        const std::filesystem::path p = root / o.path;
        if (write) {
            std::filesystem::create_directories(p.parent_path());
            std::ofstream out(p);
            out << o.text;
            if (!out) {
                std::cerr << "helios_gen_formats: cannot write " << p << "\n";
                return 1;
            }
            continue;
        }
        std::ifstream in(p);
        std::stringstream have;
        have << in.rdbuf();
        if (!in.is_open() || have.str() != o.text) {
            std::cerr << "helios_gen_formats: " << o.path
                      << " differs from formats/: regenerate it with `cmake --build build -t "
                         "formats-generated`\n";
            rc = 1;
        }
    }
    return rc;
}
