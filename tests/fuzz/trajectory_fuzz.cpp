// libFuzzer target for the trajectory reader (app/trajectory/trajectory_reader.hpp): any bytes,
// written to a file as HDF5 needs one, must give either a reader or a TrajectoryError, never a
// crash, hang or out-of-bounds access in vibrogas' code. Seeds: tests/fuzz/corpus/trajectory/.
// Build: cmake -DVIBROGAS_FUZZ=ON with clang (scripts/test.sh runs it for 20 s).
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "app/trajectory/h5.hpp"
#include "app/trajectory/trajectory_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    // A .partial name, so the reader may also take its SWMR path.
    struct Scratch {  // removed at exit
        std::filesystem::path path = std::filesystem::temp_directory_path() /
                                     ("vibrogas_fuzz_" + std::to_string(::getpid()) + ".h5.partial");
        ~Scratch() {
            std::error_code ec;
            std::filesystem::remove(path, ec);
        }
    };
    static const Scratch scratch;
    const std::filesystem::path& path = scratch.path;
    {
        std::ofstream out(path, std::ios::binary | std::ios::trunc);
        out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    }
    try {
        const vg::app::TrajectoryReader reader(path);
        vg::Snapshot s;
        // The first, the last and one frame between: every read path, bounded work per input.
        for (std::uint64_t k : {std::uint64_t{0}, reader.frames() / 2, reader.frames() - 1}) {
            reader.read_frame(k, s);
            if (s.size() != reader.size()) __builtin_trap();
            for (std::uint32_t sp : s.species_of) {
                if (sp >= s.species.size()) __builtin_trap();
            }
        }
    } catch (const vg::app::h5::TrajectoryError&) {
    }
    return 0;
}
