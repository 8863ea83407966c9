#include "app/explore/serve/frame_encoding.hpp"

#include <png.h>
#include <turbojpeg.h>

#include <memory>
#include <stdexcept>

namespace vg::app::explore {

std::string encode_jpeg(const render::Image& image, int quality) {
    const std::unique_ptr<void, int (*)(tjhandle)> tj(tjInitCompress(), tjDestroy);
    if (!tj) throw std::runtime_error("libjpeg-turbo: cannot start a compressor");
    unsigned char* out = nullptr;
    unsigned long size = 0;
    if (tjCompress2(tj.get(), image.rgba.data(), image.width, image.width * 4, image.height, TJPF_RGBA, &out,
                    &size, TJSAMP_420, quality, TJFLAG_FASTDCT) != 0) {
        tjFree(out);
        throw std::runtime_error(std::string("libjpeg-turbo: ") + tjGetErrorStr2(tj.get()));
    }
    std::string bytes(reinterpret_cast<const char*>(out), size);
    tjFree(out);
    return bytes;
}

namespace {

void append(png_structp png, png_bytep data, png_size_t n) {
    static_cast<std::string*>(png_get_io_ptr(png))->append(reinterpret_cast<const char*>(data), n);
}

void no_flush(png_structp) {}

}  // namespace

std::string encode_png(const render::Image& image, int level) {
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
    if (!png) throw std::runtime_error("libpng: cannot start an encoder");
    png_infop info = png_create_info_struct(png);
    std::string bytes;
    if (!info || setjmp(png_jmpbuf(png))) {
        png_destroy_write_struct(&png, &info);
        throw std::runtime_error("libpng: encoding the frame failed");
    }
    png_set_write_fn(png, &bytes, append, no_flush);
    png_set_compression_level(png, level);
    png_set_IHDR(png, info, static_cast<png_uint_32>(image.width), static_cast<png_uint_32>(image.height), 8,
                 PNG_COLOR_TYPE_RGBA, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
                 PNG_FILTER_TYPE_DEFAULT);
    png_write_info(png, info);
    for (int y = 0; y < image.height; ++y) png_write_row(png, const_cast<png_bytep>(image.at(0, y)));
    png_write_end(png, nullptr);
    png_destroy_write_struct(&png, &info);
    return bytes;
}

}  // namespace vg::app::explore
