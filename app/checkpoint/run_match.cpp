#include "app/checkpoint/run_match.hpp"

#include <nlohmann/json.hpp>

namespace vg::app {

std::string run_parameters_json(const RunFile& run) {
    nlohmann::json j = to_json(run);
    j.erase("output");
    j["trajectory_every"] = run.output.trajectory_every;
    return j.dump();
}

std::uint64_t run_parameters_hash(const RunFile& run) {
    std::uint64_t h = 0xcbf29ce484222325ULL;
    for (const unsigned char c : run_parameters_json(run)) {
        h ^= c;
        h *= 0x100000001b3ULL;
    }
    return h;
}

void require_same_parameters(const Checkpoint& c, const RunFile& run, const std::string& name,
                             const std::string& where) {
    if (c.meta.parameters_hash == run_parameters_hash(run)) return;
    std::string first = "?";
    try {
        const nlohmann::json patch = nlohmann::json::diff(nlohmann::json::parse(run_parameters_json(run)),
                                                          nlohmann::json::parse(c.meta.parameters_json));
        if (!patch.empty()) first = patch.front().value("path", "?");
    } catch (const std::exception&) {
    }
    throw CheckpointError(name + ": written by a run of other parameters than " + where +
                          " (first difference at " + first +
                          "); it belongs to another run file or flags, not this run");
}

}  // namespace vg::app
