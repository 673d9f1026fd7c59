#include "python/gbuffer_arrays.h"

#include "offline/io/exr_writer.h"
#include "tools/charcoal/cli_common.h"

#include <ImfMatrixAttribute.h>

#include <algorithm>
#include <array>
#include <cstring>
#include <deque>
#include <vector>

namespace py = pybind11;

namespace charcoal::python {

namespace {

struct RoleChannels {
    const char* role;
    std::vector<const char*> channels; // one per component; beauty's optional fourth is its alpha
    bool integers;                     // uint8/uint16 accepted (v / max)
    bool signedUnit;                   // integers encode [-1, 1] (v / max * 2 - 1): a normal map
};

const std::array<RoleChannels, 9>& roleTable() {
    static const std::array<RoleChannels, 9> table{{
        {"normal", {"N.X", "N.Y", "N.Z"}, true, true},
        {"uv", {"uv.U", "uv.V"}, true, false},
        {"position", {"P.X", "P.Y", "P.Z"}, false, false},
        {"intensity", {"intensity"}, true, false},
        {"beauty", {"R", "G", "B", "A"}, true, false},
        {"coverage", {"A"}, true, false},
        {"depth", {"Z"}, false, false},
        {"albedo", {"albedo.R", "albedo.G", "albedo.B"}, true, false},
        {"object_id", {"id"}, false, false},
    }};
    return table;
}

std::string roleNames() {
    std::string out;
    for (const RoleChannels& r : roleTable())
        out += (out.empty() ? "" : ", ") + std::string(r.role);
    return out;
}

std::string dtypeText(const py::array& a) {
    return py::str(a.dtype()).cast<std::string>();
}

bool isDtype(const py::array& a, const char* name) {
    return a.dtype().is(py::dtype(name));
}

Imath::M44f cameraMatrix(const py::array& a, const char* name) {
    if (a.ndim() != 2 || a.shape(0) != 4 || a.shape(1) != 4)
        throw tools::UsageError(std::string(name) + ": expected a 4x4 matrix, got shape " + shapeText(a));
    py::array_t<float, py::array::c_style | py::array::forcecast> m(a);
    Imath::M44f out;
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c)
            out[r][c] = m.at(r, c);
    return out;
}

} // namespace

std::string shapeText(const py::array& a) {
    std::string out = "(";
    for (py::ssize_t i = 0; i < a.ndim(); ++i)
        out += (i ? ", " : "") + std::to_string(a.shape(i));
    return out + (a.ndim() == 1 ? ",)" : ")");
}

