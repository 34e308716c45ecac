// The studio app end to end under Xvfb: it opens its window, renders the patient's before/after
// split screen, and saves it. A −3 D myope seeing the 6 m acuity chart is blurred without their
// glasses and sharp with them: the "with correction" view must carry much more fine detail.
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <OpenImageIO/imageio.h>

namespace {

struct Image {
    int width = 0, height = 0, channels = 0;
    std::vector<float> pixels;
};

Image readImage(const std::filesystem::path& path) {
    Image img;
    auto in = OIIO::ImageInput::open(path.string());
    if (!in) return img;
    const OIIO::ImageSpec& spec = in->spec();
    img.width = spec.width;
    img.height = spec.height;
    img.channels = spec.nchannels;
    img.pixels.resize(static_cast<std::size_t>(img.width) * static_cast<std::size_t>(img.height) * static_cast<std::size_t>(img.channels));
    in->read_image(0, 0, 0, img.channels, OIIO::TypeDesc::FLOAT, img.pixels.data());
    return img;
}

// Mean squared difference between horizontally and vertically adjacent pixels (green channel):
// fine detail (letter edges) raises it, defocus blur lowers it.
double gradientEnergy(const Image& img) {
    double sum = 0.0;
    long count = 0;
    auto at = [&](int x, int y) { return img.pixels[(static_cast<std::size_t>(y) * img.width + x) * img.channels + 1]; };
    for (int y = 0; y + 1 < img.height; ++y)
        for (int x = 0; x + 1 < img.width; ++x) {
            const double dx = at(x + 1, y) - at(x, y);
            const double dy = at(x, y + 1) - at(x, y);
            sum += dx * dx + dy * dy;
            ++count;
        }
    return count > 0 ? sum / static_cast<double>(count) : 0.0;
}

TEST(Studio, MyopeIsSharpOnlyWithGlasses) {
    const std::filesystem::path dir = std::filesystem::temp_directory_path() / "eyesim-studio-test";
    std::filesystem::create_directories(dir);
    const std::filesystem::path shot = dir / "window.png";
    const std::filesystem::path views = dir / "view";
    std::filesystem::remove(shot);
    // Under the sanitizer build, leak checking is off for this child only: the X11/GLX window stack
    // under Xvfb leaks 112 bytes at exit in frames LeakSanitizer cannot symbolise (it names only
    // libubsan as the allocator). The headless GL tests keep leak checking on.
    const std::string cmd = std::string("ASAN_OPTIONS=\"${ASAN_OPTIONS}:detect_leaks=0\" ") + EYESIM_XVFB_RUN +
                            " -a -s '-screen 0 1024x700x24' " + EYESIM_STUDIO +
                            " --patient " + EYESIM_STUDIO_TEST_DIR + "/myope-with-glasses.json" +
                            " --scene builtin:acuity-chart --width 96 --height 64 --frames 1" +
                            " --window-width 900 --window-height 600 --screenshot " + shot.string() +
                            " --save-views " + views.string();
    ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;

    const Image window = readImage(shot);
    EXPECT_EQ(window.width, 900);
    EXPECT_EQ(window.height, 600);

    const Image before = readImage(views.string() + "-0.png");
    const Image after = readImage(views.string() + "-1.png");
    ASSERT_EQ(before.width, 96);
    ASSERT_EQ(after.width, 96);
    const double blurred = gradientEnergy(before);
    const double sharp = gradientEnergy(after);
    // 3 D through a 5 mm pupil blurs by 52′ — about 3 pixels here — so the letters' edges mostly go.
    EXPECT_GT(sharp, 2.0 * blurred) << "with glasses " << sharp << ", without " << blurred;
}

TEST(Studio, BadFlagExitsWithCode2) {
    const std::string cmd = std::string(EYESIM_STUDIO) + " --width 5 > /dev/null 2>&1";
    const int status = std::system(cmd.c_str());
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 2);
}

} // namespace
