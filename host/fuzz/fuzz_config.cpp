// SPDX-License-Identifier: Apache-2.0
// libFuzzer harness: the --config file of `helios run` (docs/run.md, Config file).
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "run_config.hpp"
#include "run_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    // The reader takes a path: the bytes go to a file of this process's own.
    const std::filesystem::path file = std::filesystem::temp_directory_path() /
                                       ("helios_fuzz_config_" + std::to_string(getpid()) + ".json");
    {
        std::ofstream out(file, std::ios::binary | std::ios::trunc);
        out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    }
    helios::sw::system::FirmwareConfig config;
    try {
        helios::app::apply_config_file(file, config);
        // Whatever it accepted is a legal register setting.
        helios::sw::system::validate(config.settings);
    } catch (const helios::app::InputError&) {
        // One line naming the file and the key: the documented rejection.
    }
    std::filesystem::remove(file);
    return 0;
}
