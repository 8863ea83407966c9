#include "app/make_world.hpp"

#include <unistd.h>

#include <new>
#include <stdexcept>
#include <string>

#include "app/cli_errors.hpp"
#include "app/number_format.hpp"

namespace vg::app {
namespace {

std::string gigabytes(double bytes) {
    return fixed(bytes / 1e9, 1) + " GB";
}

std::size_t disks_of(const WorldDef& def) {
    const WorldDef r = resolve(def);
    std::size_t n = 0;
    for (const SpeciesDef& s : r.species) n += s.count;
    return n;
}

}  // namespace

std::size_t physical_memory() {
    const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGESIZE);
    return pages > 0 && page > 0 ? static_cast<std::size_t>(pages) * static_cast<std::size_t>(page) : 0;
}

World make_world(const WorldDef& def, std::size_t available_bytes) {
    return make_world(
        def, [] { return false; }, available_bytes);
}

World make_world(const WorldDef& def, const std::function<bool()>& stop, std::size_t available_bytes) {
    if (const auto err = check(def)) throw UsageError(err->parameter + ": " + err->message);
    const std::size_t n = disks_of(def);
    const double need = kBytesPerDisk * static_cast<double>(n);
    const std::string too_big = "the number of particles: " + std::to_string(n) + " disks need about " +
                                gigabytes(need) + " of memory (about " +
                                std::to_string(static_cast<int>(kBytesPerDisk)) + " bytes each)";
    if (available_bytes > 0 && need > static_cast<double>(available_bytes))
        throw UsageError(too_big + ", more than this machine's " +
                         gigabytes(static_cast<double>(available_bytes)) +
                         " allows; lower the number of particles");
    try {
        return World(def, stop);
    } catch (const std::invalid_argument& e) {
        throw UsageError(e.what());
    } catch (const std::bad_alloc&) {
        throw UsageError(too_big + ", and allocating it failed; lower the number of particles");
    }
}

}  // namespace vg::app
