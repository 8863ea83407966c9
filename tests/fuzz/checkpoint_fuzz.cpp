// libFuzzer target for the checkpoint reader (app/checkpoint/, engine World::restore and the
// accumulators' load): whatever the bytes, reading either refuses them with CheckpointError or
// StateError (or EngineError / std::invalid_argument from the restored world's checks) or gives a
// state, never a crash, a hang or undefined behaviour.
//
// The first byte picks what the rest is, so every layer is reached despite the checksums:
//   0: a whole checkpoint file (the envelope's checks: magic, header CRC, format, size, CRC);
//   1: a payload behind a valid header (the META section and the run-file recipe);
//   2: a World state of a fixed 24-disk world (World::restore's checks and validation), then the
//      observables' sections as a run's checkpoint holds them.
// Seeds: tests/fuzz/corpus/checkpoint (tests/fuzz/make_checkpoint_corpus.cpp writes them).
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <vector>

#include "app/checkpoint/checkpoint_file.hpp"
#include "engine/observables/profiles.hpp"
#include "engine/observables/restitution.hpp"
#include "engine/observables/steady_state.hpp"
#include "engine/observables/velocity_pdfs.hpp"
#include "engine/world.hpp"
#include "tests/fuzz/checkpoint_fuzz_world.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size < 1) return 0;
    const std::vector<std::uint8_t> rest(data + 1, data + size);
    try {
        switch (data[0] % 3) {
            case 0:
                (void)vg::app::decode_checkpoint(rest, "fuzz");
                break;
            case 1:
                (void)vg::app::decode_checkpoint(vg::app::wrap_payload(rest), "fuzz");
                break;
            default: {
                vg::ByteReader in(rest);
                vg::World w = vg::World::restore(vg::fuzz::checkpoint_world(), in);
                vg::fuzz::Accumulators a(w);
                a.load(in);
                w.advance_events(64);  // a restored state must also run
                break;
            }
        }
    } catch (const vg::app::CheckpointError&) {
    } catch (const vg::StateError&) {
    } catch (const vg::EngineError&) {
    } catch (const std::invalid_argument&) {
    }
    return 0;
}
