#include "render/gl/embedded_files.hpp"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace vg::render {

std::optional<std::string_view> embedded_file(std::string_view name) {
    for (std::size_t i = 0; i < kEmbeddedFileCount; ++i) {
        if (name == kEmbeddedFiles[i].name)
            return std::string_view(kEmbeddedFiles[i].data, kEmbeddedFiles[i].size);
    }
    return std::nullopt;
}

std::optional<std::string> shader_dir() {
    const char* dir = std::getenv("VIBROGAS_SHADER_DIR");
    if (dir == nullptr || *dir == '\0') return std::nullopt;
    return std::string(dir);
}

std::string shader_source(std::string_view name) {
    if (const auto dir = shader_dir()) {
        const std::string fix =
            "; point it at a folder with every shaders/*.vert|frag file, or unset it to use "
            "the built-in shaders";
        std::error_code ec;
        if (!std::filesystem::is_directory(*dir, ec)) {
            throw ShaderDirError("VIBROGAS_SHADER_DIR=" + *dir + " is not a folder" + fix);
        }
        const std::string path = *dir + "/" + std::string(name);
        std::ifstream in(path, std::ios::binary);
        if (!in || std::filesystem::is_directory(path, ec)) {
            throw ShaderDirError("VIBROGAS_SHADER_DIR=" + *dir + " has no readable " + std::string(name) +
                                 fix);
        }
        std::ostringstream text;
        text << in.rdbuf();
        return text.str();
    }
    if (auto file = embedded_file(name)) return std::string(*file);
    throw std::runtime_error("no embedded shader named " + std::string(name));
}

}  // namespace vg::render
