// SPDX-License-Identifier: Apache-2.0
// What `helios run` reads: a directory of images, a video, or a built-in scenario, one camera
// frame at a time, with the ground truth where it is known.
#pragma once

#include <array>
#include <cstddef>
#include <memory>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "helios/sw/estimation/types.hpp"

namespace helios::app {

// A bad input: what() is one line naming the file and the problem.
class InputError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

struct InputFrame {
    std::string name;              // the file, or "<video> frame N", or "<scenario> frame N"
    cv::Mat bgr;                   // 8-bit BGR, what the overlays are drawn on
    std::vector<uint16_t> rgb565;  // the camera's words, raster order
    int width = 0;
    int height = 0;
};

// What a built-in scenario knows about frame k.
struct GroundTruth {
    std::optional<sw::Similarity> step;  // frame k-1 -> frame k (none for frame 0)
    sw::Similarity cumulative;           // frame 0 -> frame k
    // The target dots (red, cyan) in undistorted pixels, where they really are, in view or not.
    std::array<std::optional<sw::Point2>, 2> dots;
};

class FrameSource {
public:
    virtual ~FrameSource() = default;
    virtual std::string describe() const = 0;
    virtual std::string kind() const = 0;  // "directory", "video", "scenario"
    // Frames known in advance (0 if the source cannot tell, e.g. some videos).
    virtual std::size_t size_hint() const = 0;
    // The next frame, or nothing at the end. Throws InputError for a frame that cannot be used.
    virtual std::optional<InputFrame> next() = 0;
    virtual std::optional<GroundTruth> truth(std::size_t) const { return std::nullopt; }
};

// The image formats helios reads, told by a file's first bytes: "PNG", "JPEG", "BMP", "TIFF",
// "PNM" or "WebP" (empty: none of them). Checked before any decoding: cv::imdecode alone tries
// every codec OpenCV links, and GDCM's DICOM reader abort()s on some bad files
// (fuzz_image_input).
std::string image_format(std::span<const uint8_t> head);
inline constexpr const char* kImageFormats = "PNG, JPEG, BMP, TIFF, PNM or WebP";
// Throws InputError ("'<path>' is not an image in a format helios reads (...)") unless the file
// starts as one of them.
void check_image_format(const std::string& path);

// INPUT as given on the command line: a directory (every file in it, by name, hidden files
// excepted), or anything cv::VideoCapture opens. Throws InputError for a missing path, an
// empty directory, or a file that is neither. Every frame is checked against the first one's
// size and against the system top's limits (helios/sw/system/device.hpp).
std::unique_ptr<FrameSource> open_input(const std::string& path);

// The 8-bit image (gray, BGR or BGRA) as the camera's RGB565 words and a BGR copy.
InputFrame to_camera_frame(const cv::Mat& image, const std::string& name);

}  // namespace helios::app
