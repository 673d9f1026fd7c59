// offline/exr/colour_space.h — the beauty's colour space, so that its luminance is a luminance.
//
// The intensity taken from a beauty pass is its luminance, which depends on the RGB primaries. Without an
// OpenColorIO config the beauty is read as linear Rec. 709 (the OpenEXR default) and a file that says
// otherwise (its `chromaticities`, or a `colorspace` / `oiio:ColorSpace` attribute naming another space) is
// warned about. With a config ($OCIO, or --ocio-config), the input colour space (--colorspace, else the
// file's attribute, else the config's scene_linear role) is converted to the config's scene-linear reference
// and the luminance taken there with the config's luma coefficients. The drawing leaves in linear Rec. 709
// unless it is written in one of the config's colour spaces (EXR) or through one of its displays and views
// (PNG or EXR). OpenColorIO stays inside the .cpp.
#pragma once

#include <ImfHeader.h>

#include <array>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace charcoal::exr {

struct ColourRequest {
    std::string config; // an OpenColorIO config file; empty: $OCIO, else none
    std::string
        colorspace; // the input colour space's name in it; empty: the file's attribute, else scene_linear
};

// How a beauty's RGB becomes the values its luminance is taken from.
class BeautyColour {
public:
    // Rec. 709: the values as they are.
    BeautyColour();
    ~BeautyColour();
    BeautyColour(const BeautyColour&);
    BeautyColour& operator=(const BeautyColour&);

    // Converts `pixels` RGB triples in place to the reference space (nothing when there is no conversion).
    void toReference(float* rgb, size_t pixels) const;
    float luminance(const float* rgb) const {
        return luma_[0] * rgb[0] + luma_[1] * rgb[1] + luma_[2] * rgb[2];
    }
    // "ACEScg to scene_linear 'lin_rec709' of tests/data/ocio/config.ocio"; empty without a conversion.
    const std::string& description() const { return description_; }

private:
    friend BeautyColour resolveBeautyColour(const Imf::Header&, const std::filesystem::path&,
                                            const ColourRequest&);
    struct Processor;
    std::shared_ptr<const Processor> processor_;
    std::array<float, 3> luma_{0.2126f, 0.7152f, 0.0722f};
    std::string description_;
};

// The colour handling of a file whose beauty is read. Throws charcoal::Error naming the config for an
// unreadable config and naming the colour space (and listing the config's) for one the config lacks;
// --colorspace without any config is an Error too (it would silently mean nothing).
BeautyColour resolveBeautyColour(const Imf::Header& header, const std::filesystem::path& file,
                                 const ColourRequest& request);

// The conversion of a drawing's linear Rec. 709 RGB to a colour space of a config (an EXR output's), or to
// the code values of one of its displays through a view (display-referred: a PNG's samples, or an EXR's).
class OutputColour {
public:
    OutputColour();
    ~OutputColour();
    OutputColour(const OutputColour&);
    OutputColour& operator=(const OutputColour&);
    bool converts() const { return bool(processor_); }
    // Through a display/view: the values are the display's code values, so a PNG stores them as they are
    // (no sRGB curve of its own), even when the view changes nothing (a Raw view).
    bool displayReferred() const { return displayReferred_; }
    // The colour space written, for the colorspace attribute (a display/view's: the view's colour space).
    const std::string& name() const { return name_; }
    // "display 'sRGB', view 'Standard'" for the first line; empty for a colour space.
    const std::string& description() const { return description_; }
    // Converts `pixels` RGBA quadruples in place, alpha kept. A transform need not be linear (a display's
    // curve, a log space): premultiplied colours are unpremultiplied around it, straight ones (a PNG's) not.
    enum class Alpha { Straight, Premultiplied };
    void convert(float* rgba, size_t pixels, Alpha alpha) const;

private:
    friend OutputColour resolveOutputColour(const std::string&, const std::string&);
    friend OutputColour resolveDisplayView(const std::string&, const std::string&, const std::string&);
    struct Processor;
    std::shared_ptr<const Processor> processor_;
    bool displayReferred_ = false;
    std::string name_, description_;
};

// `name` in the config (`config`, else $OCIO), reached from the config's linear Rec. 709 colour space (found
// by its name: lin_rec709, Utility - Linear - sRGB, Linear Rec.709 (sRGB)...). Throws charcoal::Error
// without a config, for a space it lacks (listing its spaces) or when it has no linear Rec. 709 space.
OutputColour resolveOutputColour(const std::string& config, const std::string& name);

// The config's `display` through its `view`, from the same linear Rec. 709 space. An empty display is the
// config's default display, an empty view that display's default view. Throws charcoal::Error without a
// config, for a display it lacks (listing its displays), a view the display lacks (listing its views) or,
// as above, without a linear Rec. 709 space.
OutputColour resolveDisplayView(const std::string& config, const std::string& display,
                                const std::string& view);

// Without a config: why this file's beauty is probably not Rec. 709, for one warning ("'x.exr' says its
// colour space is ACEScg (its colorspace attribute)..."); empty when nothing says so or a config is in use.
std::string colourWarning(const Imf::Header& header, const std::filesystem::path& file,
                          const ColourRequest& request);

} // namespace charcoal::exr
