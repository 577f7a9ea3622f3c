// SPDX-License-Identifier: Apache-2.0
// libFuzzer harness: an image file as `helios run` INPUT (a directory of one file).
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "helios/sw/system/device.hpp"
#include "run_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    namespace fs = std::filesystem;
    const fs::path dir =
        fs::temp_directory_path() / ("helios_fuzz_image_" + std::to_string(getpid()));
    fs::create_directories(dir);
    {
        std::ofstream out(dir / "frame.png", std::ios::binary | std::ios::trunc);
        out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    }
    try {
        auto src = helios::app::open_input(dir.string());
        while (auto f = src->next()) {
            // A frame it hands on is whole and inside the system top's limits.
            if (f->rgb565.size() != static_cast<size_t>(f->width) * static_cast<size_t>(f->height))
                std::abort();
            if (f->width < 1 || f->height < 1) std::abort();
        }
    } catch (const helios::app::InputError&) {
        // One line naming the file: the documented rejection.
    }
    fs::remove_all(dir);
    return 0;
}
