#include "app/explore/serve/access_token.hpp"

#include <fcntl.h>
#include <sys/random.h>
#include <sys/stat.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstring>
#include <fstream>

#include "app/cli_errors.hpp"

namespace vg::app::explore {
namespace {

bool is_token(const std::string& t) {
    if (t.size() != 32) return false;
    for (char c : t)
        if (!((c >= '0' && c <= '9') || (c >= 'a' && c <= 'f'))) return false;
    return true;
}

}  // namespace

std::string new_token() {
    std::array<unsigned char, 16> bytes{};
    std::size_t got = 0;
    while (got < bytes.size()) {
        const ssize_t n = getrandom(bytes.data() + got, bytes.size() - got, 0);
        if (n < 0) {
            if (errno == EINTR) continue;
            throw std::runtime_error(std::string("getrandom: ") + std::strerror(errno));
        }
        got += static_cast<std::size_t>(n);
    }
    static constexpr char kHex[] = "0123456789abcdef";
    std::string t;
    for (unsigned char b : bytes) {
        t += kHex[b >> 4];
        t += kHex[b & 15];
    }
    return t;
}

std::string token_from_file(const std::string& path) {
    struct stat st {};
    if (::stat(path.c_str(), &st) == 0) {
        if ((st.st_mode & 077) != 0)
            throw UsageError("--token-file " + path +
                             " can be read by others: chmod 600 it, or remove it for a new one");
        std::ifstream in(path);
        std::string t;
        std::getline(in, t);
        if (!is_token(t))
            throw UsageError("--token-file " + path +
                             " holds no token (32 hex digits): remove it and a new one is written");
        return t;
    }
    const std::string t = new_token();
    // O_EXCL: never write through a file or link someone else put there in the meantime.
    const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
    if (fd < 0)
        throw UsageError("--token-file " + path + ": cannot create it (" + std::strerror(errno) + ")");
    const std::string line = t + "\n";
    const bool ok = ::write(fd, line.data(), line.size()) == static_cast<ssize_t>(line.size());
    if (::close(fd) != 0 || !ok) {
        ::unlink(path.c_str());
        throw UsageError("--token-file " + path + ": cannot write it");
    }
    return t;
}

bool tokens_equal(std::string_view a, std::string_view b) {
    if (a.size() != b.size()) return false;
    unsigned char diff = 0;
    for (std::size_t i = 0; i < a.size(); ++i)
        diff |=
            static_cast<unsigned char>(static_cast<unsigned char>(a[i]) ^ static_cast<unsigned char>(b[i]));
    // volatile: the compiler may not turn the loop into an early exit.
    volatile unsigned char result = diff;
    return result == 0;
}

std::string_view resource_path(std::string_view resource) {
    return resource.substr(0, resource.find('?'));
}

std::string offered_token(std::string_view resource, std::string_view authorization) {
    const auto q = resource.find('?');
    if (q != std::string_view::npos) {
        std::string_view query = resource.substr(q + 1);
        while (!query.empty()) {
            const auto amp = query.find('&');
            const std::string_view pair = query.substr(0, amp);
            if (pair.substr(0, 6) == "token=") return std::string(pair.substr(6));
            if (amp == std::string_view::npos) break;
            query.remove_prefix(amp + 1);
        }
    }
    constexpr std::string_view kBearer = "Bearer ";
    if (authorization.substr(0, kBearer.size()) == kBearer)
        return std::string(authorization.substr(kBearer.size()));
    return {};
}

}  // namespace vg::app::explore
