#include "offline/exr/colour_space.h"

#include "charcoal/error.h"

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
    try {
        OCIO::ConstConfigRcPtr config = OCIO::Config::CreateFromFile(path.c_str());
        configs.emplace(path, config);
        return config;
    } catch (const OCIO::Exception& e) {
        throw Error("cannot read the OpenColorIO config '" + path + "' (" +
                    (path == configPath({}) ? "$OCIO" : "--ocio-config") + "): " + e.what());
    }
}

std::string spaceList(const OCIO::ConstConfigRcPtr& config) {
    std::string names;
    for (int i = 0; i < config->getNumColorSpaces(); ++i)
        names += std::string(i ? ", " : "") + config->getColorSpaceNameByIndex(i);
    return names;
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
    try {
        auto processor = std::make_shared<BeautyColour::Processor>();
        processor->cpu = config->getProcessor(input.c_str(), reference)->getDefaultCPUProcessor();
        if (!processor->cpu->isNoOp()) colour.processor_ = processor;
    } catch (const OCIO::Exception& e) {
        throw Error("OpenColorIO cannot convert '" + input + "' to scene_linear in '" + path +
                    "': " + e.what());
    }
    colour.description_ =
        "beauty " + input + " to scene_linear '" + config->getColorSpace(reference)->getName() + "'";
    return colour;
}

OutputColour::OutputColour() = default;
OutputColour::~OutputColour() = default;
OutputColour::OutputColour(const OutputColour&) = default;
OutputColour& OutputColour::operator=(const OutputColour&) = default;

void OutputColour::convert(float* rgba, size_t pixels) const {
    if (!processor_) return;
    for (size_t p = 0; p < pixels; ++p) {
        float* px = rgba + p * 4;
        const float a = px[3];
        // A transform need not be linear (a log space): it applies to the colour, not to colour * alpha.
        const float unpremultiply = a > 0 && a < 1 ? 1.0f / a : 1.0f;
        for (int c = 0; c < 3; ++c)
            px[c] *= unpremultiply;
        processor_->cpu->applyRGB(px);
        if (a > 0 && a < 1)
            for (int c = 0; c < 3; ++c)
                px[c] *= a;
    }
}

OutputColour resolveOutputColour(const std::string& configFile, const std::string& name) {
    const std::string path = configPath({configFile, {}});
    if (path.empty())
        throw Error("--output-colorspace " + name +
                    " needs an OpenColorIO config to convert to: set $OCIO or give --ocio-config");
    OCIO::ConstConfigRcPtr config = loadConfig(path);
    if (!config->getColorSpace(name.c_str()))
        throw Error("colour space '" + name + "' (--output-colorspace) is not in the OpenColorIO config '" +
                    path + "', which has: " + spaceList(config));
    std::string source;
    for (int i = 0; i < config->getNumColorSpaces() && source.empty(); ++i) {
        const char* candidate = config->getColorSpaceNameByIndex(i);
        if (namesRec709Linear(candidate) && std::string(candidate) != "raw") source = candidate;
    }
    if (source.empty())
        throw Error("the OpenColorIO config '" + path +
                    "' has no linear Rec. 709 colour space (such as lin_rec709 "
                    "or 'Utility - Linear - sRGB') to convert the drawing from; it has: " +
                    spaceList(config));
    OutputColour colour;
    colour.name_ = name;
    try {
        auto processor = std::make_shared<OutputColour::Processor>();
        processor->cpu = config->getProcessor(source.c_str(), name.c_str())->getDefaultCPUProcessor();
        if (!processor->cpu->isNoOp()) colour.processor_ = processor;
    } catch (const OCIO::Exception& e) {
        throw Error("OpenColorIO cannot convert '" + source + "' to '" + name + "' in '" + path +
                    "': " + e.what());
    }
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
