// Image files for the headless path: write a face (or any 8-bit image) as PNG or TIFF through
// OpenImageIO, read one back, and compare two within a tolerance. The only library that links
// OpenImageIO (it costs ~0.5 s to load; docs/display-rendering.md, "OpenImageIO on Debian 12").
#pragma once

#include "frontend/raster/phosphor_raster.h"

#include <string>

namespace front {

enum class ImageFormat {
    from_extension, // .tif/.tiff = TIFF, anything else PNG
    png,
    tiff,
};

struct ImageFileResult {
    std::string error; // empty on success; OpenImageIO's message otherwise
    bool ok() const { return error.empty(); }
};

// Writes image to path. TIFF is written with zip compression; both formats are lossless.
ImageFileResult write_image(const std::string& path, const Image& image,
                            ImageFormat format = ImageFormat::from_extension);

struct ImageRead {
    Image image;
    std::string error;
    bool ok() const { return error.empty(); }
};

// Reads an 8-bit image (any file OpenImageIO reads), its channels as stored (1-4).
ImageRead read_image(const std::string& path);

struct ImageDifference {
    bool same_shape = false;   // equal width, height and channels
    std::size_t pixels = 0;    // pixels compared
    std::size_t differing = 0; // pixels with some channel off by more than the threshold
    int max_channel_delta = 0; // the largest channel difference seen
    double fraction() const {
        return pixels == 0 ? 0.0 : static_cast<double>(differing) / static_cast<double>(pixels);
    }
};

// Pixel by pixel: a pixel differs when any channel differs by more than threshold (0-255).
ImageDifference compare_images(const Image& a, const Image& b, int threshold);

// True when the shapes match and at most max_fraction of the pixels differ beyond threshold.
bool images_match(const Image& a, const Image& b, int threshold, double max_fraction);

} // namespace front
