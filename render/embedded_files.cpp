#include "render/embedded_files.hpp"

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace vg::render {

std::optional<std::string_view> embedded_file(std::string_view name) {
    for (std::size_t i = 0; i < kEmbeddedFileCount; ++i) {
        if (name == kEmbeddedFiles[i].name) return std::string_view(kEmbeddedFiles[i].data, kEmbeddedFiles[i].size);
    }
    return std::nullopt;
}

std::string shader_source(std::string_view name) {
    if (const char* dir = std::getenv("VIBROGAS_SHADER_DIR"); dir != nullptr && *dir != '\0') {
        const std::string path = std::string(dir) + "/" + std::string(name);
        std::ifstream in(path, std::ios::binary);
        if (!in) throw std::runtime_error("VIBROGAS_SHADER_DIR is set but " + path + " cannot be read");
        std::ostringstream text;
        text << in.rdbuf();
        return text.str();
    }
    if (auto file = embedded_file(name)) return std::string(*file);
    throw std::runtime_error("no embedded shader named " + std::string(name));
}

}  // namespace vg::render
