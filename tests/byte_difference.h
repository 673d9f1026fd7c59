// How far apart two 8-bit images of the same size are, byte by byte: for comparisons that allow a filter's
// rounding to fall the other way in a few pixels, but no more.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <span>
#include <stdexcept>
#include <string>

namespace charcoal::testing {

struct ByteDifference {
    int largest = 0;      // the largest difference of one byte
    size_t differing = 0; // how many bytes differ
};

inline ByteDifference byteDifference(std::span<const uint8_t> a, std::span<const uint8_t> b) {
    if (a.size() != b.size())
        throw std::invalid_argument("byteDifference: " + std::to_string(a.size()) + " bytes against " +
                                    std::to_string(b.size()));
    ByteDifference d;
    for (size_t i = 0; i < a.size(); ++i) {
        const int delta = std::abs(int(a[i]) - int(b[i]));
        d.largest = std::max(d.largest, delta);
        d.differing += delta != 0;
    }
    return d;
}

} // namespace charcoal::testing
