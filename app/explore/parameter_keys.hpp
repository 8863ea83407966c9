#pragma once
// What a change of a run-file key needs: the engine applies it in place (restitution, walls,
// gravity, driving: engine/live_parameters.hpp), it only restarts the averages (what is measured
// and how), or it needs a new world (disks, box, species, seed, engine options) behind "restart".

#include <string>

namespace vg::app::explore {

enum class KeyEffect { Live, Averages, Restart };

KeyEffect key_effect(const std::string& key);

}  // namespace vg::app::explore
