// python/module.cpp — the `charcoal._charcoal` extension: the library's parameter table, presets, the
// Renderer (python/renderer.h), arrays in (python/gbuffer_arrays.h) and out, and image comparison, bound
// with pybind11. The Python package (python/charcoal/) builds its friendlier API on these; names with a
// leading underscore are that package's, not a user's.
//
// The GIL is released while a call decodes, draws or compares, so other Python threads run meanwhile.
#include "charcoal/error.h"
#include "charcoal/version.h"
#include "offline/imagediff/diff.h"
#include "offline/imagediff/heatmap.h"
#include "offline/io/atomic_file.h"
#include "offline/io/png.h"
#include "python/gbuffer_arrays.h"
#include "python/renderer.h"
#include "tools/charcoal/camera_options.h"
#include "tools/charcoal/cli_common.h"
#include "tools/charcoal/param_options.h"
#include "tools/charcoal/presets.h"

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <algorithm>
#include <cstring>

namespace py = pybind11;
using namespace pybind11::literals;

namespace charcoal::python {

namespace {

// --- Parameters: the table the CLI's flags and the C API are made from ------------------------------------

// A float parameter as the Python float its shortest decimal names (0.1, not 0.10000000149011612): the
// same float32 again when it goes back to the library, and what the command line and presets print.
py::float_ shortest(float value) {
    return py::float_(std::stod(tools::shortestDecimal(value)));
}

py::object fieldValue(const ParamField& field, const Params& params) {
    Params copy = params;
    const float* v = field.get(copy);
    if (field.components == 1) return shortest(v[0]);
    py::tuple t(field.components);
    for (int c = 0; c < field.components; ++c)
        t[c] = shortest(v[c]);
    return t;
}

py::dict paramsDict(const Params& params) {
    py::dict out;
    for (const ParamField& field : paramFields())
        out[field.name] = fieldValue(field, params);
    for (const ParamChoice& choice : paramChoices())
        out[choice.name] = py::str(choice.values[choice.get(params)]);
    out["seed"] = py::int_(params.seed);
    return out;
}

py::list paramTable() {
    const Params defaults;
    py::list rows;
    for (const ParamField& field : paramFields())
        rows.append(py::dict("name"_a = field.name, "description"_a = field.description,
                             "components"_a = field.components, "min"_a = shortest(field.min),
                             "max"_a = shortest(field.max), "step"_a = shortest(field.step),
                             "default"_a = fieldValue(field, defaults)));
    for (const ParamChoice& choice : paramChoices()) {
        py::list values;
        for (const char* value : choice.values)
            values.append(value);
        rows.append(py::dict("name"_a = choice.name, "description"_a = choice.description,
                             "values"_a = values, "default"_a = choice.values[choice.get(defaults)]));
    }
    rows.append(py::dict("name"_a = "seed",
                         "description"_a = "seed of the generated noise and paper textures: same seed and "
                                           "parameters, same image on the same driver",
                         "min"_a = 0, "max"_a = 4294967295u, "default"_a = defaults.seed));
    return rows;
}

// The given parameters (table names, as flags spell them) as the command line's flags would set them, so
// tools::resolveParams applies one set of rules: the preset under the flags, the light medium's colours.
tools::ParamOptions paramOptions(const py::dict& given, const std::string& preset) {
    tools::ParamOptions options;
    options.preset = preset;
    for (auto [key, value] : given) {
        const std::string name = py::str(key).cast<std::string>();
        options.given.push_back(name);
        const auto fields = paramFields();
        if (auto f = std::find_if(fields.begin(), fields.end(),
                                  [&](const ParamField& x) { return name == x.name; });
            f != fields.end()) {
            std::vector<float> values;
            if (f->components == 1) {
                values.push_back(value.cast<float>());
            } else {
                const auto sequence = value.cast<std::vector<float>>();
                if (sequence.size() != size_t(f->components))
                    throw tools::UsageError("--" + name + ": expected " + std::to_string(f->components) +
                                            " numbers, got " + std::to_string(sequence.size()));
                values = sequence;
            }
            const ParamField* field = &*f;
            options.flags.push_back(
                [field, values](Params& p) { std::copy(values.begin(), values.end(), field->get(p)); });
            continue;
        }
        const auto choices = paramChoices();
        if (auto c = std::find_if(choices.begin(), choices.end(),
                                  [&](const ParamChoice& x) { return name == x.name; });
            c != choices.end()) {
            // Python spells names with underscores: "paper_height" is the flag's "paper-height".
            std::string text = value.cast<std::string>();
            std::replace(text.begin(), text.end(), '_', '-');
            const auto at = std::find(c->values.begin(), c->values.end(), text);
            if (at == c->values.end()) {
                std::string names;
                for (const char* v : c->values)
                    names += (names.empty() ? "" : ", ") + std::string(v);
                throw tools::UsageError("--" + name + " = '" + value.cast<std::string>() +
                                        "': expected one of " + names);
            }
            const ParamChoice* choice = &*c;
            const uint32_t index = uint32_t(at - c->values.begin());
            options.flags.push_back([choice, index](Params& p) { choice->set(p, index); });
            continue;
        }
        if (name == "seed") {
            const long long seed = value.cast<long long>();
            if (seed < 0 || seed > 4294967295LL)
                throw tools::UsageError("seed = " + std::to_string(seed) +
                                        " is out of range [0, 4294967295]");
            options.flags.push_back([seed](Params& p) { p.seed = uint32_t(seed); });
            continue;
        }
        throw tools::UsageError("unknown parameter '" + name + "'");
    }
    return options;
}

// --- Pictures out ---------------------------------------------------------------------------------------

py::array pictureArray(render::RenderedImage& image, PixelFormat format) {
    const std::vector<py::ssize_t> shape{py::ssize_t(image.height), py::ssize_t(image.width), 4};
    if (format == PixelFormat::Srgb8) {
        py::array_t<uint8_t> out(shape);
        std::memcpy(out.mutable_data(), image.rgba8.data(), image.rgba8.size());
        return out;
    }
    py::array_t<float> out(shape);
    std::memcpy(out.mutable_data(), image.rgbaLinear.data(), image.rgbaLinear.size() * sizeof(float));
    return out;
}

PixelFormat pixelFormat(const std::string& dtype) {
    if (dtype == "uint8") return PixelFormat::Srgb8;
    if (dtype == "float32") return PixelFormat::LinearFloat;
    throw tools::UsageError("dtype '" + dtype +
                            "': expected uint8 (sRGB, as a PNG holds it) or float32 (linear)");
}

py::tuple drawingResult(Drawing& drawing, PixelFormat format) {
    return py::make_tuple(pictureArray(drawing.image, format), drawing.description, drawing.warnings);
}

CompositeRequest compositeRequest(const tools::InputOptions& read, const py::dict& given,
                                  const std::string& preset, const std::string& paper,
                                  const std::string& dtype) {
    CompositeRequest request;
    request.read = read;
    tools::ResolvedParams params = tools::resolveParams(paramOptions(given, preset));
    request.params = params.params;
    request.lightGiven = params.lightGiven;
    request.paper = paper;
    request.format = pixelFormat(dtype);
    return request;
}

MeshRequest meshRequest(const py::dict& given, const std::string& preset,
                        const std::pair<uint32_t, uint32_t>& size, const raster::CameraSettings& camera,
                        const std::string& up, uint32_t samples, bool dynamicPaper, const std::string& paper,
                        const std::string& dtype) {
    MeshRequest request;
    // As --size WxH is read: the same limits and message.
    request.size = tools::parseSize("size", std::to_string(size.first) + "x" + std::to_string(size.second));
    request.camera = camera;
    tools::CameraOptions upOnly;
    upOnly.up = up;
    request.up = tools::upAxis(upOnly);
    // The device says which sample counts it rasterizes (render::OfflineRenderer refuses the others).
    request.samples = samples;
    request.dynamicPaper = dynamicPaper;
    request.paper = paper;
    request.params = tools::resolveParams(paramOptions(given, preset)).params;
    request.format = pixelFormat(dtype);
    return request;
}

py::dict gbufferArrays(const render::HostGBuffer& g) {
    const py::ssize_t h = g.height, w = g.width;
    py::array_t<float> normal({h, w, py::ssize_t(3)}), coverage({h, w}), intensity({h, w}),
        uv({h, w, py::ssize_t(2)}), depth({h, w});
    float *n = normal.mutable_data(), *a = coverage.mutable_data(), *i = intensity.mutable_data(),
          *t = uv.mutable_data(), *z = depth.mutable_data();
    for (size_t p = 0; p < size_t(h * w); ++p) {
        std::copy_n(&g.normalCoverage[p * 4], 3, &n[p * 3]);
        a[p] = g.normalCoverage[p * 4 + 3];
        i[p] = g.intensityUv[p * 4];
        t[p * 2] = g.intensityUv[p * 4 + 1];
        t[p * 2 + 1] = g.intensityUv[p * 4 + 2];
        z[p] = g.intensityUv[p * 4 + 3];
    }
    py::dict out("normal"_a = normal, "coverage"_a = coverage, "intensity"_a = intensity, "uv"_a = uv);
    if (g.hasViewDepth) out["depth"] = depth;
    return out;
}

// --- Comparison -----------------------------------------------------------------------------------------

imagediff::Image diffImage(const py::object& source, const std::vector<std::string>& channels,
                           std::string& name) {
    if (!py::isinstance<py::array>(source)) {
        const auto path = source.cast<std::filesystem::path>();
        name = path.string();
        py::gil_scoped_release release;
        return imagediff::loadImage(path, channels);
    }
    py::array a = py::reinterpret_borrow<py::array>(source);
    name = "<array>";
    const py::ssize_t c = a.ndim() == 2 ? 1 : a.ndim() == 3 ? a.shape(2) : 0;
    if (c != 1 && c != 3 && c != 4)
        throw tools::UsageError("image array of shape " + shapeText(a) +
                                ": expected (height, width), (height, width, 3) or (height, width, 4)");
    if (!channels.empty())
        throw tools::UsageError("channels= selects channels of files; an array is compared whole");
    const size_t pixels = size_t(a.shape(0)) * size_t(a.shape(1));
    if (a.dtype().is(py::dtype("uint8")) || a.dtype().is(py::dtype("uint16"))) {
        const bool u8 = a.dtype().is(py::dtype("uint8"));
        py::array_t<uint16_t, py::array::c_style | py::array::forcecast> v(a);
        io::ImageRgba16 rgba{uint32_t(a.shape(1)), uint32_t(a.shape(0)),
                             std::vector<uint16_t>(pixels * 4, 65535)};
        for (size_t p = 0; p < pixels; ++p)
            for (py::ssize_t k = 0; k < c; ++k)
                rgba.pixels[p * 4 + size_t(c == 1 ? 0 : k)] =
                    uint16_t(v.data()[p * size_t(c) + size_t(k)] * (u8 ? 257 : 1));
        return imagediff::imageFromIntegers(rgba, u8 ? 8 : 16, c == 1, c == 4,
                                            std::string(u8 ? "8" : "16") + "-bit array");
    }
    if (a.dtype().kind() != 'f')
        throw tools::UsageError("image array of dtype " + py::str(a.dtype()).cast<std::string>() +
                                ": expected uint8, uint16 (sRGB, as a PNG) or float (linear, as an EXR)");
    py::array_t<float, py::array::c_style | py::array::forcecast> v(a);
    imagediff::Image image;
    image.width = uint32_t(a.shape(1));
    image.height = uint32_t(a.shape(0));
    image.channels = c == 1   ? std::vector<std::string>{"Y"}
                     : c == 3 ? std::vector<std::string>{"R", "G", "B"}
                              : std::vector<std::string>{"R", "G", "B", "A"};
    image.pixels.assign(v.data(), v.data() + pixels * size_t(c));
    image.encoding = imagediff::Encoding::Linear;
    image.format = "float array";
    return image;
}

py::dict diffResult(const imagediff::DiffReport& report, const std::vector<float>& perPixel,
                    const imagediff::Image& golden) {
    const std::vector<uint8_t> heat = imagediff::heatMap(perPixel, golden, report.thresholds);
    py::array_t<uint8_t> heatArray({py::ssize_t(golden.height), py::ssize_t(golden.width), py::ssize_t(4)});
    std::memcpy(heatArray.mutable_data(), heat.data(), heat.size());
    const imagediff::NumericStats& n = report.numeric;
    py::dict out("verdict"_a = imagediff::verdictName(report.verdict), "mean_error"_a = n.meanError,
                 "rms_error"_a = n.rmsError, "psnr"_a = n.psnr, "max_error"_a = n.worst.error,
                 "max_at"_a = py::make_tuple(n.worst.x, n.worst.y), "pixels"_a = n.pixels,
                 "failing_pixels"_a = report.counts.overFail, "warning_pixels"_a = report.counts.overWarn,
                 "threshold_mean"_a = report.thresholdMean, "heat_map"_a = heatArray,
                 "text"_a = imagediff::formatText(report), "json"_a = imagediff::formatJson(report));
    if (report.flip) out["flip_mean"] = report.flip->mean;
    return out;
}

} // namespace

} // namespace charcoal::python

