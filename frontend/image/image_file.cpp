// PNG/TIFF through OpenImageIO 2.4 and image comparison; see image_file.h.
#include "frontend/image/image_file.h"

#include <OpenImageIO/imageio.h>
#include <algorithm>
#include <cctype>
#include <cstdlib>

namespace front {

namespace {

bool ends_with(const std::string& s, const std::string& tail) {
    if (s.size() < tail.size()) {
        return false;
    }
    return std::equal(tail.rbegin(), tail.rend(), s.rbegin(), [](char a, char b) {
        return std::tolower(static_cast<unsigned char>(a)) == b;
    });
}

} // namespace

ImageFileResult write_image(const std::string& path, const Image& image, ImageFormat format) {
    if (image.width <= 0 || image.height <= 0 ||
        image.pixels.size() != static_cast<std::size_t>(image.width) *
                                   static_cast<std::size_t>(image.height) *
                                   static_cast<std::size_t>(image.channels)) {
        return {"write_image: the image is empty or its pixel count does not match its shape"};
    }
    if (format == ImageFormat::from_extension) {
        format = ends_with(path, ".tif") || ends_with(path, ".tiff") ? ImageFormat::tiff
                                                                     : ImageFormat::png;
    }
    const std::string kind = format == ImageFormat::tiff ? "tiff" : "png";
    auto out = OIIO::ImageOutput::create(kind);
    if (!out) {
        return {"write_image: no " + kind + " writer: " + OIIO::geterror()};
    }
    OIIO::ImageSpec spec(image.width, image.height, image.channels, OIIO::TypeDesc::UINT8);
    if (format == ImageFormat::tiff) {
        spec.attribute("compression", "zip");
    }
    spec.attribute("Software", "m44 2250 face rasteriser");
    // Our alpha is straight (unassociated): keep OpenImageIO from converting it.
    spec.attribute("oiio:UnassociatedAlpha", 1);
    if (!out->open(path, spec)) {
        return {"write_image: " + path + ": " + out->geterror()};
    }
    if (!out->write_image(OIIO::TypeDesc::UINT8, image.pixels.data())) {
        const std::string why = out->geterror();
        out->close();
        return {"write_image: " + path + ": " + why};
    }
    if (!out->close()) {
        return {"write_image: " + path + ": " + out->geterror()};
    }
    return {};
}

ImageRead read_image(const std::string& path) {
    ImageRead result;
    OIIO::ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1); // hand back alpha as stored
    auto in = OIIO::ImageInput::open(path, &config);
    if (!in) {
        result.error = "read_image: " + path + ": " + OIIO::geterror();
        return result;
    }
    const OIIO::ImageSpec& spec = in->spec();
    Image image(spec.width, spec.height, spec.nchannels);
    if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::UINT8, image.pixels.data())) {
        result.error = "read_image: " + path + ": " + in->geterror();
        in->close();
        return result;
    }
    in->close();
    result.image = std::move(image);
    return result;
}

ImageDifference compare_images(const Image& a, const Image& b, int threshold) {
    ImageDifference d;
    d.same_shape = a.width == b.width && a.height == b.height && a.channels == b.channels &&
                   a.pixels.size() == b.pixels.size();
    if (!d.same_shape) {
        return d;
    }
    const auto ch = static_cast<std::size_t>(a.channels);
    d.pixels = ch == 0 ? 0 : a.pixels.size() / ch;
    for (std::size_t i = 0; i < d.pixels; ++i) {
        int worst = 0;
        for (std::size_t c = 0; c < ch; ++c) {
            worst = std::max(worst, std::abs(static_cast<int>(a.pixels[i * ch + c]) -
                                             static_cast<int>(b.pixels[i * ch + c])));
        }
        d.max_channel_delta = std::max(d.max_channel_delta, worst);
        if (worst > threshold) {
            ++d.differing;
        }
    }
    return d;
}

bool images_match(const Image& a, const Image& b, int threshold, double max_fraction) {
    const ImageDifference d = compare_images(a, b, threshold);
    return d.same_shape && d.fraction() <= max_fraction;
}

} // namespace front
