// SPDX-License-Identifier: Apache-2.0
// The system top's register map (AXI4-Lite, 32-bit): every offset, field, access and reset value,
// once.
#pragma once

#include <array>
#include <cstdint>
#include <span>

#include "helios/formats/camera.hpp"
#include "helios/formats/field.hpp"

// rtl/system/helios_regs.vh (the RTL decode's localparams) and docs/registers.md are generated
// from this file by formats/tools/gen_formats.cpp; tb/system's register tests walk kRegisters.
namespace helios::formats::regs {

enum class Access {
    kRO,    // read only; writes are ignored (OKAY)
    kRW,    // read/write, byte strobes honoured
    kW1C,   // read; writing 1 clears a bit
    kWO,    // write only (a pulse or a push); reads return 0
    kRPop,  // read only, a read takes the next word of a FIFO (SLVERR when it is empty)
};

// A field's reset value may be a build parameter of the top rather than a constant.
enum class Reset { kValue, kMaxWidth, kMaxHeight, kPes, kColors, kPqN, kSramLat, kCamera };

struct FieldDesc {
    const char* name;
    unsigned lsb;
    unsigned width;
    uint32_t reset;
    const char* doc;
    Reset reset_kind = Reset::kValue;
};

struct RegDesc {
    const char* name;
    uint32_t offset;
    Access access;
    std::span<const FieldDesc> fields;
    const char* doc;
};

template <class F>
constexpr FieldDesc field(const char* name, uint32_t reset, const char* doc,
                          Reset kind = Reset::kValue) {
    return {name, F::lsb, F::width, reset, doc, kind};
}

inline constexpr unsigned kAddrBits = 12;         // 4 KiB window
inline constexpr uint32_t kIdValue = 0x48454C49;  // "HELI"
inline constexpr uint32_t kVersionMajor = 1;
inline constexpr uint32_t kVersionMinor = 3;  // 1: ERR_TOP, CNT_*; 2: the mask; 3: the camera
inline constexpr unsigned kMaxColors = 8;
inline constexpr uint32_t kColorStride = 0x10;

// ---- Offsets ------------------------------------------------------------------------------
inline constexpr uint32_t kId = 0x000;
inline constexpr uint32_t kVersion = 0x004;
inline constexpr uint32_t kBuild = 0x008;
inline constexpr uint32_t kMaxSize = 0x00C;
inline constexpr uint32_t kControl = 0x010;
inline constexpr uint32_t kStatus = 0x014;
inline constexpr uint32_t kFrameWidth = 0x018;
inline constexpr uint32_t kFrameHeight = 0x01C;
inline constexpr uint32_t kIrqStatus = 0x020;
inline constexpr uint32_t kIrqEnable = 0x024;
inline constexpr uint32_t kHarrisThreshold = 0x030;
inline constexpr uint32_t kHarrisNms = 0x034;
inline constexpr uint32_t kHarrisFeatures = 0x038;
inline constexpr uint32_t kPqMinDist = 0x040;
inline constexpr uint32_t kTmSearchDx = 0x050;
inline constexpr uint32_t kTmSearchDy = 0x054;
inline constexpr uint32_t kPairsCount = 0x058;
inline constexpr uint32_t kPairsDropped = 0x05C;
inline constexpr uint32_t kPairsAddr = 0x060;
inline constexpr uint32_t kPairsLost = 0x064;
inline constexpr uint32_t kPairsFrame = 0x068;
inline constexpr uint32_t kTmPredA = 0x06C;
inline constexpr uint32_t kTmPredB = 0x070;
inline constexpr uint32_t kMaskAddr = 0x074;
inline constexpr uint32_t kColorBase = 0x080;  // color c: kColorBase + c * kColorStride + 0/4/8
constexpr uint32_t color_h(unsigned c) {
    return kColorBase + c * kColorStride + 0x0;
}
constexpr uint32_t color_s(unsigned c) {
    return kColorBase + c * kColorStride + 0x4;
}
constexpr uint32_t color_v(unsigned c) {
    return kColorBase + c * kColorStride + 0x8;
}
inline constexpr uint32_t kErrHarris = 0x100;
inline constexpr uint32_t kErrTm = 0x104;
inline constexpr uint32_t kErrStreak = 0x108;
inline constexpr uint32_t kErrPq = 0x10C;
inline constexpr uint32_t kErrClear = 0x110;
inline constexpr uint32_t kErrTop = 0x114;
inline constexpr uint32_t kCntFrames = 0x120;
inline constexpr uint32_t kCntFeatures = 0x124;
inline constexpr uint32_t kCntPairs = 0x128;
inline constexpr uint32_t kCntTmDropped = 0x12C;
inline constexpr uint32_t kCntTmOverflow = 0x130;
inline constexpr uint32_t kCntStreaks = 0x134;
inline constexpr uint32_t kCntStreakDropped = 0x138;
inline constexpr uint32_t kCntCamStall = 0x13C;
inline constexpr uint32_t kCntClear = 0x140;
inline constexpr uint32_t kCntListLost = 0x144;
inline constexpr uint32_t kCntCamErrors = 0x148;
inline constexpr uint32_t kCntUartLost = 0x14C;
inline constexpr uint32_t kCntMaskDropped = 0x150;
inline constexpr uint32_t kListData = 0x180;
inline constexpr uint32_t kListLevel = 0x184;
inline constexpr uint32_t kStreakData = 0x190;
inline constexpr uint32_t kStreakEnd = 0x194;
inline constexpr uint32_t kStreakEndWords = 0x198;
inline constexpr uint32_t kStreakLevel = 0x19C;
inline constexpr uint32_t kUartTx = 0x1A0;
inline constexpr uint32_t kUartStatus = 0x1A4;
inline constexpr uint32_t kUartDiv = 0x1A8;
inline constexpr uint32_t kCamControl = 0x1B0;
inline constexpr uint32_t kCamGainR = 0x1B4;
inline constexpr uint32_t kCamGainG = 0x1B8;
inline constexpr uint32_t kCamGainB = 0x1BC;
inline constexpr uint32_t kErrCam = 0x1C0;
inline constexpr uint32_t kCamSize = 0x1C4;
inline constexpr uint32_t kCamFrames = 0x1C8;
inline constexpr uint32_t kCamBad = 0x1CC;

// ---- Fields -------------------------------------------------------------------------------
using Whole = Field<0, 32>;
using VersionPatch = Field<0, 16>;
using VersionMinor = Field<16, 8>;
using VersionMajor = Field<24, 8>;
using BuildPes = Field<0, 4>;
using BuildColors = Field<4, 4>;
using BuildPqN = Field<8, 8>;
using BuildSramLat = Field<16, 4>;
using BuildCamera = Field<20, 1>;
using MaxSizeW = Field<0, 11>;
using MaxSizeH = Field<16, 10>;
using ControlHarrisEn = Field<0, 1>;
using ControlTmEn = Field<1, 1>;
using ControlPqEn = Field<2, 1>;
using ControlColorEn = Field<3, 1>;
using ControlMaskEn = Field<4, 1>;
using ControlMode = Field<8, 2>;
using ControlSoftReset = Field<31, 1>;
using StatusCamActive = Field<0, 1>;
using StatusUartBusy = Field<1, 1>;
using FrameWidth = Field<0, 11>;
using FrameHeight = Field<0, 10>;
using IrqFrameDone = Field<0, 1>;
using IrqFeaturesDone = Field<1, 1>;
using IrqPairsDone = Field<2, 1>;
using IrqListReady = Field<3, 1>;
using IrqStreaksReady = Field<4, 1>;
using IrqError = Field<5, 1>;
using IrqMaskReady = Field<6, 1>;
// Every interrupt cause: IRQ_STATUS and IRQ_ENABLE bits [kIrqCauses-1:0].
inline constexpr unsigned kIrqCauses = 7;
inline constexpr uint32_t kIrqAll = (1u << kIrqCauses) - 1;
using HarrisThreshold = Field<0, 13>;
using HarrisNms = Field<0, 1>;
using Count19 = Field<0, 19>;
using PqMinDist = Field<0, 11>;
using TmSearchDx = Field<0, 11>;
using TmSearchDy = Field<0, 10>;
using TmPred = Field<0, 16>;  // helios::formats::tm::kPredBits, Q0.16
using SramAddr = Field<0, 20>;
using ColorLo = Field<0, 8>;
using ColorHi = Field<8, 8>;
using ColorEn = Field<31, 1>;
using ErrFrame = Field<0, 5>;  // helios::formats::framing layout
using ErrTmMarkerLost = Field<5, 1>;
using ErrPq = Field<0, 3>;
using ErrClearHarris = Field<0, 1>;
using ErrClearTm = Field<1, 1>;
using ErrClearStreak = Field<2, 1>;
using ErrClearPq = Field<3, 1>;
using ErrClearTop = Field<4, 1>;
using ErrClearCam = Field<5, 1>;
using ErrTopCamera = Field<0, 5>;  // helios::formats::framing layout
using ErrTopListLost = Field<8, 1>;
using ErrTopUartLost = Field<9, 1>;
using ErrTopStreakLost = Field<10, 1>;
using CntClearAll = Field<0, 1>;
using ListLevel = Field<0, 8>;
using StreakEndDropped = Field<31, 1>;
using StreakEndCount = Field<0, 24>;
using StreakEndWords = Field<0, 16>;
using StreakLevelRecords = Field<0, 16>;
using StreakLevelEnds = Field<16, 8>;
using UartByte = Field<0, 8>;
using UartLevel = Field<0, 6>;
using UartFull = Field<8, 1>;
using UartBusy = Field<9, 1>;
using UartDiv = Field<0, 16>;
using CamControlSource = Field<0, 1>;
using CamControlPattern = Field<8, camera::kPatternBits>;  // formats::camera::pattern_code
using CamGain = Field<0, camera::kGainBits>;               // U4.8, formats::camera
using ErrCamSensor = Field<0, 5>;                          // helios::formats::framing layout
using ErrCamOverflow = Field<5, 1>;
using ErrCamDemosaic = Field<8, 5>;
using CamSizeW = Field<0, 11>;
using CamSizeH = Field<16, 10>;
using CamFrames = Field<0, 16>;
using CamBadFrames = Field<0, 16>;
using CamBadLines = Field<16, 16>;

// CAM_CONTROL.SOURCE: where the camera frames come from.
inline constexpr uint32_t kSourceRgb565 = 0;  // the RGB565 stream s_axis_cam
inline constexpr uint32_t kSourceSensor = 1;  // the MT9V022 bus through the camera front end

// CONTROL.MODE: what feeds software (an enable bit only matters where the mode allows it).
inline constexpr uint32_t kModeHover = 0;   // Harris, template matcher / priority queue
inline constexpr uint32_t kModeTarget = 1;  // the color path
inline constexpr uint32_t kModeBoth = 2;    // everything enabled in CONTROL (3 is the same)

// The UART divisor for 115,200 baud at 100 MHz (clocks per bit).
inline constexpr uint32_t kUartDivDefault = 868;

// ---- The map ------------------------------------------------------------------------------
namespace detail {
inline constexpr std::array kIdFields{
    field<Whole>("ID", kIdValue, "\"HELI\": a Helios vision top")};
inline constexpr std::array kVersionFields{
    field<VersionPatch>("PATCH", 0, "patch level"),
    field<VersionMinor>("MINOR", kVersionMinor, "register-map additions"),
    field<VersionMajor>("MAJOR", kVersionMajor, "incompatible register-map changes")};
inline constexpr std::array kBuildFields{
    field<BuildPes>("PES", 0, "template-matcher processing elements (P)", Reset::kPes),
    field<BuildColors>("COLORS", 0, "colors the color path segments", Reset::kColors),
    field<BuildPqN>("PQ_N", 0, "priority-queue depth", Reset::kPqN),
    field<BuildSramLat>("SRAM_LAT", 0, "SRAM read latency in cycles", Reset::kSramLat),
    field<BuildCamera>("CAMERA", 0, "the camera front end (sensor bus input) is built in",
                       Reset::kCamera)};
inline constexpr std::array kMaxSizeFields{
    field<MaxSizeW>("MAX_W", 0, "largest frame width", Reset::kMaxWidth),
    field<MaxSizeH>("MAX_H", 0, "largest frame height", Reset::kMaxHeight)};
inline constexpr std::array kControlFields{
    field<ControlHarrisEn>("HARRIS_EN", 1, "gray + Harris (and with it the feature consumers)"),
    field<ControlTmEn>("TM_EN", 1, "template matcher: pairs into SRAM"),
    field<ControlPqEn>("PQ_EN", 0, "priority queue: the list into its FIFO"),
    field<ControlColorEn>("COLOR_EN", 1, "color path: streaks into their FIFO"),
    field<ControlMaskEn>("MASK_EN", 0,
                         "color mask: each pixel's labels into SRAM (with COLOR_EN; MASK_ADDR)"),
    field<ControlMode>("MODE", kModeBoth, "0 hover, 1 target, 2 or 3 both (see below)"),
    field<ControlSoftReset>("SOFT_RESET", 0,
                            "write 1: reset every core and FIFO for one cycle (reads 0)")};
inline constexpr std::array kStatusFields{
    field<StatusCamActive>("CAM_ACTIVE", 0, "a camera frame is being received"),
    field<StatusUartBusy>("UART_BUSY", 0, "the UART is sending or has bytes queued")};
inline constexpr std::array kFrameWidthFields{field<FrameWidth>(
    "WIDTH", 0, "frame width, sampled with each frame's first pixel", Reset::kMaxWidth)};
inline constexpr std::array kFrameHeightFields{field<FrameHeight>(
    "HEIGHT", 0, "frame height, sampled with each frame's first pixel", Reset::kMaxHeight)};
inline constexpr std::array kIrqFields{
    field<IrqFrameDone>("FRAME_DONE", 0, "the camera frame's last pixel was taken"),
    field<IrqFeaturesDone>("FEATURES_DONE", 0, "Harris finished a frame (HARRIS_FEATURES)"),
    field<IrqPairsDone>("PAIRS_DONE", 0, "a pair list is in SRAM (PAIRS_*)"),
    field<IrqListReady>("LIST_READY", 0, "a priority-queue list is in LIST_DATA"),
    field<IrqStreaksReady>("STREAKS_READY", 0, "a frame's streaks are in STREAK_*"),
    field<IrqError>("ERROR", 0, "an ERR_* register went from 0 to non-zero"),
    field<IrqMaskReady>("MASK_READY", 0, "a frame's color mask is in SRAM (MASK_ADDR)")};
inline constexpr std::array kHarrisThresholdFields{
    field<HarrisThreshold>("THRESHOLD", 0, "features need strength > THRESHOLD")};
inline constexpr std::array kHarrisNmsFields{
    field<HarrisNms>("NMS", 1, "3x3 non-maximum suppression")};
inline constexpr std::array kHarrisFeaturesFields{
    field<Count19>("COUNT", 0, "features of the last frame Harris finished")};
inline constexpr std::array kPqMinDistFields{
    field<PqMinDist>("MIN_DIST", 12, "minimum Manhattan distance between kept features")};
inline constexpr std::array kTmSearchDxFields{
    field<TmSearchDx>("DX", 0, "signed search-centre offset in x (feature prediction)")};
inline constexpr std::array kTmSearchDyFields{
    field<TmSearchDy>("DY", 0, "signed search-centre offset in y")};
inline constexpr std::array kTmPredAFields{
    field<TmPred>("A", 0, "signed Q0.16: scale cos(theta) - 1 of the predicted step")};
inline constexpr std::array kTmPredBFields{
    field<TmPred>("B", 0, "signed Q0.16: scale sin(theta) of the predicted step")};
inline constexpr std::array kPairsCountFields{
    field<Count19>("COUNT", 0, "pairs of the last list (the marker's count)")};
inline constexpr std::array kPairsDroppedFields{
    field<Count19>("COUNT", 0, "features of that frame dropped (template or area off the image)")};
inline constexpr std::array kPairsAddrFields{
    field<SramAddr>("ADDR", 0, "SRAM word address of the last list (6 words a pair)")};
inline constexpr std::array kPairsLostFields{
    field<Count19>("COUNT", 0, "pairs of the last list that did not fit its SRAM bank")};
inline constexpr std::array kPairsFrameFields{field<Whole>(
    "LISTS", 0,
    "lists completed since reset: the last one matched camera frame LISTS-1's features in frame "
    "LISTS")};
inline constexpr std::array kMaskAddrFields{
    field<SramAddr>("ADDR", 0, "SRAM word address of the last complete color mask")};
inline constexpr std::array kColorHFields{
    field<ColorLo>("H_LO", 0, "hue lower bound (0..179), inclusive"),
    field<ColorHi>("H_HI", 179, "hue upper bound; H_LO > H_HI wraps through 0"),
    field<ColorEn>("EN", 0, "this color is segmented")};
inline constexpr std::array kColorSFields{
    field<ColorLo>("S_LO", 0, "saturation lower bound, inclusive"),
    field<ColorHi>("S_HI", 255, "saturation upper bound, inclusive")};
inline constexpr std::array kColorVFields{
    field<ColorLo>("V_LO", 0, "value lower bound, inclusive"),
    field<ColorHi>("V_HI", 255, "value upper bound, inclusive")};
inline constexpr std::array kErrFrameFields{
    field<ErrFrame>("FRAME", 0, "sticky stream errors, docs/framing.md layout")};
inline constexpr std::array kErrTmFields{
    field<ErrFrame>("FRAME", 0, "sticky image-stream errors, docs/framing.md layout"),
    field<ErrTmMarkerLost>("MARKER_LOST", 0,
                           "an end-of-frame marker found the FIFO full and waited (never lost)")};
inline constexpr std::array kErrPqFields{field<ErrPq>(
    "FRAME", 0, "sticky {first word without tuser, tuser in mid-frame, zero strength}")};
inline constexpr std::array kErrClearFields{
    field<ErrClearHarris>("HARRIS", 0, "write 1: clear ERR_HARRIS"),
    field<ErrClearTm>("TM", 0, "write 1: clear ERR_TM and the TM overflow count"),
    field<ErrClearStreak>("STREAK", 0, "write 1: clear ERR_STREAK and the streak drop count"),
    field<ErrClearPq>("PQ", 0, "write 1: clear ERR_PQ"),
    field<ErrClearTop>("TOP", 0, "write 1: clear ERR_TOP"),
    field<ErrClearCam>("CAM", 0, "write 1: clear ERR_CAM and CAM_BAD")};
inline constexpr std::array kErrTopFields{
    field<ErrTopCamera>(
        "CAMERA", 0,
        "sticky camera-stream errors, docs/framing.md layout, against FRAME_WIDTH x "
        "FRAME_HEIGHT and the limits 8 x 8 .. MAX_W x MAX_H"),
    field<ErrTopListLost>("LIST_LOST", 0, "a priority-queue list was dropped (CNT_LIST_LOST)"),
    field<ErrTopUartLost>("UART_LOST", 0,
                          "a UART_TX write found the byte queue full (CNT_UART_LOST)"),
    field<ErrTopStreakLost>("STREAK_LOST", 0,
                            "a frame's streaks were dropped whole: STREAK_END had no room for "
                            "its end when its first word came (CNT_STREAK_DROPPED)")};
inline constexpr std::array kCounterFields{
    field<Whole>("COUNT", 0, "saturating count since reset or CNT_CLEAR")};
inline constexpr std::array kTmOverflowFields{field<Field<0, 24>>(
    "COUNT", 0, "the matcher's saturating count; cleared by ERR_CLEAR.TM, not by CNT_CLEAR")};
inline constexpr std::array kStreakDroppedFields{field<Field<0, 24>>(
    "COUNT", 0,
    "streak words the color path and STREAK_DATA lost, saturating; cleared by ERR_CLEAR.STREAK, "
    "not CNT_CLEAR")};
inline constexpr std::array kMaskDroppedFields{field<Whole>(
    "COUNT", 0, "mask words the SRAM could not take in time (saturating; CNT_CLEAR zeroes it)")};
inline constexpr std::array kCntClearFields{
    field<CntClearAll>("ALL", 0, "write 1: zero every CNT_* register")};
inline constexpr std::array kListDataFields{field<Whole>(
    "WORD", 0, "next list word: an entry {strength, x, y}, or the marker (strength 0)")};
inline constexpr std::array kListLevelFields{field<ListLevel>("LEVEL", 0, "words in LIST_DATA")};
inline constexpr std::array kStreakDataFields{
    field<Whole>("RECORD", 0, "next streak record {color, y, x_start, x_end}")};
inline constexpr std::array kStreakEndFields{
    field<StreakEndCount>("COUNT", 0, "records the frame had"),
    field<StreakEndDropped>("DROPPED", 0,
                            "some of them were lost to a full FIFO (the color path's or "
                            "STREAK_DATA)")};
inline constexpr std::array kStreakEndWordsFields{
    field<StreakEndWords>("WORDS", 0,
                          "records of the frame whose end STREAK_END returned last, queued in "
                          "STREAK_DATA ahead of any later frame's")};
inline constexpr std::array kStreakLevelFields{
    field<StreakLevelRecords>("RECORDS", 0, "words in STREAK_DATA"),
    field<StreakLevelEnds>("ENDS", 0, "frame ends in STREAK_END")};
inline constexpr std::array kUartTxFields{field<UartByte>("BYTE", 0, "byte to send (8N1)")};
inline constexpr std::array kUartStatusFields{
    field<UartLevel>("LEVEL", 0, "bytes queued"),
    field<UartFull>("FULL", 0, "queue full: writes are lost"),
    field<UartBusy>("BUSY", 0, "a byte is on the line")};
inline constexpr std::array kUartDivFields{
    field<UartDiv>("DIV", kUartDivDefault, "clocks per bit (868: 115,200 baud at 100 MHz)")};

inline constexpr std::array kCamControlFields{
    field<CamControlSource>("SOURCE", kSourceRgb565,
                            "0 the RGB565 stream, 1 the sensor bus (with BUILD.CAMERA; change it "
                            "between frames)"),
    field<CamControlPattern>("PATTERN", 0, "Bayer pattern: 0 RGGB, 1 GRBG, 2 GBRG, 3 BGGR")};
inline constexpr std::array kCamGainFields{
    field<CamGain>("GAIN", camera::kGainOne, "U4.8 colour-balance gain (256 = 1.0)")};
inline constexpr std::array kErrCamFields{
    field<ErrCamSensor>("SENSOR", 0, "sticky sensor-bus errors, docs/framing.md layout"),
    field<ErrCamOverflow>("OVERFLOW", 0, "the sensor interface's FIFO lost a pixel"),
    field<ErrCamDemosaic>("DEMOSAIC", 0, "sticky demosaicer stream errors, docs/framing.md")};
inline constexpr std::array kCamSizeFields{
    field<CamSizeW>("W", 0, "pixels of the first line of the sensor's last frame"),
    field<CamSizeH>("H", 0, "lines of the sensor's last frame")};
inline constexpr std::array kCamFramesFields{
    field<CamFrames>("COUNT", 0, "sensor frames delivered whole since reset (wraps)")};
inline constexpr std::array kCamBadFields{
    field<CamBadFrames>("FRAMES", 0, "sensor frames cut for a fault (saturating)"),
    field<CamBadLines>("LINES", 0, "sensor lines of a wrong length or place (saturating)")};

inline constexpr std::array kColorRegs = [] {
    std::array<RegDesc, 3 * kMaxColors> r{};
    constexpr const char* hn[kMaxColors] = {"COLOR0_H", "COLOR1_H", "COLOR2_H", "COLOR3_H",
                                            "COLOR4_H", "COLOR5_H", "COLOR6_H", "COLOR7_H"};
    constexpr const char* sn[kMaxColors] = {"COLOR0_S", "COLOR1_S", "COLOR2_S", "COLOR3_S",
                                            "COLOR4_S", "COLOR5_S", "COLOR6_S", "COLOR7_S"};
    constexpr const char* vn[kMaxColors] = {"COLOR0_V", "COLOR1_V", "COLOR2_V", "COLOR3_V",
                                            "COLOR4_V", "COLOR5_V", "COLOR6_V", "COLOR7_V"};
    for (unsigned c = 0; c < kMaxColors; ++c) {
        r[3 * c] = {hn[c], color_h(c), Access::kRW, kColorHFields, "color box: hue and enable"};
        r[3 * c + 1] = {sn[c], color_s(c), Access::kRW, kColorSFields, "color box: saturation"};
        r[3 * c + 2] = {vn[c], color_v(c), Access::kRW, kColorVFields, "color box: value"};
    }
    return r;
}();
}  // namespace detail

// Every register, in address order. Colors at or above the build's COLORS are unmapped.
inline constexpr auto kRegisters = [] {
    using namespace detail;
    constexpr std::array head{
        RegDesc{"ID", kId, Access::kRO, kIdFields, "identification"},
        RegDesc{"VERSION", kVersion, Access::kRO, kVersionFields, "register-map version"},
        RegDesc{"BUILD", kBuild, Access::kRO, kBuildFields, "build parameters"},
        RegDesc{"MAX_SIZE", kMaxSize, Access::kRO, kMaxSizeFields, "largest frame the build takes"},
        RegDesc{"CONTROL", kControl, Access::kRW, kControlFields,
                "core enables, mode, soft reset; enables and mode are sampled with each frame's "
                "first pixel"},
        RegDesc{"STATUS", kStatus, Access::kRO, kStatusFields, "what is in progress"},
        RegDesc{"FRAME_WIDTH", kFrameWidth, Access::kRW, kFrameWidthFields, "frame size"},
        RegDesc{"FRAME_HEIGHT", kFrameHeight, Access::kRW, kFrameHeightFields, "frame size"},
        RegDesc{"IRQ_STATUS", kIrqStatus, Access::kW1C, kIrqFields,
                "interrupt causes, set by the event whether enabled or not"},
        RegDesc{"IRQ_ENABLE", kIrqEnable, Access::kRW, kIrqFields,
                "irq_o is the OR of IRQ_STATUS AND IRQ_ENABLE"},
        RegDesc{"HARRIS_THRESHOLD", kHarrisThreshold, Access::kRW, kHarrisThresholdFields,
                "Harris threshold_i"},
        RegDesc{"HARRIS_NMS", kHarrisNms, Access::kRW, kHarrisNmsFields, "Harris nms_en_i"},
        RegDesc{"HARRIS_FEATURES", kHarrisFeatures, Access::kRO, kHarrisFeaturesFields,
                "Harris end-of-frame count"},
        RegDesc{"PQ_MIN_DIST", kPqMinDist, Access::kRW, kPqMinDistFields, "priority queue D"},
        RegDesc{"TM_SEARCH_DX", kTmSearchDx, Access::kRW, kTmSearchDxFields,
                "the dispatcher's search-address register, x"},
        RegDesc{"TM_SEARCH_DY", kTmSearchDy, Access::kRW, kTmSearchDyFields,
                "the dispatcher's search-address register, y"},
        RegDesc{"PAIRS_COUNT", kPairsCount, Access::kRO, kPairsCountFields, "last pair list"},
        RegDesc{"PAIRS_DROPPED", kPairsDropped, Access::kRO, kPairsDroppedFields, "last pair list"},
        RegDesc{"PAIRS_ADDR", kPairsAddr, Access::kRO, kPairsAddrFields, "last pair list"},
        RegDesc{"PAIRS_LOST", kPairsLost, Access::kRO, kPairsLostFields, "last pair list"},
        RegDesc{"PAIRS_FRAME", kPairsFrame, Access::kRO, kPairsFrameFields, "last pair list"},
        RegDesc{"TM_PRED_A", kTmPredA, Access::kRW, kTmPredAFields,
                "per-feature search prediction: each feature's offset adds (A x - B y) / 2^16"},
        RegDesc{"TM_PRED_B", kTmPredB, Access::kRW, kTmPredBFields,
                "per-feature search prediction: each feature's offset adds (B x + A y) / 2^16"},
        RegDesc{"MASK_ADDR", kMaskAddr, Access::kRO, kMaskAddrFields, "last color mask"},
    };
    constexpr std::array tail{
        RegDesc{"ERR_HARRIS", kErrHarris, Access::kRO, kErrFrameFields, "Harris frame_err_o"},
        RegDesc{"ERR_TM", kErrTm, Access::kRO, kErrTmFields, "template matcher errors"},
        RegDesc{"ERR_STREAK", kErrStreak, Access::kRO, kErrFrameFields,
                "streak finder frame_err_o"},
        RegDesc{"ERR_PQ", kErrPq, Access::kRO, kErrPqFields, "priority queue frame_err_o"},
        RegDesc{"ERR_CLEAR", kErrClear, Access::kWO, kErrClearFields, "err_clear_i pulses"},
        RegDesc{"ERR_TOP", kErrTop, Access::kRO, kErrTopFields,
                "the top's own sticky errors: camera stream, lost lists, lost UART bytes"},
        RegDesc{"CNT_FRAMES", kCntFrames, Access::kRO, kCounterFields, "camera frames taken"},
        RegDesc{"CNT_FEATURES", kCntFeatures, Access::kRO, kCounterFields, "Harris features"},
        RegDesc{"CNT_PAIRS", kCntPairs, Access::kRO, kCounterFields, "pairs written to SRAM"},
        RegDesc{"CNT_TM_DROPPED", kCntTmDropped, Access::kRO, kCounterFields,
                "features the matcher dropped (geometry)"},
        RegDesc{"CNT_TM_OVERFLOW", kCntTmOverflow, Access::kRO, kTmOverflowFields,
                "features lost to the matcher's full FIFO"},
        RegDesc{"CNT_STREAKS", kCntStreaks, Access::kRO, kCounterFields,
                "streak records into STREAK_DATA"},
        RegDesc{"CNT_STREAK_DROPPED", kCntStreakDropped, Access::kRO, kStreakDroppedFields,
                "streak words lost to full FIFOs: the color path's and STREAK_DATA's"},
        RegDesc{"CNT_CAM_STALL", kCntCamStall, Access::kRO, kCounterFields,
                "cycles the camera offered a pixel the top could not take"},
        RegDesc{"CNT_CLEAR", kCntClear, Access::kWO, kCntClearFields, "counter reset"},
        RegDesc{"CNT_LIST_LOST", kCntListLost, Access::kRO, kCounterFields,
                "priority-queue lists dropped: LIST_DATA had no room for a whole list"},
        RegDesc{"CNT_CAM_ERRORS", kCntCamErrors, Access::kRO, kCounterFields,
                "camera beats that broke a framing rule (ERR_TOP.CAMERA)"},
        RegDesc{"CNT_UART_LOST", kCntUartLost, Access::kRO, kCounterFields,
                "UART_TX writes lost to a full byte queue"},
        RegDesc{"CNT_MASK_DROPPED", kCntMaskDropped, Access::kRO, kMaskDroppedFields,
                "color-mask words lost"},
        RegDesc{"LIST_DATA", kListData, Access::kRPop, kListDataFields, "priority-queue lists"},
        RegDesc{"LIST_LEVEL", kListLevel, Access::kRO, kListLevelFields, "priority-queue lists"},
        RegDesc{"STREAK_DATA", kStreakData, Access::kRPop, kStreakDataFields, "streak records"},
        RegDesc{"STREAK_END", kStreakEnd, Access::kRPop, kStreakEndFields,
                "frame ends of the streak finder"},
        RegDesc{"STREAK_END_WORDS", kStreakEndWords, Access::kRO, kStreakEndWordsFields,
                "records per frame"},
        RegDesc{"STREAK_LEVEL", kStreakLevel, Access::kRO, kStreakLevelFields, "streak FIFOs"},
        RegDesc{"UART_TX", kUartTx, Access::kWO, kUartTxFields, "autopilot link"},
        RegDesc{"UART_STATUS", kUartStatus, Access::kRO, kUartStatusFields, "autopilot link"},
        RegDesc{"UART_DIV", kUartDiv, Access::kRW, kUartDivFields, "autopilot link baud rate"},
        RegDesc{"CAM_CONTROL", kCamControl, Access::kRW, kCamControlFields,
                "camera source and Bayer pattern; sampled at FRAME_VALID's rise (pattern) and "
                "used between frames (source)"},
        RegDesc{"CAM_GAIN_R", kCamGainR, Access::kRW, kCamGainFields,
                "camera_balance gain_r_i, sampled with a frame's first pixel"},
        RegDesc{"CAM_GAIN_G", kCamGainG, Access::kRW, kCamGainFields, "camera_balance gain_g_i"},
        RegDesc{"CAM_GAIN_B", kCamGainB, Access::kRW, kCamGainFields, "camera_balance gain_b_i"},
        RegDesc{"ERR_CAM", kErrCam, Access::kRO, kErrCamFields,
                "camera front end errors (docs/camera.md section 2.2)"},
        RegDesc{"CAM_SIZE", kCamSize, Access::kRO, kCamSizeFields,
                "the size the sensor really sent (docs/camera.md section 2.3)"},
        RegDesc{"CAM_FRAMES", kCamFrames, Access::kRO, kCamFramesFields, "sensor frames"},
        RegDesc{"CAM_BAD", kCamBad, Access::kRO, kCamBadFields,
                "sensor faults; cleared by ERR_CLEAR.CAM"},
    };
    std::array<RegDesc, head.size() + kColorRegs.size() + tail.size()> all{};
    std::size_t i = 0;
    for (const RegDesc& r : head) all[i++] = r;
    for (const RegDesc& r : kColorRegs) all[i++] = r;
    for (const RegDesc& r : tail) all[i++] = r;
    return all;
}();

// A build's parameters, for the reset values that depend on them.
struct BuildParams {
    uint32_t max_width = 640;
    uint32_t max_height = 480;
    uint32_t pes = 3;
    uint32_t colors = 2;
    uint32_t pq_n = 20;
    uint32_t sram_lat = 3;
    uint32_t camera = 1;
};

constexpr uint32_t field_reset(const FieldDesc& f, const BuildParams& b) {
    switch (f.reset_kind) {
        case Reset::kValue:
            return f.reset;
        case Reset::kMaxWidth:
            return b.max_width;
        case Reset::kMaxHeight:
            return b.max_height;
        case Reset::kPes:
            return b.pes;
        case Reset::kColors:
            return b.colors;
        case Reset::kPqN:
            return b.pq_n;
        case Reset::kSramLat:
            return b.sram_lat;
        case Reset::kCamera:
            return b.camera;
    }
    return 0;
}

constexpr uint32_t reset_value(const RegDesc& r, const BuildParams& b) {
    uint32_t v = 0;
    for (const FieldDesc& f : r.fields)
        v |= static_cast<uint32_t>((uint64_t{field_reset(f, b)} & ((uint64_t{1} << f.width) - 1))
                                   << f.lsb);
    return v;
}

// The bits a register implements (reserved bits read 0 and ignore writes).
constexpr uint32_t implemented_mask(const RegDesc& r) {
    uint32_t m = 0;
    for (const FieldDesc& f : r.fields)
        m |= static_cast<uint32_t>(((uint64_t{1} << f.width) - 1) << f.lsb);
    return m;
}

// Whether a register exists in a build with `colors` colors.
constexpr bool mapped(const RegDesc& r, unsigned colors) {
    if (r.offset < kColorBase || r.offset >= kColorBase + kMaxColors * kColorStride) return true;
    return (r.offset - kColorBase) / kColorStride < colors;
}

}  // namespace helios::formats::regs
