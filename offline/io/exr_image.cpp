#include "offline/io/exr_image.h"

#include "charcoal/error.h"

#include <ImfArray.h>
#include <ImfRgbaFile.h>

#include <exception>

namespace charcoal::io {

void writeExrRgba(const std::filesystem::path& path, const ImageRgbaFloat& image) {
    try {
        std::vector<Imf::Rgba> pixels(size_t(image.width) * image.height);
        for (size_t i = 0; i < pixels.size(); ++i) {
            const float* p = &image.pixels[i * 4];
            pixels[i] = Imf::Rgba(p[0], p[1], p[2], p[3]);
        }
        Imf::RgbaOutputFile file(path.c_str(), int(image.width), int(image.height), Imf::WRITE_RGBA, 1.0f,
                                 Imath::V2f(0, 0), 1.0f, Imf::INCREASING_Y, Imf::ZIP_COMPRESSION);
        file.setFrameBuffer(pixels.data(), 1, image.width);
        file.writePixels(int(image.height));
    } catch (const std::exception& e) {
        throw Error("cannot write EXR '" + path.string() + "': " + e.what());
    }
}

ImageRgbaFloat readExrRgba(const std::filesystem::path& path) {
    try {
        Imf::RgbaInputFile file(path.c_str());
        Imath::Box2i window = file.dataWindow();
        ImageRgbaFloat image;
        image.width = uint32_t(window.max.x - window.min.x + 1);
        image.height = uint32_t(window.max.y - window.min.y + 1);
        std::vector<Imf::Rgba> pixels(size_t(image.width) * image.height);
        file.setFrameBuffer(pixels.data() - window.min.x - window.min.y * long(image.width), 1, image.width);
        file.readPixels(window.min.y, window.max.y);
        image.pixels.resize(pixels.size() * 4);
        for (size_t i = 0; i < pixels.size(); ++i) {
            image.pixels[i * 4 + 0] = pixels[i].r;
            image.pixels[i * 4 + 1] = pixels[i].g;
            image.pixels[i * 4 + 2] = pixels[i].b;
            image.pixels[i * 4 + 3] = pixels[i].a;
        }
        return image;
    } catch (const std::exception& e) {
        throw Error("cannot read EXR '" + path.string() + "': " + e.what());
    }
}

} // namespace charcoal::io
