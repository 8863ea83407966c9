#pragma once
// Text made to fit the room it is drawn in (issue 14: a title cut at its panel's edge,
// "restitutio"; a caption "final profiles of run DIR, ..." with no room at 1280x720): cut with an
// ellipsis at its end, or a path in it shortened from the left. Pure string functions; `width` is
// the drawn width of a string (the font's).

#include <functional>
#include <string>

namespace vg::render {

using TextWidth = std::function<float(const std::string&)>;

// The ellipsis drawn where text is cut (ASCII: the pixel font has no U+2026).
inline constexpr const char* kEllipsis = "...";

// `text` if it is no wider than `room`; else its longest start (cut at a character, trailing
// spaces and punctuation dropped) followed by "..." that fits ("mu(alpha_1d): pairs' 1-D re...");
// "" when not even "..." fits.
std::string ellipsized(const std::string& text, float room, const TextWidth& width);
// The same cut whether or not `text` fits: the longest start followed by "..." (a line of a
// wrapped label whose further lines have no room).
std::string cut_with_ellipsis(const std::string& text, float room, const TextWidth& width);

// `text` with its paths (words holding a '/') shortened from the left, a leading component at a
// time, to "..." and the components kept (".../runs/default,"), until fits(result) or only the
// last component is left. Words without a '/' are kept whole. Returns the first candidate that
// fits, else the shortest.
std::string shortened_paths(const std::string& text, const std::function<bool(const std::string&)>& fits);

}  // namespace vg::render
