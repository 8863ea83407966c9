#include "app/explore/parameter_keys.hpp"

namespace vg::app::explore {
namespace {

bool starts_with(const std::string& s, const char* prefix) {
    return s.rfind(prefix, 0) == 0;
}

}  // namespace

KeyEffect key_effect(const std::string& key) {
    if (starts_with(key, "restitution.") || key == "gravity" || starts_with(key, "driving."))
        return KeyEffect::Live;
    if (starts_with(key, "walls.")) {
        // A sinusoidal wall's amplitude, frequency and phase size the cell grid.
        for (const char* fixed : {"amplitude", "frequency", "phase"})
            if (key.size() >= std::string(fixed).size() &&
                key.compare(key.size() - std::string(fixed).size(), std::string::npos, fixed) == 0)
                return KeyEffect::Restart;
        return KeyEffect::Live;  // kind, velocity, temperature, redraw_tangential (a kind to or from
                                 // periodic or sinusoidal is refused in place and waits for restart)
    }
    if (starts_with(key, "observables.") || starts_with(key, "steady.") || starts_with(key, "average.") ||
        starts_with(key, "output.") || key == "title")
        return KeyEffect::Averages;
    return KeyEffect::Restart;
}

}  // namespace vg::app::explore
