// SPDX-License-Identifier: Apache-2.0
// In-order comparison of a DUT's output stream against golden-model predictions.
#include "helios/tb/scoreboard.hpp"

#include <algorithm>
#include <stdexcept>
#include <utility>

namespace helios::tb {
namespace {

int hex_len(uint64_t v) {
    int n = 1;
    while (v >>= 4) ++n;
    return n;
}

std::string beat_text(uint64_t data, bool last, bool user, int digits) {
    return "data=" + hex(data, digits) + " last=" + std::to_string(last) +
           " user=" + std::to_string(user);
}

}  // namespace

Scoreboard::Scoreboard(std::string name, bool check_sideband)
    : name_(std::move(name)), check_sideband_(check_sideband) {}

void Scoreboard::expect(const Expected& item) {
    // Matched items are dropped once they are half the vector, so a long run of frames expected
    // one after the other holds no more than twice what is pending.
    if (head_ > 0 && 2 * head_ >= queue_.size()) {
        queue_.erase(queue_.begin(), queue_.begin() + static_cast<std::ptrdiff_t>(head_));
        head_ = 0;
    }
    queue_.push_back(item);
}

void Scoreboard::expect_frame(const std::vector<uint64_t>& pixels, int width, int height) {
    if (width <= 0 || height <= 0 ||
        pixels.size() != static_cast<size_t>(width) * static_cast<size_t>(height))
        throw std::invalid_argument("Scoreboard::expect_frame: " + std::to_string(pixels.size()) +
                                    " pixels for a " + std::to_string(width) + "x" +
                                    std::to_string(height) + " frame");
    queue_.reserve(queue_.size() + pixels.size());
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x)
            expect(Expected{pixels[static_cast<size_t>(y) * static_cast<size_t>(width) +
                                   static_cast<size_t>(x)],
                            x == width - 1, x == 0 && y == 0, x, y});
}

std::string Scoreboard::describe(const Expected& e) const {
    return e.x >= 0 || e.y >= 0
               ? " (pixel (" + std::to_string(e.x) + "," + std::to_string(e.y) + "))"
               : std::string();
}

void Scoreboard::check_slow(const Beat& actual, uint64_t cycle) {
    if (!ok()) return;
    const size_t index = matched_;
    // Built only on a failure: this runs on every handshake of every checked stream.
    auto where = [cycle] {
        return " at cycle " + std::to_string(cycle);
    };
    if (done()) {
        error_ = name_ + ": unexpected extra item " + std::to_string(index) + where() +
                 " (nothing more was expected): got " +
                 beat_text(actual.data, actual.last, actual.user, 1);
        return;
    }
    const Expected& e = queue_[head_];
    const bool same = ((actual.data ^ e.data) & e.mask) == 0 &&
                      (!check_sideband_ || (actual.last == e.last && actual.user == e.user));
    if (!same) {
        const int digits = std::max(hex_len(e.data), hex_len(actual.data));
        error_ = name_ + ": mismatch at item " + std::to_string(index) + describe(e) + where() +
                 ": expected " + beat_text(e.data, e.last, e.user, digits) + ", got " +
                 beat_text(actual.data, actual.last, actual.user, digits) +
                 (check_sideband_ ? "" : " (sideband not checked)") +
                 (e.mask == ~uint64_t{0} ? "" : " (data compared under mask " + hex(e.mask) + ")");
        return;
    }
    if (++head_ == queue_.size()) drop_pending();
    ++matched_;
}

std::function<void(const Beat&, uint64_t)> Scoreboard::checker() {
    return [this](const Beat& b, uint64_t cycle) {
        check(b, cycle);
    };
}

std::string Scoreboard::summary() const {
    if (!ok()) return error_;
    if (!done()) {
        const Expected& e = queue_[head_];
        return name_ + ": " + std::to_string(pending()) + " expected item(s) never arrived after " +
               std::to_string(matched_) + " matched; first missing is item " +
               std::to_string(matched_) + describe(e) + ": " + beat_text(e.data, e.last, e.user, 1);
    }
    return name_ + ": ok, " + std::to_string(matched_) + " item(s) matched";
}

}  // namespace helios::tb
