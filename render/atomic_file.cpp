#include "render/atomic_file.hpp"

#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <stdexcept>

namespace vg::render {

std::string temporary_name_for(const std::string& path) {
    static std::atomic<unsigned> counter{0};
    const std::filesystem::path p(path);
    std::string name(1, '.');
    name.append(p.filename().string());
    name.append(".tmp-");
    name.append(std::to_string(::getpid()));
    name.push_back('-');
    name.append(std::to_string(counter.fetch_add(1)));
    return (p.parent_path() / name).string();
}

void commit_file(const std::string& temporary, const std::string& path) {
    std::error_code ec;
    std::filesystem::rename(temporary, path, ec);
    if (ec) {
        const std::string reason = ec.message();
        std::filesystem::remove(temporary, ec);
        throw std::runtime_error("cannot rename " + temporary + " to " + path + ": " + reason);
    }
}

}  // namespace vg::render
