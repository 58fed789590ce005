// xilight::diff::compare_images and its outputs on small PNG and EXR files
// written here, whose differences, metrics and verdicts are known by hand.
#include "diff/diff.hpp"

#include "image/image_io.hpp"

#include <gtest/gtest.h>

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imageio.h>

#include <cmath>
#include <limits>
#include <unistd.h>

namespace xilight::diff {
namespace {

using image::ImageError;

namespace fs = std::filesystem;

constexpr int width = 8, height = 6;  // 48 pixels: one pixel is 2.083%

// An image of `channels` channels, every value `value`, to be edited.
struct TestImage {
    int w = width, h = height, channels = 3;
    std::vector<float> values;

    TestImage(float value, int channel_count = 3, int w_ = width, int h_ = height)
        : w(w_), h(h_), channels(channel_count), values(std::size_t(w_) * h_ * channel_count, value) {}
    float& at(int x, int y, int c) { return values[(std::size_t(y) * w + x) * channels + c]; }
};

class DiffTest : public ::testing::Test {
protected:
    void SetUp() override {
        folder_ = fs::temp_directory_path() /
                  ("xilight_test_diff_" + std::to_string(::getpid()) + "_" +
                   ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::create_directories(folder_);
    }
    void TearDown() override { fs::remove_all(folder_); }

    // Writes `image` as .exr (float) or .png (8-bit: values k/255 are stored exactly as k).
    fs::path write(const std::string& name, const TestImage& image) {
        const fs::path file = folder_ / name;
        const bool png = file.extension() == ".png";
        OIIO::ImageSpec spec(image.w, image.h, image.channels, png ? OIIO::TypeDesc::UINT8 : OIIO::TypeDesc::FLOAT);
        if (image.channels == 4) {
            spec.alpha_channel = 3;
            spec.attribute("oiio:UnassociatedAlpha", 1);  // store the values as given
        }
        auto out = OIIO::ImageOutput::create(file.string());
        EXPECT_TRUE(out && out->open(file.string(), spec) && out->write_image(OIIO::TypeDesc::FLOAT, image.values.data()) &&
                    out->close())
            << OIIO::geterror();
        return file;
    }

    fs::path folder_;
};

DiffTolerances fail_at(double fail) {
    DiffTolerances t;
    t.fail = fail;
    t.warn = fail;
    return t;
}

TEST_F(DiffTest, IdenticalImagesPassWithZeroError) {
    for (const char* extension : {".exr", ".png"}) {
        const fs::path a = write(std::string("a") + extension, TestImage(0.5f));
        const fs::path b = write(std::string("b") + extension, TestImage(0.5f));
        const DiffResult r = compare_images(a, b, DiffTolerances{});
        EXPECT_EQ(r.verdict, DiffVerdict::pass) << extension;
        EXPECT_EQ(r.metrics.max_error, 0.0);
        EXPECT_EQ(r.metrics.mean_error, 0.0);
        EXPECT_EQ(r.metrics.rms_error, 0.0);
        EXPECT_TRUE(std::isinf(r.metrics.psnr));
        EXPECT_EQ(r.metrics.failing_pixels, 0u);
        EXPECT_EQ(r.metrics.pixels, 48u);
        EXPECT_EQ(r.compared_channels, (std::vector<std::string>{"R", "G", "B"}));
    }
}

TEST_F(DiffTest, OneExrPixelOffFailsBelowItsErrorAndPassesAtOrAbove) {
    TestImage changed(0.5f);
    changed.at(3, 2, 1) = 0.75f;
    const fs::path golden = write("golden.exr", TestImage(0.5f));
    const fs::path actual = write("actual.exr", changed);

    const DiffResult strict = compare_images(golden, actual, DiffTolerances{});
    EXPECT_EQ(strict.verdict, DiffVerdict::fail);
    EXPECT_EQ(strict.metrics.max_error, 0.25);
    EXPECT_EQ(strict.metrics.max_x, 3);
    EXPECT_EQ(strict.metrics.max_y, 2);
    EXPECT_EQ(strict.metrics.max_channel, "G");
    EXPECT_EQ(strict.metrics.golden_at_max, (std::vector<float>{0.5f, 0.5f, 0.5f}));
    EXPECT_EQ(strict.metrics.actual_at_max, (std::vector<float>{0.5f, 0.75f, 0.5f}));
    EXPECT_EQ(strict.metrics.failing_pixels, 1u);
    EXPECT_DOUBLE_EQ(strict.metrics.mean_error, 0.25 / (48 * 3));

    EXPECT_EQ(compare_images(golden, actual, fail_at(0.2)).verdict, DiffVerdict::fail);
    EXPECT_EQ(compare_images(golden, actual, fail_at(0.25)).verdict, DiffVerdict::pass);  // "over" is strict
    EXPECT_EQ(compare_images(golden, actual, fail_at(0.3)).verdict, DiffVerdict::pass);
}

TEST_F(DiffTest, OnePngPixelTenCodeValuesOffIsTenOver255) {
    TestImage golden_image(100.0f / 255.0f), changed(100.0f / 255.0f);
    changed.at(7, 5, 0) = 110.0f / 255.0f;
    const fs::path golden = write("golden.png", golden_image);
    const fs::path actual = write("actual.png", changed);

    const DiffResult r = compare_images(golden, actual, DiffTolerances{});
    EXPECT_EQ(r.verdict, DiffVerdict::fail);
    EXPECT_NEAR(r.metrics.max_error, 10.0 / 255.0, 1e-6);
    EXPECT_EQ(r.metrics.max_x, 7);
    EXPECT_EQ(r.metrics.max_y, 5);
    EXPECT_EQ(r.metrics.max_channel, "R");
    EXPECT_EQ(compare_images(golden, actual, fail_at(9.5 / 255.0)).verdict, DiffVerdict::fail);
    EXPECT_EQ(compare_images(golden, actual, fail_at(10.5 / 255.0)).verdict, DiffVerdict::pass);
}

class OnePixelOff : public DiffTest {
protected:
    void SetUp() override {
        DiffTest::SetUp();
        TestImage changed(0.5f);
        changed.at(1, 1, 2) = 0.25f;
        golden_ = write("golden.exr", TestImage(0.5f));
        actual_ = write("actual.exr", changed);
    }
    DiffVerdict verdict(const DiffTolerances& t) { return compare_images(golden_, actual_, t).verdict; }
    fs::path golden_, actual_;
};

TEST_F(OnePixelOff, FailPercentExcusesTheFailureIntoAWarning) {
    DiffTolerances t;
    t.fail_percent = 5.0;  // 1 of 48 pixels is 2.08%
    EXPECT_EQ(verdict(t), DiffVerdict::warning);
    t.fail_percent = 2.0;
    EXPECT_EQ(verdict(t), DiffVerdict::fail);
    t.warn = 0.5;  // a warning threshold above the failure threshold acts as the failure threshold
    t.fail_percent = 5.0;
    EXPECT_EQ(verdict(t), DiffVerdict::warning);
    t.warn_percent = 5.0;  // the excused pixel is a warning pixel within --warnpercent
    EXPECT_EQ(verdict(t), DiffVerdict::pass);
}

TEST_F(OnePixelOff, HardFailFailsWhateverFailPercentAndAllowFailuresExcuse) {
    DiffTolerances t;
    t.fail_percent = 5.0;
    t.allow_failures = 1;
    t.hard_fail = 0.2;
    EXPECT_EQ(verdict(t), DiffVerdict::fail);
    t.hard_fail = 0.25;
    EXPECT_EQ(verdict(t), DiffVerdict::pass);
}

TEST_F(OnePixelOff, WarnGivesAWarningBelowTheFailureThreshold) {
    DiffTolerances t = fail_at(0.5);
    t.warn = 0.1;
    EXPECT_EQ(verdict(t), DiffVerdict::warning);
    t.warn = 0.3;
    EXPECT_EQ(verdict(t), DiffVerdict::pass);
    t.warn = 0.1;
    t.warn_percent = 5.0;
    EXPECT_EQ(verdict(t), DiffVerdict::pass);
}

TEST_F(OnePixelOff, AllowFailuresPassesUpToThatManyPixels) {
    DiffTolerances t;
    t.allow_failures = 1;
    EXPECT_EQ(verdict(t), DiffVerdict::pass);

    TestImage two_off(0.5f);
    two_off.at(1, 1, 2) = 0.25f;
    two_off.at(6, 4, 0) = 0.25f;
    const fs::path actual = write("two_off.exr", two_off);
    EXPECT_EQ(compare_images(golden_, actual, t).verdict, DiffVerdict::fail);
    t.allow_failures = 2;
    EXPECT_EQ(compare_images(golden_, actual, t).verdict, DiffVerdict::pass);
}

TEST_F(DiffTest, PsnrOfAConstantOffsetIsTwentyLog10OfOneOverIt) {
    const fs::path golden = write("golden.exr", TestImage(0.25f));
    const fs::path actual = write("actual.exr", TestImage(0.375f));
    DiffTolerances t = fail_at(0.2);
    const DiffResult r = compare_images(golden, actual, t);
    const double expected = 20.0 * std::log10(1.0 / 0.125);
    EXPECT_NEAR(r.metrics.psnr, expected, 1e-6 * expected);
    EXPECT_DOUBLE_EQ(r.metrics.rms_error, 0.125);
    EXPECT_DOUBLE_EQ(r.metrics.mean_error, 0.125);
    EXPECT_EQ(r.verdict, DiffVerdict::pass);
    t.psnr_min = 18.0;  // 18.06 dB
    EXPECT_EQ(compare_images(golden, actual, t).verdict, DiffVerdict::pass);
    t.psnr_min = 18.1;
    EXPECT_EQ(compare_images(golden, actual, t).verdict, DiffVerdict::fail);
}

TEST_F(DiffTest, DifferentSizesAreAMismatchNamingBoth) {
    const fs::path golden = write("golden.png", TestImage(0.5f));
    const fs::path actual = write("actual.png", TestImage(0.5f, 3, 6, 8));
    const DiffResult r = compare_images(golden, actual, DiffTolerances{});
    EXPECT_EQ(r.verdict, DiffVerdict::mismatch);
    EXPECT_NE(r.message.find("8x6"), std::string::npos) << r.message;
    EXPECT_NE(r.message.find("6x8"), std::string::npos) << r.message;
    EXPECT_EQ(r.actual.width, 6);
    EXPECT_FALSE(r.compared());
}

TEST_F(DiffTest, GreyAgainstRgbIsAMismatch) {
    const fs::path golden = write("golden.exr", TestImage(0.5f, 1));
    const fs::path actual = write("actual.exr", TestImage(0.5f, 3));
    const DiffResult r = compare_images(golden, actual, DiffTolerances{});
    EXPECT_EQ(r.verdict, DiffVerdict::mismatch);
    EXPECT_NE(r.message.find("colour channel"), std::string::npos) << r.message;
}

TEST_F(DiffTest, AlphaIsComparedOnlyWhenBothImagesHaveIt) {
    TestImage rgba(0.5f, 4), rgba_changed(0.5f, 4);
    rgba_changed.at(2, 3, 3) = 1.0f;
    const fs::path rgb = write("rgb.exr", TestImage(0.5f));
    const fs::path golden = write("golden.exr", rgba);
    const fs::path actual = write("actual.exr", rgba_changed);

    const DiffResult one_sided = compare_images(rgb, actual, DiffTolerances{});
    EXPECT_EQ(one_sided.verdict, DiffVerdict::pass);
    EXPECT_FALSE(one_sided.alpha_compared);
    ASSERT_EQ(one_sided.notes.size(), 1u);
    EXPECT_NE(one_sided.notes[0].find("actual.exr: not compared: A"), std::string::npos) << one_sided.notes[0];

    const DiffResult both = compare_images(golden, actual, DiffTolerances{});
    EXPECT_EQ(both.verdict, DiffVerdict::fail);
    EXPECT_TRUE(both.alpha_compared);
    EXPECT_EQ(both.metrics.max_channel, "A");
    EXPECT_EQ(both.metrics.max_x, 2);
    EXPECT_EQ(both.metrics.max_y, 3);
}

TEST_F(DiffTest, RgbaPngColoursAreComparedAsStoredNotPremultiplied) {
    const fs::path rgb = write("rgb.png", TestImage(128.0f / 255.0f));
    const fs::path rgba = write("rgba.png", TestImage(128.0f / 255.0f, 4));  // alpha 0.5 too
    const DiffResult r = compare_images(rgb, rgba, DiffTolerances{});
    EXPECT_EQ(r.verdict, DiffVerdict::pass);
    EXPECT_EQ(r.metrics.max_error, 0.0);
}

TEST_F(DiffTest, AMissingFileIsUnreadableAndNamed) {
    const fs::path golden = write("golden.exr", TestImage(0.5f));
    const fs::path missing = folder_ / "missing.exr";
    const DiffResult r = compare_images(golden, missing, DiffTolerances{});
    EXPECT_EQ(r.verdict, DiffVerdict::unreadable);
    EXPECT_NE(r.message.find(missing.string()), std::string::npos) << r.message;
    EXPECT_EQ(compare_images(missing, golden, DiffTolerances{}).verdict, DiffVerdict::unreadable);
}

TEST_F(DiffTest, ANanThatDiffersFailsWhateverTheTolerances) {
    TestImage with_nan(0.5f);
    with_nan.at(4, 0, 1) = std::numeric_limits<float>::quiet_NaN();
    const fs::path golden = write("golden.exr", TestImage(0.5f));
    const fs::path actual = write("actual.exr", with_nan);
    DiffTolerances lenient = fail_at(10.0);
    lenient.fail_percent = 100.0;
    const DiffResult r = compare_images(golden, actual, lenient);
    EXPECT_EQ(r.verdict, DiffVerdict::fail);
    EXPECT_EQ(r.metrics.nonfinite_pixels, 1u);
    EXPECT_EQ(r.metrics.max_x, 4);
    EXPECT_EQ(r.metrics.max_y, 0);
    EXPECT_TRUE(std::isinf(r.metrics.max_error)) << "docs/diff.md: the max error is then infinite";
    EXPECT_EQ(compare_images(actual, actual, DiffTolerances{}).verdict, DiffVerdict::pass);  // NaN matches NaN
}

// Reads a written image back as floats; `spec` is the file's own.
std::vector<float> read_back(const fs::path& file, OIIO::ImageSpec& spec) {
    OIIO::ImageBuf buffer(file.string());
    EXPECT_TRUE(buffer.read(0, 0, true, OIIO::TypeDesc::FLOAT)) << buffer.geterror();
    spec = buffer.nativespec();
    std::vector<float> values(std::size_t(spec.width) * spec.height * spec.nchannels);
    buffer.get_pixels(buffer.roi(), OIIO::TypeDesc::FLOAT, values.data());
    return values;
}

TEST_F(OnePixelOff, DifferenceImageHoldsGoldenMinusActualScaled) {
    const DiffResult r = compare_images(golden_, actual_, DiffTolerances{});
    OIIO::ImageSpec spec;
    write_difference_image(folder_ / "signed.exr", r, false, 1.0f);
    std::vector<float> values = read_back(folder_ / "signed.exr", spec);
    EXPECT_EQ(spec.width, width);
    EXPECT_EQ(spec.height, height);
    EXPECT_EQ(spec.nchannels, 3);
    EXPECT_EQ(values[(1 * width + 1) * 3 + 2], 0.25f);  // 0.5 - 0.25
    EXPECT_EQ(values[0], 0.0f);

    write_difference_image(folder_ / "scaled.png", r, true, 2.0f);
    values = read_back(folder_ / "scaled.png", spec);
    EXPECT_EQ(spec.format, OIIO::TypeDesc::UINT8);
    EXPECT_NEAR(values[(1 * width + 1) * 3 + 2], 0.5f, 1.0f / 255.0f);  // |0.5 - 0.25| * 2, 8-bit
}

TEST_F(OnePixelOff, HeatmapIsAnRgbPngBrightestAtTheWorstPixel) {
    const DiffResult r = compare_images(golden_, actual_, DiffTolerances{});
    const fs::path file = folder_ / "heatmap.png";
    write_heatmap(file, r);
    OIIO::ImageSpec spec;
    const std::vector<float> values = read_back(file, spec);
    EXPECT_EQ(spec.width, width);
    EXPECT_EQ(spec.height, height);
    EXPECT_EQ(spec.nchannels, 3);
    EXPECT_EQ(spec.format, OIIO::TypeDesc::UINT8);
    const std::size_t worst = (1 * width + 1) * 3;
    const float worst_sum = values[worst] + values[worst + 1] + values[worst + 2];
    const float zero_sum = values[0] + values[1] + values[2];
    EXPECT_LT(zero_sum, 0.05f);   // inferno starts black
    EXPECT_GT(worst_sum, 2.0f);   // and ends near white-yellow
    EXPECT_THROW(write_heatmap(folder_ / "heatmap.exr", r), ImageError);
    EXPECT_FALSE(fs::exists(folder_ / "heatmap.exr"));
}

}  // namespace
}  // namespace xilight::diff
