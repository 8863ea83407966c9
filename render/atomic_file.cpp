#include "render/atomic_file.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <stdexcept>

namespace vg::render {

std::string temporary_name_for(const std::string& path) {
    // mkstemp picks a name no other writer holds (thread or process) and creates the file, so no
    // counter has to be kept; the writer then reopens it by name.
    const std::filesystem::path p(path);
    std::string file(1, '.');  // (appended: GCC 12 -O3 warns falsely on "." + string)
    file.append(p.filename().string()).append(".tmp-XXXXXX");
    std::string name = (p.parent_path() / file).string();
    const int fd = ::mkstemp(name.data());
    if (fd < 0) {
        throw std::runtime_error("cannot write " + path +
                                 " (folder missing or not writable: " + std::strerror(errno) + ")");
    }
    ::close(fd);
    return name;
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
