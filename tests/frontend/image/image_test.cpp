// Tests of the image files (frontend/image/image_file.h): PNG and TIFF round trips
// are bit exact, errors are reported, and the tolerance comparison counts what it should.
#include "frontend/image/image_file.h"

#include <filesystem>
#include <gtest/gtest.h>

namespace {

using namespace front;

std::string temp_path(const std::string& name) {
    return (std::filesystem::path(::testing::TempDir()) / ("m44_image_test_" + name)).string();
}

Image face() {
    dev::Stroke a;
    a.x0 = 100;
    a.y0 = 100;
    a.x1 = 900;
    a.y1 = 700;
    dev::Stroke b = a;
    b.x1 = 100;
    b.y1 = 900;
    b.intensity = 120;
    const std::vector<dev::Stroke> strokes{a, b};
    return render(strokes, 256);
}

TEST(ImageFile, PngRoundTripIsBitExact) {
    const Image image = face();
    const std::string path = temp_path("face.png");
    const auto written = write_image(path, image);
    ASSERT_TRUE(written.ok()) << written.error;
    const auto read = read_image(path);
    ASSERT_TRUE(read.ok()) << read.error;
    EXPECT_EQ(read.image, image);
    std::filesystem::remove(path);
}

TEST(ImageFile, TiffRoundTripIsBitExact) {
    Image image = face();
    const std::string path = temp_path("face.tif");
    ASSERT_TRUE(write_image(path, image).ok());
    const auto read = read_image(path);
    ASSERT_TRUE(read.ok()) << read.error;
    EXPECT_EQ(read.image, image);
    std::filesystem::remove(path);
}

TEST(ImageFile, RgbaPngKeepsItsAlpha) {
    Image image(4, 3, 4);
    for (std::size_t i = 0; i < image.pixels.size(); ++i) {
        image.pixels[i] = static_cast<std::uint8_t>(i * 7);
    }
    const std::string path = temp_path("rgba.png");
    ASSERT_TRUE(write_image(path, image, ImageFormat::png).ok());
    EXPECT_EQ(read_image(path).image, image);
    std::filesystem::remove(path);
}

TEST(ImageFile, ErrorsComeBackAsText) {
    const auto bad = write_image("/nonexistent-dir/x.png", face());
    EXPECT_FALSE(bad.ok());
    EXPECT_FALSE(write_image(temp_path("empty.png"), Image{}).ok());
    const auto missing = read_image(temp_path("missing.png"));
    EXPECT_FALSE(missing.ok());
    EXPECT_NE(missing.error.find("missing.png"), std::string::npos);
}

TEST(ImageCompare, CountsPixelsBeyondTheThreshold) {
    const Image a = face();
    Image b = a;
    b.at(10, 10)[1] = static_cast<std::uint8_t>(b.at(10, 10)[1] ^ 0x80); // far off
    b.at(20, 20)[0] = static_cast<std::uint8_t>(b.at(20, 20)[0] < 255 ? b.at(20, 20)[0] + 1 : 254);
    const ImageDifference d = compare_images(a, b, 2);
    EXPECT_TRUE(d.same_shape);
    EXPECT_EQ(d.pixels, 256u * 256u);
    EXPECT_EQ(d.differing, 1u);
    EXPECT_EQ(d.max_channel_delta, 128);
    EXPECT_TRUE(images_match(a, b, 2, 1.0 / 65536));
    EXPECT_FALSE(images_match(a, b, 2, 0.0));
    EXPECT_EQ(compare_images(a, b, 0).differing, 2u);
    EXPECT_FALSE(images_match(a, Image(255, 256), 255, 1.0));
}

} // namespace
