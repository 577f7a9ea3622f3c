// SPDX-License-Identifier: Apache-2.0
// libFuzzer harness: the lens calibration file of `helios run --calibration` (OpenCV YAML).
#include <unistd.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "helios/sw/tracking/brown_conrady.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    // The loader takes a path: the bytes go to a file of this process's own.
    const std::filesystem::path file =
        std::filesystem::temp_directory_path() /
        ("helios_fuzz_calibration_" + std::to_string(getpid()) + ".yml");
    {
        std::ofstream out(file, std::ios::binary | std::ios::trunc);
        out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    }
    try {
        const helios::sw::BrownConrady bc = helios::sw::load_brown_conrady(file);
        // What it accepts is a usable lens: finite, positive focal lengths, a finite principal
        // point and coefficients, and the principal point its own image both ways.
        for (double v : {bc.fx, bc.fy, bc.cx, bc.cy, bc.k1, bc.k2, bc.p1, bc.p2, bc.k3})
            if (!std::isfinite(v)) std::abort();
        if (!(bc.fx > 0.0 && bc.fy > 0.0)) std::abort();
        const helios::sw::Point2 c{bc.cx, bc.cy};
        if (!(bc.distort(c) == c) || !(bc.undistort(c) == c)) std::abort();
    } catch (const helios::sw::CalibrationError&) {
        // One line naming the file and the fault: the documented rejection.
    }
    std::filesystem::remove(file);
    return 0;
}
