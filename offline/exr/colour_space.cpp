#include "offline/exr/colour_space.h"

#include "charcoal/error.h"
#include "offline/io/regular_file.h"

#include <ImfChromaticities.h>
#include <ImfStandardAttributes.h>
#include <ImfStringAttribute.h>
#include <OpenColorIO/OpenColorIO.h>

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <map>
#include <mutex>

namespace charcoal::exr {

namespace OCIO = OCIO_NAMESPACE;

struct BeautyColour::Processor {
    OCIO::ConstCPUProcessorRcPtr cpu;
};

struct OutputColour::Processor {
    OCIO::ConstCPUProcessorRcPtr cpu;
};

namespace {

// Names writers give linear Rec. 709 / sRGB-primaries data: no conversion is missing for them.
bool namesRec709Linear(const std::string& name) {
    std::string key;
    for (char c : name)
        if (std::isalnum(static_cast<unsigned char>(c)))
            key += char(std::tolower(static_cast<unsigned char>(c)));
    for (const char* known : {"linear", "linrec709", "linsrgb", "srgblinear", "linearsrgb", "rec709linear",
                              "linearrec709", "utilitylinearsrgb", "linearrec709srgb", "scenelinear", "raw"})
        if (key == known) return true;
    return false;
}

// The input's colour space as its header names it, and which attribute did.
std::pair<std::string, std::string> namedColourSpace(const Imf::Header& header) {
    for (const char* attribute : {"colorspace", "oiio:ColorSpace"})
        if (const auto* text = header.findTypedAttribute<Imf::StringAttribute>(attribute))
            if (!text->value().empty()) return {text->value(), attribute};
    return {};
}

bool rec709Chromaticities(const Imf::Chromaticities& c) {
    const Imf::Chromaticities rec709;
    auto near = [](const Imath::V2f& a, const Imath::V2f& b) { return (a - b).length() < 1e-3f; };
    return near(c.red, rec709.red) && near(c.green, rec709.green) && near(c.blue, rec709.blue) &&
           near(c.white, rec709.white);
}

std::string configPath(const ColourRequest& request) {
    if (!request.config.empty()) return request.config;
    const char* env = std::getenv("OCIO");
    return env ? env : "";
}

// Configs are parsed once per process: a sequence asks for the same one every frame.
OCIO::ConstConfigRcPtr loadConfig(const std::string& path) {
    static std::mutex mutex;
    static std::map<std::string, OCIO::ConstConfigRcPtr> configs;
    std::lock_guard lock(mutex);
    if (auto it = configs.find(path); it != configs.end()) return it->second;
    const std::string subject = "the OpenColorIO config '" + path + "' (" +
                                (path == configPath({}) ? "$OCIO" : "--ocio-config") + ")";
    io::requireRegularFile(path, subject, "an OCIO config file");
    try {
        OCIO::ConstConfigRcPtr config = OCIO::Config::CreateFromFile(path.c_str());
        configs.emplace(path, config);
        return config;
    } catch (const OCIO::Exception& e) {
        // OCIO's own message names the file again ("Error: Loading the OCIO profile 'X' failed. yaml-cpp:
        // ..."): only what follows is news.
        std::string what = e.what();
        const std::string repeated = "Loading the OCIO profile '" + path + "' failed. ";
        if (size_t at = what.find(repeated); at != std::string::npos)
            what = what.substr(at + repeated.size());
        throw Error("cannot read " + subject + ": " + what);
    }
}

// "a, b, c": the names a config offers, for a message refusing one it lacks.
template <typename Name> std::string nameList(int count, Name name) {
    std::string names;
    for (int i = 0; i < count; ++i)
        names += std::string(i ? ", " : "") + name(i);
    return names;
}

std::string spaceList(const OCIO::ConstConfigRcPtr& config) {
    return nameList(config->getNumColorSpaces(), [&](int i) { return config->getColorSpaceNameByIndex(i); });
}

// The config an output conversion asked for by `flag` ("--display sRGB") is made in: $OCIO or --ocio-config.
std::string outputConfigPath(const std::string& file, const std::string& flag) {
    const std::string path = configPath({file, {}});
    if (path.empty())
        throw Error(flag + " needs an OpenColorIO config to convert to: set $OCIO or give --ocio-config");
    return path;
}

// The config's colour space for the drawing's own values, linear Rec. 709, found by its name: every output
// conversion starts there (the scene_linear role need not be Rec. 709: an ACES config's is ACEScg).
std::string linearRec709Space(const OCIO::ConstConfigRcPtr& config, const std::string& path) {
    for (int i = 0; i < config->getNumColorSpaces(); ++i) {
        const char* candidate = config->getColorSpaceNameByIndex(i);
        if (namesRec709Linear(candidate) && std::string(candidate) != "raw") return candidate;
    }
    throw Error("the OpenColorIO config '" + path +
                "' has no linear Rec. 709 colour space (such as lin_rec709 "
                "or 'Utility - Linear - sRGB') to convert the drawing from; it has: " +
                spaceList(config));
}

// The CPU processor `make` builds, or none when it changes nothing; an Error saying what could not be
// converted when OpenColorIO refuses (a missing LUT file, a transform it cannot invert).
template <typename Make> OCIO::ConstCPUProcessorRcPtr cpuProcessor(Make make, const std::string& what) {
    try {
        OCIO::ConstCPUProcessorRcPtr cpu = make()->getDefaultCPUProcessor();
        return cpu->isNoOp() ? nullptr : cpu;
    } catch (const OCIO::Exception& e) {
        throw Error("OpenColorIO cannot convert " + what + ": " + e.what());
    }
}

} // namespace

BeautyColour::BeautyColour() = default;
BeautyColour::~BeautyColour() = default;
BeautyColour::BeautyColour(const BeautyColour&) = default;
BeautyColour& BeautyColour::operator=(const BeautyColour&) = default;

void BeautyColour::toReference(float* rgb, size_t pixels) const {
    if (!processor_ || pixels == 0) return;
    OCIO::PackedImageDesc image(rgb, long(pixels), 1, 3);
    processor_->cpu->apply(image);
}

BeautyColour resolveBeautyColour(const Imf::Header& header, const std::filesystem::path& file,
                                 const ColourRequest& request) {
    BeautyColour colour;
    const std::string path = configPath(request);
    if (path.empty()) {
        if (!request.colorspace.empty())
            throw Error("--colorspace " + request.colorspace +
                        " needs an OpenColorIO config to convert from: set $OCIO or give --ocio-config");
        return colour;
    }
    OCIO::ConstConfigRcPtr config = loadConfig(path);
    auto [named, attribute] = namedColourSpace(header);
    const std::string input = !request.colorspace.empty() ? request.colorspace : named;
    const char* reference = OCIO::ROLE_SCENE_LINEAR;
    if (!config->getColorSpace(reference))
        throw Error("the OpenColorIO config '" + path + "' has no scene_linear role to take luminance in");
    double luma[3];
    config->getDefaultLumaCoefs(luma);
    colour.luma_ = {float(luma[0]), float(luma[1]), float(luma[2])};
    if (input.empty()) return colour; // the beauty is taken as scene_linear already
    if (!config->getColorSpace(input.c_str()))
        throw Error("colour space '" + input + "' (" +
                    (request.colorspace.empty() ? "the " + attribute + " attribute of '" + file.string() + "'"
                                                : std::string("--colorspace")) +
                    ") is not in the OpenColorIO config '" + path + "', which has: " + spaceList(config));
    if (auto cpu = cpuProcessor([&] { return config->getProcessor(input.c_str(), reference); },
                                "'" + input + "' to scene_linear in '" + path + "'"))
        colour.processor_ = std::make_shared<BeautyColour::Processor>(BeautyColour::Processor{cpu});
    colour.description_ =
        "beauty " + input + " to scene_linear '" + config->getColorSpace(reference)->getName() + "'";
    return colour;
}

OutputColour::OutputColour() = default;
OutputColour::~OutputColour() = default;
OutputColour::OutputColour(const OutputColour&) = default;
OutputColour& OutputColour::operator=(const OutputColour&) = default;

void OutputColour::convert(float* rgba, size_t pixels, Alpha alpha) const {
    if (!processor_ || pixels == 0) return;
    // Covered pixels only: 0 stays 0 and 1 needs no division.
    auto partial = [](float a) { return a > 0 && a < 1; };
    if (alpha == Alpha::Premultiplied)
        for (size_t p = 0; p < pixels; ++p)
            if (float* px = rgba + p * 4; partial(px[3]))
                for (int c = 0; c < 3; ++c)
                    px[c] /= px[3];
    // One call for the image: OpenColorIO then runs its vectorised loop over rows, not a call per pixel.
    OCIO::PackedImageDesc image(rgba, long(pixels), 1, 4);
    processor_->cpu->apply(image);
    if (alpha == Alpha::Premultiplied)
        for (size_t p = 0; p < pixels; ++p)
            if (float* px = rgba + p * 4; partial(px[3]))
                for (int c = 0; c < 3; ++c)
                    px[c] *= px[3];
}

OutputColour resolveOutputColour(const std::string& configFile, const std::string& name) {
    const std::string path = outputConfigPath(configFile, "--output-colorspace " + name);
    const OCIO::ConstConfigRcPtr config = loadConfig(path);
    if (!config->getColorSpace(name.c_str()))
        throw Error("colour space '" + name + "' (--output-colorspace) is not in the OpenColorIO config '" +
                    path + "', which has: " + spaceList(config));
    const std::string source = linearRec709Space(config, path);
    OutputColour colour;
    colour.name_ = name;
    if (auto cpu = cpuProcessor([&] { return config->getProcessor(source.c_str(), name.c_str()); },
                                "'" + source + "' to '" + name + "' in '" + path + "'"))
        colour.processor_ = std::make_shared<OutputColour::Processor>(OutputColour::Processor{cpu});
    return colour;
}

OutputColour resolveDisplayView(const std::string& configFile, const std::string& displayName,
                                const std::string& viewName) {
    const std::string path =
        outputConfigPath(configFile, displayName.empty() ? "--view " + viewName : "--display " + displayName);
    const OCIO::ConstConfigRcPtr config = loadConfig(path);
    auto displays = [&] {
        return nameList(config->getNumDisplays(), [&](int i) { return config->getDisplay(i); });
    };
    // OpenColorIO answers "" (or null) for what a config lacks.
    auto text = [](const char* name) { return std::string(name ? name : ""); };
    const std::string display = displayName.empty() ? text(config->getDefaultDisplay()) : displayName;
    if (display.empty() || config->getNumViews(display.c_str()) == 0)
        throw Error(
            (displayName.empty()
                 ? std::string("the OpenColorIO config '" + path + "' has no default display; its displays: ")
                 : "display '" + display + "' (--display) is not in the OpenColorIO config '" + path +
                       "', which has: ") +
            displays());
    const std::string view = viewName.empty() ? text(config->getDefaultView(display.c_str())) : viewName;
    const int views = config->getNumViews(display.c_str());
    bool found = false;
    for (int i = 0; i < views && !found; ++i)
        found = view == config->getView(display.c_str(), i);
    if (!found)
        throw Error("view '" + view + "' (--view) is not a view of display '" + display +
                    "' in the OpenColorIO config '" + path + "', which has: " +
                    nameList(views, [&](int i) { return config->getView(display.c_str(), i); }));
    const std::string source = linearRec709Space(config, path);
    OutputColour colour;
    colour.displayReferred_ = true;
    colour.name_ = text(config->getDisplayViewColorSpaceName(display.c_str(), view.c_str()));
    // A shared view names its display colour space by the display's name.
    if (colour.name_ == OCIO::OCIO_VIEW_USE_DISPLAY_NAME) colour.name_ = display;
    colour.description_ = "display '" + display + "', view '" + view + "'";
    auto displayView = [&] {
        OCIO::DisplayViewTransformRcPtr transform = OCIO::DisplayViewTransform::Create();
        transform->setSrc(source.c_str());
        transform->setDisplay(display.c_str());
        transform->setView(view.c_str());
        return config->getProcessor(transform);
    };
    if (auto cpu =
            cpuProcessor(displayView, "'" + source + "' to " + colour.description_ + " in '" + path + "'"))
        colour.processor_ = std::make_shared<OutputColour::Processor>(OutputColour::Processor{cpu});
    return colour;
}

std::string colourWarning(const Imf::Header& header, const std::filesystem::path& file,
                          const ColourRequest& request) {
    if (!configPath(request).empty()) return {};
    auto [named, attribute] = namedColourSpace(header);
    std::string says;
    if (!named.empty() && !namesRec709Linear(named))
        says = "its colour space is '" + named + "' (its " + attribute + " attribute)";
    else if (Imf::hasChromaticities(header) && !rec709Chromaticities(Imf::chromaticities(header))) {
        const Imf::Chromaticities c = Imf::chromaticities(header);
        char text[160];
        std::snprintf(text, sizeof text,
                      "its primaries are not Rec. 709 (chromaticities red %.4g,%.4g green "
                      "%.4g,%.4g blue %.4g,%.4g white %.4g,%.4g)",
                      c.red.x, c.red.y, c.green.x, c.green.y, c.blue.x, c.blue.y, c.white.x, c.white.y);
        says = text;
    }
    if (says.empty()) return {};
    std::string text = "'"; // appended: GCC 12 warns falsely (-Wrestrict) about "'" + string
    text += file.string();
    return text + "' says " + says +
           ", but without an OpenColorIO config its beauty's luminance is taken as linear Rec. 709; set "
           "$OCIO "
           "or give --ocio-config (and --colorspace) to convert it";
}

} // namespace charcoal::exr
