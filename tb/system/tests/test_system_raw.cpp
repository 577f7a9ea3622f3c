// SPDX-License-Identifier: Apache-2.0
// The system top from raw sensor data: the MT9V022 bus through the camera front end and every core
// behind it, against the golden back end (camera front end model, then the system's).
#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "helios/formats/camera.hpp"
#include "helios/formats/registers.hpp"
#include "helios/golden/camera.hpp"
#include "helios/golden/system_device.hpp"
#include "helios/tb/gtest_support.hpp"
#include "helios/tb/random.hpp"
#include "helios/tb/system/rtl_device.hpp"
#include "helios/tb/vectors.hpp"
#include "lockstep.hpp"

namespace hs = helios::sw::system;
namespace hr = helios::formats::regs;
namespace hc = helios::formats::camera;
using helios::tb::system::expect_same;
using helios::tb::system::RtlDevice;
using helios::tb::system::RtlDeviceOptions;
using helios::tb::system::scene_rgb;

namespace {

// What the sensor reads out behind the filter p: the 10-bit words of the mosaiced image.
std::vector<uint16_t> sensor_words(const cv::Mat& rgb, hc::BayerPattern p) {
    const cv::Mat raw =
        helios::golden::widen_raw(helios::golden::bayer_mosaic(rgb, p), hs::kSensorBits);
    return std::vector<uint16_t>(raw.begin<uint16_t>(), raw.end<uint16_t>());
}

// Raw frames in every Bayer pattern, with the gains and the pattern changing between frames and
// an RGB565 frame between raw ones (the source switched back and forth): every result of every
// frame equals the golden back end's, and the front end reports no fault.
TEST(SystemRaw, EveryPatternAndGainsAgainstTheGolden) {
    const uint64_t seed = helios::tb::seed_from_env(16);
    HELIOS_SCOPED_SEED_ONLY(seed);
    const cv::Mat photo =
        helios::tb::vectors::load("fruits_160x120.png", helios::tb::vectors::Channels::kColor);
    ASSERT_FALSE(photo.empty());
    const cv::Size size(160, 120);
    RtlDeviceOptions ro;
    ro.seed = seed;
    RtlDevice rtl(ro);
    helios::golden::GoldenDevice golden;
    hs::Settings s;
    s.width = size.width;
    s.height = size.height;
    const std::vector<hc::Gains> gains = {{}, {300, 256, 420}, {230, 256, 280}, {200, 300, 4095}};
    for (int k = 0; k < 6; ++k) {
        s.camera.pattern = hc::kAllPatterns[static_cast<size_t>(k) % 4];
        s.camera.gains = gains[static_cast<size_t>(k) % gains.size()];
        golden.configure(s);
        rtl.configure(s);
        const cv::Mat rgb = scene_rgb(photo, k % 3 - 1, k % 2, size);
        hs::HardwareFrame g, r;
        if (k == 4) {  // an RGB565 frame in between
            const std::vector<uint16_t> f = helios::golden::rgb_to_rgb565(rgb, 8);
            g = golden.process(f);
            r = rtl.process(f);
        } else {
            const std::vector<uint16_t> raw = sensor_words(rgb, s.camera.pattern);
            g = golden.process_raw(raw);
            // The device reads STREAK_DATA after the frame's end, so a frame's records must fit
            // its 1,024 entries (STREAK_FIFO_LOG2 = 10): the gains are chosen to keep the boxes'
            // areas within that.
            ASSERT_TRUE(g.streaks.has_value());
            ASSERT_LT(g.streaks->streaks.size(), 1024u);
            r = rtl.process_raw(raw);
            EXPECT_EQ(rtl.read_reg(hr::kCamSize),
                      static_cast<uint32_t>(hr::CamSizeW::put(160) | hr::CamSizeH::put(120)));
        }
        expect_same(g, r, static_cast<uint64_t>(k));
    }
    EXPECT_EQ(rtl.read_reg(hr::kCamFrames), 5u) << "every sensor frame was delivered whole";
    EXPECT_EQ(rtl.read_reg(hr::kCamBad), 0u);
    EXPECT_EQ(hr::BuildCamera::get(rtl.read_reg(hr::kBuild)), 1u);
}

// A raw frame's cycles from FRAME_VALID's rise, at the default 26.67 MHz pixel clock in a
// 100 MHz clk (4 enables in 15 cycles) and the datasheet's default blanking: deterministic,
// asserted exactly (docs/camera.md section 9 gives them).
TEST(SystemRaw, FrameCycles) {
    const cv::Mat photo =
        helios::tb::vectors::load("fruits_160x120.png", helios::tb::vectors::Channels::kColor);
    ASSERT_FALSE(photo.empty());
    RtlDevice rtl;
    hs::Settings s;
    s.width = 160;
    s.height = 120;
    rtl.configure(s);
    const std::vector<uint16_t> raw =
        sensor_words(scene_rgb(photo, 0, 0, {160, 120}), hc::BayerPattern::kRggb);
    std::vector<uint64_t> camera, total;
    for (int k = 0; k < 2; ++k) {
        rtl.process_raw(raw);
        camera.push_back(rtl.last_stats().camera_cycles);
        total.push_back(rtl.last_stats().cycles);
        std::printf("raw frame %d: %llu camera cycles, %llu cycles\n", k,
                    static_cast<unsigned long long>(camera.back()),
                    static_cast<unsigned long long>(total.back()));
    }
    // FRAME_VALID's rise to the last pixel: P1 + H W + (H - 1) Q = 30,457 samples, the 30,456
    // periods between the first and the last at 15/4 cycles each. Then the front end's last line
    // and the cores' flush (frame 0), and frame 1 adds the matching of frame 0's features.
    EXPECT_EQ(camera[0], 114'211u);
    EXPECT_EQ(camera[1], camera[0]) << "every frame the same on the bus";
    EXPECT_EQ(total[0], 115'394u);
    EXPECT_EQ(total[1], 116'402u);
}

}  // namespace
