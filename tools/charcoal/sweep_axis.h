// tools/charcoal/sweep_axis.h — one axis of `charcoal sweep`: a parameter and the values it takes, parsed
// from "--vary NAME=VALUES" against charcoal::paramFields(), paramChoices() and the seed:
//   ratio=0..1:5           five values from 0 to 1, evenly spaced (":N" left out: 5)
//   ratio=0.2,0.4,0.8      a list
//   light.y=-1..1:3        one component of a three-component field
//   ink-color=0,0,0;0.3,0.2,0.1   whole vectors, separated by ';'
//   grain=coherent,classic (or grain=all)   a choice's names
//   seed=1..4  seed=1,7,9  whole numbers
#pragma once

#include "charcoal/params.h"

#include <functional>
#include <string>
#include <vector>

namespace charcoal::tools {

inline constexpr size_t kMaxSweepValues = 16;

struct SweepAxis {
    std::string name;                                 // as given before '=': "ratio", "light.y"
    std::vector<std::string> labels;                  // each value as the label shows it: "0.25"
    std::vector<std::function<void(Params&)>> values; // each sets the value
    bool movesLight = false;                          // the axis is the light (or a component of it)
};

// Throws UsageError naming the text: an unknown parameter (with "did you mean"), a malformed value, a value
// out of the field's range, fewer than 2 or more than kMaxSweepValues values.
SweepAxis parseSweepAxis(const std::string& text);

} // namespace charcoal::tools
