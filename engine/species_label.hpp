#pragma once
// What species i (0-based) is called in messages, output columns and pictures: its name, or its
// number from 1 when it has none. The one place of that rule: vg::resolve() names unnamed species
// with it, and the observables, the renderer and the run-file reader call it.

#include <cstddef>
#include <string>

namespace vg {

std::string species_label(const std::string& name, std::size_t i);

}  // namespace vg
