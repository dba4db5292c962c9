// Image type, PNG input/output and the baseline comparison (STYLE.md section 7). No GL involved.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>

#include "pathlab/render/Image.h"

namespace pathlab::render
{
namespace
{

namespace fs = std::filesystem;

// A deterministic, non-uniform picture so that comparisons are not trivially of flat colours.
Image pattern(int width = 32, int height = 24)
{
    Image image = Image::filled(width, height, {0, 0, 0, 255});
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x)
            image.setPixel(x, y,
                           {static_cast<std::uint8_t>(x * 7), static_cast<std::uint8_t>(y * 9),
                            static_cast<std::uint8_t>(100 + (x ^ y)), 255});
    return image;
}

fs::path scratch(const std::string &name)
{
    const fs::path dir = fs::path(PATHLAB_RENDER_OUTPUT_DIR) / "image_tests";
    fs::create_directories(dir);
    return dir / name;
}

// Shifts one channel of the pixels in [x0, x0+w) x [y0, y0+h) by delta (clamped).
void shift(Image &image, int x0, int y0, int w, int h, int delta, int channel = 0)
{
    for (int y = y0; y < y0 + h; ++y)
        for (int x = x0; x < x0 + w; ++x)
        {
            std::uint8_t &v = image.rgba[image.offset(x, y) + static_cast<std::size_t>(channel)];
            v = static_cast<std::uint8_t>(std::clamp(static_cast<int>(v) + delta, 0, 255));
        }
}

TEST(ImageCompare, IdenticalImagesPass)
{
    const CompareResult r = compareImages(pattern(), pattern());
    EXPECT_TRUE(r.passed);
    EXPECT_EQ(r.differingBlocks, 0U);
    EXPECT_EQ(r.blocks, 30U * 22U);  // one block per interior pixel
    EXPECT_EQ(r.maxChannelDifference, 0);
}

TEST(ImageCompare, SingleDifferingPixelPassesBecauseOfTheBlockRule)
{
    Image actual = pattern();
    shift(actual, 10, 10, 1, 1, 120);
    const CompareResult r = compareImages(actual, pattern());
    EXPECT_TRUE(r.passed) << r.summary();
    EXPECT_EQ(r.differingBlocks, 0U);
    EXPECT_EQ(r.maxChannelDifference, 120);
    // The pixel is still marked in the diff image (orange: beyond tolerance, not in a failing block).
    EXPECT_EQ(r.diff.pixel(10, 10), (std::array<std::uint8_t, 4>{255, 170, 0, 255}));
}

TEST(ImageCompare, ALineOfDifferingPixelsPasses)
{
    // An edge that moved by one pixel: a 1-pixel-wide line can never fill a 3x3 block.
    Image actual = pattern();
    shift(actual, 3, 0, 1, 24, 60);
    EXPECT_TRUE(compareImages(actual, pattern()).passed);
}

TEST(ImageCompare, DifferingBlockFails)
{
    Image actual = pattern();
    shift(actual, 10, 10, 3, 3, 40);
    const CompareResult r = compareImages(actual, pattern());
    EXPECT_FALSE(r.passed);
    EXPECT_EQ(r.differingBlocks, 1U);
    EXPECT_DOUBLE_EQ(r.share, 1.0 / (30.0 * 22.0));
    EXPECT_EQ(r.diff.pixel(11, 11), (std::array<std::uint8_t, 4>{255, 40, 40, 255}));
}

TEST(ImageCompare, BlockDifferingInMixedDirectionsPasses)
{
    // Nine pixels that all differ, but not the same way (noise, dithering): not a real change.
    Image actual = pattern();
    for (int y = 10; y < 13; ++y)
        for (int x = 10; x < 13; ++x)
            shift(actual, x, y, 1, 1, (x + y) % 2 == 0 ? 40 : -40, 1);
    EXPECT_TRUE(compareImages(actual, pattern()).passed);
}

TEST(ImageCompare, DifferencesBelowToleranceAreIgnored)
{
    Image actual = pattern();
    shift(actual, 0, 0, 32, 24, 7, 2);  // every pixel, one channel, by 7 < 8
    const CompareResult r = compareImages(actual, pattern());
    EXPECT_TRUE(r.passed);
    EXPECT_EQ(r.differingBlocks, 0U);
    EXPECT_EQ(r.maxChannelDifference, 7);

    shift(actual, 0, 0, 32, 24, 1, 2);  // now 8: no longer ignored, and every block differs
    const CompareResult r8 = compareImages(actual, pattern());
    EXPECT_FALSE(r8.passed);
    EXPECT_EQ(r8.differingBlocks, r8.blocks);
}

TEST(ImageCompare, ThresholdAllowsAShareOfBlocks)
{
    Image actual = pattern();
    shift(actual, 10, 10, 3, 3, 40);
    CompareOptions lenient;
    lenient.threshold = 0.01;  // the test of the option itself: 1 block of 660 is within 1 %
    EXPECT_TRUE(compareImages(actual, pattern(), lenient).passed);
}

TEST(ImageCompare, SizeMismatchFails)
{
    const CompareResult r = compareImages(pattern(32, 24), pattern(24, 32));
    EXPECT_FALSE(r.passed);
    EXPECT_TRUE(r.sizeMismatch);
}

TEST(ImagePng, RoundTripKeepsEveryByteAndRowOrder)
{
    Image image = pattern(17, 9);  // odd width: no row padding assumptions
    image.setPixel(0, 0, {255, 0, 0, 255});
    image.setPixel(16, 8, {0, 0, 255, 128});
    const fs::path file = scratch("roundtrip.png");
    image.writePng(file);
    const Image back = Image::readPng(file);
    EXPECT_EQ(back, image);
    EXPECT_EQ(back.pixel(0, 0), (std::array<std::uint8_t, 4>{255, 0, 0, 255}));
}

TEST(ImagePng, EqualImagesGiveEqualFiles)
{
    pattern().writePng(scratch("a.png"));
    pattern().writePng(scratch("b.png"));
    EXPECT_EQ(fs::file_size(scratch("a.png")), fs::file_size(scratch("b.png")));
}

TEST(ImagePng, ErrorsNameTheFile)
{
    try
    {
        (void)Image::readPng(scratch("does-not-exist.png"));
        FAIL() << "no exception";
    }
    catch (const RenderError &e)
    {
        EXPECT_NE(std::string(e.what()).find("does-not-exist.png"), std::string::npos) << e.what();
    }
    EXPECT_THROW(Image{}.writePng(scratch("empty.png")), RenderError);
}

class BaselineWorkflow : public ::testing::Test
{
protected:
    void SetUp() override
    {
        // One folder per test: CTest runs the tests of this program in parallel processes.
        dir_ = scratch(std::string("baseline_workflow_") +
                       ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::remove_all(dir_);
        fs::create_directories(dir_);
        const char *update = std::getenv("PATHLAB_UPDATE_BASELINES");
        saved_ = update != nullptr ? std::optional<std::string>(update) : std::nullopt;
        unsetenv("PATHLAB_UPDATE_BASELINES");
    }
    void TearDown() override
    {
        if (saved_)
            setenv("PATHLAB_UPDATE_BASELINES", saved_->c_str(), 1);
    }
    fs::path dir_;
    std::optional<std::string> saved_;
};

TEST_F(BaselineWorkflow, MissingBaselineFailsAfterWritingTheActualImage)
{
    const BaselineResult r = checkBaseline(pattern(), dir_ / "new.png", dir_ / "out");
    EXPECT_FALSE(r.passed);
    EXPECT_EQ(r.actualPath, dir_ / "out" / "new.actual.png");
    EXPECT_TRUE(fs::exists(r.actualPath));
    EXPECT_FALSE(fs::exists(dir_ / "new.png"));
    EXPECT_NE(r.message.find(r.actualPath.string()), std::string::npos) << r.message;
}

TEST_F(BaselineWorkflow, MismatchWritesActualAndDiffAndNamesThem)
{
    pattern().writePng(dir_ / "scene.png");
    Image actual = pattern();
    shift(actual, 5, 5, 6, 6, 90);
    const BaselineResult r = checkBaseline(actual, dir_ / "scene.png", dir_ / "out");
    EXPECT_FALSE(r.passed);
    EXPECT_TRUE(fs::exists(dir_ / "out" / "scene.actual.png"));
    EXPECT_TRUE(fs::exists(dir_ / "out" / "scene.diff.png"));
    EXPECT_NE(r.message.find("scene.actual.png"), std::string::npos) << r.message;
    EXPECT_NE(r.message.find("scene.diff.png"), std::string::npos) << r.message;
    EXPECT_EQ(Image::readPng(dir_ / "out" / "scene.actual.png"), actual);
}

TEST_F(BaselineWorkflow, MatchPassesAndWritesNothing)
{
    pattern().writePng(dir_ / "same.png");
    const BaselineResult r = checkBaseline(pattern(), dir_ / "same.png", dir_ / "out");
    EXPECT_TRUE(r.passed) << r.message;
    EXPECT_FALSE(fs::exists(dir_ / "out"));
}

TEST_F(BaselineWorkflow, UpdateModeRewritesOnlyChangedBaselines)
{
    setenv("PATHLAB_UPDATE_BASELINES", "1", 1);
    const BaselineResult created = checkBaseline(pattern(), dir_ / "b.png", dir_ / "out");
    EXPECT_TRUE(created.passed);
    EXPECT_TRUE(created.updated);
    EXPECT_EQ(Image::readPng(dir_ / "b.png"), pattern());

    const auto writtenAt = fs::last_write_time(dir_ / "b.png");
    const BaselineResult same = checkBaseline(pattern(), dir_ / "b.png", dir_ / "out");
    EXPECT_TRUE(same.passed);
    EXPECT_FALSE(same.updated);
    EXPECT_EQ(fs::last_write_time(dir_ / "b.png"), writtenAt);

    Image changed = pattern();
    shift(changed, 0, 0, 10, 10, 50);
    const BaselineResult rewritten = checkBaseline(changed, dir_ / "b.png", dir_ / "out");
    EXPECT_TRUE(rewritten.updated);
    EXPECT_EQ(Image::readPng(dir_ / "b.png"), changed);
}

}  // namespace
}  // namespace pathlab::render