PYBIND11_MODULE(_charcoal, m) {
    using namespace charcoal;
    using namespace charcoal::python;
    m.doc() = "charcoal's extension module; use the charcoal package (docs/python.md)";
    m.attr("__version__") = versionString();

    // Errors: the library's message, as the command line prints it. A usage error (a bad value, array or
    // option) is also a ValueError; a missing device also an OSError.
    static py::exception<Error> error(m, "Error", PyExc_RuntimeError);
    static py::object usage = py::reinterpret_steal<py::object>(
        PyErr_NewExceptionWithDoc("charcoal._charcoal.UsageError",
                                  "a bad value, array or option: the message names it and what was expected",
                                  py::make_tuple(error, py::handle(PyExc_ValueError)).ptr(), nullptr));
    static py::object noDevice = py::reinterpret_steal<py::object>(PyErr_NewExceptionWithDoc(
        "charcoal._charcoal.NoDeviceError", "no Vulkan driver, or no device that can run charcoal",
        py::make_tuple(error, py::handle(PyExc_OSError)).ptr(), nullptr));
    m.attr("UsageError") = usage;
    m.attr("NoDeviceError") = noDevice;
    py::register_exception_translator([](std::exception_ptr p) {
        try {
            if (p) std::rethrow_exception(p);
        } catch (const tools::UsageError& e) {
            PyErr_SetString(usage.ptr(), e.what());
        } catch (const imagediff::ImagesNotComparable& e) {
            PyErr_SetString(usage.ptr(), e.what());
        } catch (const offline::NoVulkanDevice& e) {
            PyErr_SetString(noDevice.ptr(), e.what());
        } catch (const Error& e) {
            PyErr_SetString(error.ptr(), e.what());
        } catch (const std::bad_alloc&) {
            PyErr_SetString(PyExc_MemoryError, "out of memory");
        }
    });

    m.def("_param_table", &paramTable);
    m.def("_preset_names", [] {
        std::vector<std::string> names;
        for (const tools::BuiltinPreset& preset : tools::builtinPresets())
            names.push_back(preset.name);
        return names;
    });
    m.def("_preset", [](const std::string& nameOrFile) {
        tools::Preset preset = tools::loadPreset(nameOrFile);
        return py::make_tuple(paramsDict(preset.params), preset.keys, preset.description);
    });
    m.def("_resolve", [](const py::dict& given, const std::string& preset) {
        return paramsDict(tools::resolveParams(paramOptions(given, preset)).params);
    });

    m.def(
        "write_png",
        [](const std::filesystem::path& path, const py::array& image) {
            if (!image.dtype().is(py::dtype("uint8")) || image.ndim() != 3 || image.shape(2) != 4)
                throw tools::UsageError(
                    "write_png: expected a uint8 array of shape (height, width, 4), got " +
                    py::str(image.dtype()).cast<std::string>() + " " + shapeText(image));
            py::array_t<uint8_t, py::array::c_style> rgba(image);
            io::ImageRgba8 png{uint32_t(image.shape(1)), uint32_t(image.shape(0)),
                               std::vector<uint8_t>(rgba.data(), rgba.data() + rgba.size())};
            py::gil_scoped_release release;
            io::writeAtomically(path, [&](const std::filesystem::path& temp) { io::writePng(temp, png); });
        },
        "path"_a, "image"_a);
    m.def(
        "read_png",
        [](const std::filesystem::path& path) {
            io::ImageRgba8 png;
            {
                py::gil_scoped_release release;
                png = io::readPng(path);
            }
            py::array_t<uint8_t> out({py::ssize_t(png.height), py::ssize_t(png.width), py::ssize_t(4)});
            std::memcpy(out.mutable_data(), png.pixels.data(), png.pixels.size());
            return out;
        },
        "path"_a);

    m.def(
        "_diff",
        [](const py::object& actual, const py::object& golden, const py::dict& options) {
            imagediff::DiffOptions o;
            if (options.contains("channels"))
                o.channels = options["channels"].cast<std::vector<std::string>>();
            std::string actualName, goldenName;
            imagediff::Image a = diffImage(actual, o.channels, actualName);
            imagediff::Image g = diffImage(golden, o.channels, goldenName);
            auto number = [&](const char* key, double fallback) {
                return options.contains(key) ? options[key].cast<double>() : fallback;
            };
            o.thresholds.fail = number("fail", o.thresholds.fail);
            o.thresholds.failPercent = number("fail_percent", 0);
            o.thresholds.warn = number("warn", o.thresholds.warn);
            o.thresholds.warnPercent = number("warn_percent", 0);
            if (options.contains("fail_mean")) o.thresholds.failMean = options["fail_mean"].cast<double>();
            if (options.contains("hard_fail")) o.thresholds.hardFail = options["hard_fail"].cast<double>();
            if (options.contains("hard_warn")) o.thresholds.hardWarn = options["hard_warn"].cast<double>();
            const std::string metric =
                options.contains("metric") ? options["metric"].cast<std::string>() : "numeric";
            if (metric != "numeric" && metric != "flip")
                throw tools::UsageError("metric '" + metric + "': expected numeric or flip");
            o.metric = metric == "flip" ? imagediff::Metric::Flip : imagediff::Metric::Numeric;
            std::vector<float> perPixel;
            imagediff::DiffReport report;
            {
                py::gil_scoped_release release;
                imagediff::checkComparable(a, actualName, g, goldenName);
                report = imagediff::compareImages(a, actualName, g, goldenName, o, perPixel);
            }
            return diffResult(report, perPixel, g);
        },
        "actual"_a, "golden"_a, "options"_a);

    py::class_<Renderer>(m, "_Renderer")
        .def(py::init([](std::optional<uint32_t> device, bool validation) {
                 py::gil_scoped_release release;
                 return std::make_unique<Renderer>(RendererOptions{device, validation});
             }),
             "device"_a = py::none(), "validation"_a = false)
        .def_property_readonly("device_name", [](const Renderer& r) { return r.deviceInfo().name; })
        .def_property_readonly("driver",
                               [](const Renderer& r) {
                                   return r.deviceInfo().driverName + " (" + r.deviceInfo().driverInfo + ")";
                               })
        .def("composite_file",
             [](Renderer& r, const std::filesystem::path& path, const tools::InputOptions& read,
                const py::dict& given, const std::string& preset, const std::string& paper,
                const std::string& dtype) {
                 const CompositeRequest request = compositeRequest(read, given, preset, paper, dtype);
                 Drawing drawing;
                 {
                     py::gil_scoped_release release;
                     drawing = r.composite(io::ExrFile(path, 0), request);
                 }
                 return drawingResult(drawing, request.format);
             })
        .def("composite_arrays",
             [](Renderer& r, const py::dict& roles, std::optional<py::array> worldToCamera,
                std::optional<py::array> worldToNdc, const tools::InputOptions& read, const py::dict& given,
                const std::string& preset, const std::string& paper, const std::string& dtype) {
                 const CompositeRequest request = compositeRequest(read, given, preset, paper, dtype);
                 io::ExrFile file = gbufferFromArrays(roles, worldToCamera, worldToNdc);
                 Drawing drawing;
                 {
                     py::gil_scoped_release release;
                     drawing = r.composite(file, request);
                 }
                 return drawingResult(drawing, request.format);
             })
        .def("render",
             [](Renderer& r, const std::filesystem::path& model, const py::dict& given,
                const std::string& preset, std::pair<uint32_t, uint32_t> size,
                const raster::CameraSettings& camera, const std::string& up, uint32_t samples,
                bool dynamicPaper, const std::string& paper, const std::string& dtype) {
                 const MeshRequest request =
                     meshRequest(given, preset, size, camera, up, samples, dynamicPaper, paper, dtype);
                 Drawing drawing;
                 {
                     py::gil_scoped_release release;
                     drawing = r.render(model, request);
                 }
                 return drawingResult(drawing, request.format);
             })
        .def("run",
             [](Renderer& r, const std::vector<std::string>& args) {
                 py::gil_scoped_release release;
                 return r.run(args);
             })
        .def("gbuffer", [](Renderer& r, const std::filesystem::path& model, const py::dict& given,
                           const std::string& preset, std::pair<uint32_t, uint32_t> size,
                           const raster::CameraSettings& camera, const std::string& up, uint32_t samples) {
            const MeshRequest request =
                meshRequest(given, preset, size, camera, up, samples, false, "drawn", "uint8");
            render::HostGBuffer gbuffer;
            {
                py::gil_scoped_release release;
                gbuffer = r.gbuffer(model, request);
            }
            return gbufferArrays(gbuffer);
        });

    // composite's input flags, set by name from the package's keywords (tools/charcoal/input_options.h).
    py::class_<tools::InputOptions>(m, "_InputOptions")
        .def(py::init<>())
        .def_readwrite("profile", &tools::InputOptions::profile)
        .def_readwrite("layer", &tools::InputOptions::layer)
        .def_readwrite("part", &tools::InputOptions::part)
        .def_readwrite("channels", &tools::InputOptions::channels)
        .def_readwrite("normal_space", &tools::InputOptions::normalSpace)
        .def_readwrite("camera", &tools::InputOptions::camera)
        .def_readwrite("intensity", &tools::InputOptions::intensity)
        .def_readwrite("colorspace", &tools::InputOptions::colorspace)
        .def_readwrite("ocio_config", &tools::InputOptions::ocioConfig)
        .def_readwrite("fov", &tools::InputOptions::fov)
        .def_readwrite("ground_ids", &tools::InputOptions::groundIds)
        .def_readwrite("subject_ids", &tools::InputOptions::subjectIds);

    // The orbit camera of render and gbuffer (offline/raster/camera.h), its defaults the command line's.
    const raster::CameraSettings camera;
    py::class_<raster::CameraSettings>(m, "Camera",
                                       "the orbit camera of `charcoal render`'s flags: degrees, "
                                       "and the distance in bounding radii (0 fits the model)")
        .def(py::init([](float yaw, float pitch, float distance, float fov, float roll) {
                 return raster::CameraSettings{yaw, pitch, distance, fov, roll};
             }),
             "yaw"_a = camera.yawDegrees, "pitch"_a = camera.pitchDegrees, "distance"_a = camera.distance,
             "fov"_a = camera.fovYDegrees, "roll"_a = camera.rollDegrees)
        .def_readwrite("yaw", &raster::CameraSettings::yawDegrees)
        .def_readwrite("pitch", &raster::CameraSettings::pitchDegrees)
        .def_readwrite("distance", &raster::CameraSettings::distance)
        .def_readwrite("fov", &raster::CameraSettings::fovYDegrees)
        .def_readwrite("roll", &raster::CameraSettings::rollDegrees)
        .def("__repr__", [](const raster::CameraSettings& c) {
            return "Camera(yaw=" + std::to_string(c.yawDegrees) +
                   ", pitch=" + std::to_string(c.pitchDegrees) + ", distance=" + std::to_string(c.distance) +
                   ", fov=" + std::to_string(c.fovYDegrees) + ", roll=" + std::to_string(c.rollDegrees) + ")";
        });
}
