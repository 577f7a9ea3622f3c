// SPDX-License-Identifier: Apache-2.0
// Writes rtl/common/helios_formats.vh, the RTL's view of the word formats, from the C++
// definitions.
//
//   helios_gen_formats_vh --write rtl/common/helios_formats.vh   (cmake --build build -t
//   formats-vh) helios_gen_formats_vh --check rtl/common/helios_formats.vh
//
// --check exits 1 if the file differs from what the definitions give (a ctest runs it), so an
// edit on either side alone fails the regression.
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "helios/formats/color.hpp"
#include "helios/formats/framing.hpp"
#include "helios/formats/harris.hpp"
#include "helios/formats/tm.hpp"

namespace {

namespace hf = helios::formats;

struct Entry {
    std::string name;
    unsigned lsb = 0;
    unsigned width = 0;
    bool is_word = false;  // a whole word's width: NAME_W only
};

template <class F>
Entry field(const char* name) {
    return {name, F::lsb, F::width, false};
}
Entry word(const char* name, unsigned bits) {
    return {name, 0, bits, true};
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
          field<tm::TagPe>("TM_TAG_PE"), field<tm::TagLast>("TM_TAG_LAST")}},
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
    };
}

std::string generate() {
    std::ostringstream os;
    os << "// SPDX-License-Identifier: Apache-2.0\n"
          "// Word formats that cross a core boundary, as localparams: generated from formats/ "
          "by helios_gen_formats_vh, do not edit.\n"
          "//\n"
          "// `include inside a module body (no include guard: each module needs its own copy).\n"
          "// A field NAME is word[NAME_LSB +: NAME_W]; a word NAME has NAME_W bits.\n";
    for (const Section& s : sections()) {
        os << "\n// " << s.title << "\n";
        for (const Entry& e : s.entries) {
            if (!e.is_word) os << "localparam integer " << e.name << "_LSB = " << e.lsb << ";\n";
            os << "localparam integer " << e.name << "_W = " << e.width << ";\n";
        }
    }
    return os.str();
}

}  // namespace

int main(int argc, char** argv) {
    const std::string text = generate();
    if (argc == 1) {
        std::cout << text;
        return 0;
    }
    if (argc == 3 && std::string(argv[1]) == "--write") {
        std::ofstream out(argv[2]);
        out << text;
        if (!out) {
            std::cerr << "helios_gen_formats_vh: cannot write " << argv[2] << "\n";
            return 1;
        }
        return 0;
    }
    if (argc == 3 && std::string(argv[1]) == "--check") {
        std::ifstream in(argv[2]);
        std::stringstream have;
        have << in.rdbuf();
        if (!in && !in.eof()) {
            std::cerr << "helios_gen_formats_vh: cannot read " << argv[2] << "\n";
            return 1;
        }
        if (have.str() != text) {
            std::cerr << "helios_gen_formats_vh: " << argv[2]
                      << " differs from formats/: regenerate it with "
                         "`cmake --build build -t formats-vh`\n";
            return 1;
        }
        return 0;
    }
    std::cerr << "usage: helios_gen_formats_vh [--write FILE | --check FILE]\n";
    return 2;
}
