// PNG files: lossless round trip, atomic writes, frame sequence naming, clear errors.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>

#include "render/output/png_io.hpp"
#include "render/output/png_sink.hpp"
#include "tests/support/scratch_dir.hpp"

namespace vg::render {
namespace {

namespace fs = std::filesystem;

Image pattern(int w, int h, int seed) {
    Image img;
    img.resize(w, h);
    for (std::size_t i = 0; i < img.rgba.size(); ++i)
        img.rgba[i] = static_cast<std::uint8_t>((i * 31 + seed) % 251);
    return img;
}

TEST(PngIo, RoundTripIsLosslessAndTopRowFirst) {
    const std::string path = vg::testing::test_dir().string() + "/roundtrip.png";
    const Image img = pattern(37, 23, 5);
    write_png(path, img);
    const Image back = read_png(path);
    EXPECT_EQ(back.width, 37);
    EXPECT_EQ(back.height, 23);
    EXPECT_EQ(back.rgba, img.rgba);
}

// Text chunks (tEXt) are written before the image and read back in order, the image unchanged.
TEST(PngIo, TextChunksRoundTrip) {
    const std::string path = std::string(VIBROGAS_TEST_OUTPUT_DIR) + "/text.png";
    const Image img = pattern(9, 7, 3);
    const PngText text{
        {"Title", "a gas"}, {"vibrogas.seed", "42"}, {"vibrogas.parameters", "{\"a\": [1, 2]}"}};
    write_png(path, img, kFastPngLevel, text);
    EXPECT_EQ(read_png_text(path), text);
    EXPECT_EQ(read_png(path).rgba, img.rgba);
    EXPECT_THROW(write_png(path, img, kFastPngLevel, {{"", "no keyword"}}), std::runtime_error);
}

// A written file gets the mode any program's would, 0666 under the umask: a temporary made
// with mkstemp kept its 0600 through the rename, so others could not read the frames.
TEST(PngIo, WrittenFilesHonourTheUmask) {
    const mode_t old = ::umask(022);
    const std::string path = vg::testing::test_dir().string() + "/mode.png";
    write_png(path, pattern(2, 2, 1));
    ::umask(old);
    struct stat st {};
    ASSERT_EQ(::stat(path.c_str(), &st), 0);
    EXPECT_EQ(st.st_mode & 0777, 0644u);
}

TEST(PngIo, UnwritableFolderIsAClearErrorAndLeavesNothing) {
    try {
        write_png("/nonexistent-folder/a.png", pattern(4, 4, 0));
        FAIL() << "expected an error";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("/nonexistent-folder/a.png"), std::string::npos) << e.what();
    }
}

TEST(PngSequenceSink, WritesNumberedFramesInOrder) {
    const std::string dir = vg::testing::scratch_dir().string();
    {
        PngSequenceSink sink(dir, 2);
        for (int k = 0; k < 7; ++k) sink.push(pattern(16, 8, k));
        sink.finish();
        EXPECT_EQ(sink.written(), 7u);
    }
    for (int k = 0; k < 7; ++k) EXPECT_EQ(read_png(frame_path(dir, k)).rgba, pattern(16, 8, k).rgba) << k;
    EXPECT_EQ(frame_path(dir, 42), dir + "/000042.png");
    EXPECT_FALSE(fs::exists(frame_path(dir, 7)));
}

TEST(PngSequenceSink, ReportsAWriteFailure) {
    PngSequenceSink sink("/nonexistent-folder", 2);
    sink.push(pattern(4, 4, 0));
    EXPECT_THROW(sink.finish(), std::runtime_error);
}

}  // namespace
}  // namespace vg::render