io::ExrFile gbufferFromArrays(const py::dict& roles, const std::optional<py::array>& worldToCamera,
                              const std::optional<py::array>& worldToNdc) {
    if (roles.empty()) throw tools::UsageError("no G-buffer arrays given: expected some of " + roleNames());
    py::ssize_t height = -1, width = -1;
    std::string firstRole;
    std::vector<io::OutputChannel> channels;
    std::deque<std::vector<float>> converted; // integer samples as floats; stable addresses
    std::vector<std::string> written;
    for (auto [key, value] : roles) {
        const std::string role = py::str(key).cast<std::string>();
        const auto spec = std::find_if(roleTable().begin(), roleTable().end(),
                                       [&](const RoleChannels& r) { return role == r.role; });
        if (spec == roleTable().end())
            throw tools::UsageError("unknown G-buffer role '" + role + "': expected " + roleNames());
        if (!py::isinstance<py::array>(value))
            throw tools::UsageError(role + ": expected a numpy array, got " +
                                    py::str(py::type::of(value)).cast<std::string>());
        py::array a = py::reinterpret_borrow<py::array>(value);
        const size_t wanted = spec->channels.size();
        const bool beauty = role == "beauty";
        const py::ssize_t components = a.ndim() == 2 ? 1 : a.ndim() == 3 ? a.shape(2) : 0;
        const bool shapeOk = (a.ndim() == 2 && wanted == 1) ||
                             (a.ndim() == 3 && (size_t(components) == wanted || (beauty && components == 3)));
        if (!shapeOk) {
            const std::string expected = wanted == 1 ? "(height, width) or (height, width, 1)"
                                         : beauty    ? "(height, width, 3) or (height, width, 4)"
                                                     : "(height, width, " + std::to_string(wanted) + ")";
            throw tools::UsageError(role + ": expected an array of shape " + expected + ", got " +
                                    shapeText(a));
        }
        if (a.shape(0) == 0 || a.shape(1) == 0)
            throw tools::UsageError(role + ": the array " + shapeText(a) + " holds no pixel");
        if (a.shape(0) > io::kMaxExrSide || a.shape(1) > io::kMaxExrSide)
            throw tools::UsageError(role + ": " + std::to_string(a.shape(1)) + "x" +
                                    std::to_string(a.shape(0)) +
                                    " pixels exceeds the largest picture composite draws, " +
                                    std::to_string(io::kMaxExrSide) + " a side");
        if (height < 0) {
            height = a.shape(0);
            width = a.shape(1);
            firstRole = role;
        } else if (a.shape(0) != height || a.shape(1) != width) {
            throw tools::UsageError(role + ": " + std::to_string(a.shape(1)) + "x" +
                                    std::to_string(a.shape(0)) + " pixels, but " + firstRole + " has " +
                                    std::to_string(width) + "x" + std::to_string(height) +
                                    ": every role must have the same size");
        }
        if (!(a.flags() & py::array::c_style))
            throw tools::UsageError(role +
                                    ": the array is not C-contiguous (np.ascontiguousarray makes it so)");
        const bool f32 = isDtype(a, "float32"), f16 = isDtype(a, "float16");
        const bool u8 = isDtype(a, "uint8"), u16 = isDtype(a, "uint16"), u32 = isDtype(a, "uint32");
        const bool ok = f32 || f16 || ((u8 || u16) && spec->integers) || (u32 && role == "object_id");
        if (!ok) {
            std::string expected = "float32 or float16";
            if (spec->integers) expected += ", uint8 or uint16";
            if (role == "object_id") expected += " or uint32";
            throw tools::UsageError(role + ": dtype " + dtypeText(a) + " is not accepted, expected " +
                                    expected);
        }
        const size_t count = size_t(components);
        const size_t pixels = size_t(height) * size_t(width);
        for (size_t c = 0; c < count; ++c) {
            const std::string name = beauty && count == 4 && c == 3 ? "A" : spec->channels[c];
            if (std::find(written.begin(), written.end(), name) != written.end())
                throw tools::UsageError(role + ": its channel " + name +
                                        " is given twice (a four-channel beauty's alpha is the coverage: "
                                        "give one or the other)");
            written.push_back(name);
            io::OutputChannel channel;
            channel.name = name;
            if (u8 || u16) {
                std::vector<float>& samples = converted.emplace_back(pixels);
                const double max = u8 ? 255.0 : 65535.0;
                for (size_t i = 0; i < pixels; ++i) {
                    const double v = u8 ? double(static_cast<const uint8_t*>(a.data())[i * count + c])
                                        : double(static_cast<const uint16_t*>(a.data())[i * count + c]);
                    samples[i] = float(spec->signedUnit ? v / max * 2.0 - 1.0 : v / max);
                }
                channel.fileType = channel.sourceType = io::SampleType::Float;
                channel.base = reinterpret_cast<const char*>(samples.data());
                channel.xStride = sizeof(float);
            } else {
                const io::SampleType type = f32   ? io::SampleType::Float
                                            : f16 ? io::SampleType::Half
                                                  : io::SampleType::Uint;
                const size_t bytes = io::sampleBytes(type);
                channel.fileType = channel.sourceType = type;
                channel.base = static_cast<const char*>(a.data()) + c * bytes;
                channel.xStride = bytes * count;
            }
            channel.yStride = channel.xStride * size_t(width);
            channels.push_back(std::move(channel));
        }
    }
    Imf::Header header = io::outputHeader(int(width), int(height), Imf::NO_COMPRESSION);
    if (worldToCamera)
        header.insert("worldToCamera", Imf::M44fAttribute(cameraMatrix(*worldToCamera, "world_to_camera")));
    if (worldToNdc)
        header.insert("worldToNDC", Imf::M44fAttribute(cameraMatrix(*worldToNdc, "world_to_ndc")));
    return io::ExrFile(kArraysName, io::writeExrToMemory(kArraysName, header, channels, 0), 0);
}

} // namespace charcoal::python
