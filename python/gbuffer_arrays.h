// python/gbuffer_arrays.h — G-buffer roles handed to the Python module as numpy arrays, checked and written
// into an in-memory EXR under the generic profile's channel names (N.X, uv.U, P.X, intensity, A, R G B,
// Z, albedo.R, id), so exr::decodeGBuffer reads them exactly as it reads a file: one decoder, one set of
// conversions and messages for arrays and files (docs/python.md, "Arrays").
#pragma once

#include "offline/io/exr_channels.h"

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <optional>
#include <string>

namespace charcoal::python {

// What stands for the file's path in messages about arrays.
inline constexpr const char* kArraysName = "<arrays>";

// `roles` maps role names (normal, uv, position, intensity, beauty, coverage, depth, albedo, object_id) to
// C-contiguous arrays of one height and width: (H, W) or (H, W, 1) for one component, (H, W, C) for more;
// float32 or float16 for any role, uint8 or uint16 for the colour-like ones (beauty, intensity, coverage,
// albedo, uv: v / max; normal: v / max * 2 - 1, a normal map's encoding), uint32 for object_id. The
// cameras, when given, are 4x4 float arrays in OpenEXR's convention (row vectors). Throws
// charcoal::UsageError naming the role, its shape or dtype and what was expected.
io::ExrFile gbufferFromArrays(const pybind11::dict& roles,
                              const std::optional<pybind11::array>& worldToCamera,
                              const std::optional<pybind11::array>& worldToNdc);

// "(48, 64, 3)": an array's shape as numpy prints it, for messages.
std::string shapeText(const pybind11::array& a);

} // namespace charcoal::python
