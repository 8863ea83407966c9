#include "app/make_world.hpp"

#include <stdexcept>

#include "app/cli_errors.hpp"

namespace vg::app {

World make_world(const WorldDef& def) {
    try {
        return World(def);
    } catch (const std::invalid_argument& e) {
        throw UsageError(e.what());
    }
}

}  // namespace vg::app
