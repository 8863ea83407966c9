#include "render/output/png_io.hpp"

#include <png.h>

#include <cstdio>
#include <memory>
#include <stdexcept>
#include <vector>

#include "fileio/atomic_file.hpp"

namespace vg::render {
namespace {

struct FileCloser {
    void operator()(std::FILE* f) const { std::fclose(f); }
};
using File = std::unique_ptr<std::FILE, FileCloser>;

[[noreturn]] void png_failure(png_structp png, png_const_charp message) {
    auto* what = static_cast<std::string*>(png_get_error_ptr(png));
    if (what != nullptr) *what = message;
    png_longjmp(png, 1);
}

}  // namespace

// libpng reports errors by longjmp: this function keeps no C++ objects with destructors alive
// across png_* calls that may jump (the rows vector is built before setjmp).
static bool write_png_file(std::FILE* f, const Image& image, int level, std::vector<png_text>& chunks,
                           std::string& error) {
    std::vector<png_bytep> rows(static_cast<std::size_t>(image.height));
    for (int y = 0; y < image.height; ++y) {
        rows[static_cast<std::size_t>(y)] = const_cast<png_bytep>(image.at(0, y));
    }
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &error, png_failure, nullptr);
    if (png == nullptr) return false;
    png_infop info = png_create_info_struct(png);
    if (info == nullptr || setjmp(png_jmpbuf(png))) {
        png_destroy_write_struct(&png, &info);
        return false;
    }
    png_init_io(png, f);
    png_set_compression_level(png, level);
    if (level <= 2) png_set_filter(png, 0, PNG_FILTER_SUB);  // cheap filter, good on flat colours
    png_set_IHDR(png, info, static_cast<png_uint_32>(image.width), static_cast<png_uint_32>(image.height), 8,
                 PNG_COLOR_TYPE_RGBA, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
                 PNG_FILTER_TYPE_DEFAULT);
    if (!chunks.empty()) png_set_text(png, info, chunks.data(), static_cast<int>(chunks.size()));
    png_write_info(png, info);
    png_write_image(png, rows.data());
    png_write_end(png, nullptr);
    png_destroy_write_struct(&png, &info);
    return true;
}

void write_png(const std::string& path, const Image& image, int compression_level, const PngText& text) {
    for (const auto& [key, value] : text) {
        if (key.empty() || key.size() > 79)
            throw std::runtime_error("PNG text keyword '" + key + "' for " + path);
    }
    if (image.width <= 0 || image.height <= 0) throw std::runtime_error("empty image for " + path);
    std::vector<png_text> chunks(text.size());  // built here: write_png_file may longjmp
    for (std::size_t k = 0; k < text.size(); ++k) {
        chunks[k].compression = PNG_TEXT_COMPRESSION_NONE;
        chunks[k].key = const_cast<png_charp>(text[k].first.c_str());
        chunks[k].text = const_cast<png_charp>(text[k].second.c_str());
        chunks[k].text_length = text[k].second.size();
    }
    fileio::AtomicFile file(path);  // removed again unless committed
    std::string error;
    bool ok = false;
    {
        File f(std::fopen(file.temporary().c_str(), "wb"));
        if (!f) throw std::runtime_error("cannot write " + path + " (folder missing or not writable)");
        ok = write_png_file(f.get(), image, compression_level, chunks, error);
        ok = (std::fflush(f.get()) == 0) && ok;
    }
    if (!ok) throw std::runtime_error("writing " + path + " failed" + (error.empty() ? "" : ": " + error));
    file.commit();
}

static bool read_png_file(std::FILE* f, Image& out, std::vector<png_bytep>& rows, std::string& error) {
    png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &error, png_failure, nullptr);
    if (png == nullptr) return false;
    png_infop info = png_create_info_struct(png);
    if (info == nullptr || setjmp(png_jmpbuf(png))) {
        png_destroy_read_struct(&png, &info, nullptr);
        return false;
    }
    png_init_io(png, f);
    png_read_info(png, info);
    const auto w = static_cast<int>(png_get_image_width(png, info));
    const auto h = static_cast<int>(png_get_image_height(png, info));
    png_set_expand(png);
    png_set_strip_16(png);
    png_set_gray_to_rgb(png);
    png_set_add_alpha(png, 0xff, PNG_FILLER_AFTER);
    png_read_update_info(png, info);
    out.resize(w, h);
    rows.resize(static_cast<std::size_t>(h));
    for (int y = 0; y < h; ++y) rows[static_cast<std::size_t>(y)] = out.at(0, y);
    png_read_image(png, rows.data());
    png_read_end(png, nullptr);
    png_destroy_read_struct(&png, &info, nullptr);
    return true;
}

Image read_png(const std::string& path) {
    File f(std::fopen(path.c_str(), "rb"));
    if (!f) throw std::runtime_error("cannot read " + path);
    Image image;
    std::vector<png_bytep> rows;  // owned here: read_png_file may longjmp
    std::string error;
    if (!read_png_file(f.get(), image, rows, error)) {
        throw std::runtime_error("cannot decode " + path + (error.empty() ? "" : ": " + error));
    }
    return image;
}

static bool read_png_text_file(std::FILE* f, PngText& out, std::string& error) {
    png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &error, png_failure, nullptr);
    if (png == nullptr) return false;
    png_infop info = png_create_info_struct(png);
    if (info == nullptr || setjmp(png_jmpbuf(png))) {
        png_destroy_read_struct(&png, &info, nullptr);
        return false;
    }
    png_init_io(png, f);
    png_read_info(png, info);  // text chunks before the image data (where write_png puts them)
    png_textp chunks = nullptr;
    const int n = png_get_text(png, info, &chunks, nullptr);
    for (int k = 0; k < n; ++k)
        out.emplace_back(chunks[k].key, std::string(chunks[k].text, chunks[k].text_length));
    png_destroy_read_struct(&png, &info, nullptr);
    return true;
}

PngText read_png_text(const std::string& path) {
    File f(std::fopen(path.c_str(), "rb"));
    if (!f) throw std::runtime_error("cannot read " + path);
    PngText text;  // owned here: read_png_text_file may longjmp
    std::string error;
    if (!read_png_text_file(f.get(), text, error)) {
        throw std::runtime_error("cannot decode " + path + (error.empty() ? "" : ": " + error));
    }
    return text;
}

}  // namespace vg::render
