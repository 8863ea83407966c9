#include "render/draw/text_fit.hpp"

#include <vector>

namespace vg::render {

std::string ellipsized(const std::string& text, float room, const TextWidth& width) {
    return width(text) <= room ? text : cut_with_ellipsis(text, room, width);
}

std::string cut_with_ellipsis(const std::string& text, float room, const TextWidth& width) {
    if (width(kEllipsis) > room) return "";
    // The longest start that fits with the ellipsis (widths grow with length: a binary search).
    std::size_t lo = 0, hi = text.size();
    while (lo < hi) {
        const std::size_t mid = (lo + hi + 1) / 2;
        if (width(text.substr(0, mid) + kEllipsis) <= room)
            lo = mid;
        else
            hi = mid - 1;
    }
    std::size_t n = lo;
    while (n > 0 && (text[n - 1] == ' ' || text[n - 1] == ',' || text[n - 1] == ':' || text[n - 1] == ';'))
        --n;
    return text.substr(0, n) + kEllipsis;
}

namespace {

// The word's leading components dropped `drop` times: "a/b/c" with drop 1 is ".../b/c". A leading
// '/' (an absolute path) counts as a component of its own.
std::string drop_components(const std::string& word, std::size_t drop) {
    std::size_t at = 0;
    for (std::size_t k = 0; k < drop; ++k) {
        const std::size_t slash = word.find('/', at);
        if (slash == std::string::npos) return {};
        at = slash + 1;
    }
    return std::string(kEllipsis) + "/" + word.substr(at);
}

}  // namespace

std::string shortened_paths(const std::string& text, const std::function<bool(const std::string&)>& fits) {
    if (fits(text)) return text;
    // The words, and which hold a path.
    std::vector<std::string> words;
    for (std::size_t a = 0; a <= text.size();) {
        std::size_t b = text.find(' ', a);
        if (b == std::string::npos) b = text.size();
        words.push_back(text.substr(a, b - a));
        a = b + 1;
    }
    auto join = [&](const std::vector<std::string>& w) {
        std::string s;
        for (std::size_t k = 0; k < w.size(); ++k) s += (k ? " " : "") + w[k];
        return s;
    };
    std::string shortest = text;
    std::vector<std::string> now = words;
    // Shorten every path word one component more each round, until one fits or none can shrink.
    for (std::size_t drop = 1;; ++drop) {
        bool shrunk = false;
        for (std::size_t k = 0; k < words.size(); ++k) {
            const std::string& w = words[k];
            const std::size_t last_slash = w.rfind('/');
            // A path, and a component left to drop (the last one, after the last '/', stays).
            if (last_slash == std::string::npos || last_slash + 1 >= w.size()) continue;
            std::size_t slashes = 0;
            for (char c : w) slashes += c == '/' ? 1 : 0;
            if (drop > slashes) continue;
            now[k] = drop_components(w, drop);
            shrunk = true;
        }
        if (!shrunk) return shortest;
        shortest = join(now);
        if (fits(shortest)) return shortest;
    }
}

}  // namespace vg::render
