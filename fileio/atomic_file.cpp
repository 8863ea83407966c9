#include "fileio/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>
#include <stdexcept>

namespace vg::fileio {

std::string temporary_name_for(const std::string& path) {
    // Created here with O_EXCL, so no other writer (thread or process) holds the name, and with mode
    // 0666 under the umask, as a plain fopen would give (mkstemp's 0600 stayed on the renamed file).
    const std::filesystem::path p(path);
    for (int attempt = 0; attempt < 1000; ++attempt) {
        std::string file(1, '.');  // (appended: GCC 12 -O3 warns falsely on "." + string)
        file.append(p.filename().string())
            .append(".tmp-")
            .append(std::to_string(::getpid()))
            .append("-")
            .append(std::to_string(attempt));
        const std::string name = (p.parent_path() / file).string();
        const int fd = ::open(name.c_str(), O_CREAT | O_EXCL | O_WRONLY | O_CLOEXEC, 0666);
        if (fd >= 0) {
            ::close(fd);
            return name;
        }
        if (errno != EEXIST) break;
    }
    throw std::runtime_error("cannot write " + path +
                             " (folder missing or not writable: " + std::strerror(errno) + ")");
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

AtomicFile::AtomicFile(std::string path) : path_(std::move(path)), temporary_(temporary_name_for(path_)) {}

AtomicFile::~AtomicFile() {
    if (committed_) return;
    std::error_code ec;
    std::filesystem::remove(temporary_, ec);
}

void AtomicFile::commit() {
    commit_file(temporary_, path_);  // removes the temporary when it throws
    committed_ = true;
}

void write_file_atomic(const std::string& path, std::string_view bytes) {
    AtomicFile file(path);
    {
        struct Closer {
            void operator()(std::FILE* f) const { std::fclose(f); }
        };
        std::unique_ptr<std::FILE, Closer> out(std::fopen(file.temporary().c_str(), "wb"));
        if (!out) throw std::runtime_error("cannot write " + path + ": " + std::strerror(errno));
        bool ok = std::fwrite(bytes.data(), 1, bytes.size(), out.get()) == bytes.size() &&
                  std::fflush(out.get()) == 0;
        int error = ok ? 0 : errno;
        if (std::fclose(out.release()) != 0 && ok) {
            ok = false;
            error = errno;
        }
        if (!ok) throw std::runtime_error("error while writing " + path + ": " + std::strerror(error));
    }
    file.commit();
}

}  // namespace vg::fileio
