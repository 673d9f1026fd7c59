// offline/imagediff/heatmap.h — a picture of where two images differ and by how much, for CI logs.
//
// Each pixel's error (the largest per-channel error, alpha included, or its FLIP value) is drawn as:
//   error 0                      the golden image, as dim grey (a quarter of its luminance), for context
//   0 < error <= warn            blue: differs, but within what the thresholds ignore
//   warn < error <= fail         yellow: counts towards the warning percentage
//   error > fail                 red, brightening towards white as the error grows to 1 (sqrt scale)
// so a failing run shows exactly which pixels made it fail. The legend is in docs/image-tests.md.
#pragma once

#include "offline/imagediff/image.h"
#include "offline/imagediff/metrics.h"

#include <array>
#include <cstdint>
#include <filesystem>
#include <span>
#include <vector>

namespace charcoal::imagediff {

// The colour of one error against the thresholds; `context` is the golden's grey in [0, 1] for error 0.
std::array<uint8_t, 3> heatColor(float error, const Thresholds& thresholds, float context);

// An opaque RGBA8 heat map of `errors` (one per pixel of `golden`), rows top-down.
std::vector<uint8_t> heatMap(std::span<const float> errors, const Image& golden,
                             const Thresholds& thresholds);

// Writes the heat map as a PNG, atomically. Throws charcoal::Error naming the file on failure or when
// `path` does not end in .png.
void writeHeatMap(const std::filesystem::path& path, std::span<const float> errors, const Image& golden,
                  const Thresholds& thresholds);

} // namespace charcoal::imagediff
