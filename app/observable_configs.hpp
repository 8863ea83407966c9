#pragma once
// What a run file asks the observables to measure, for the world it describes: one place for
// `vibrogas run`, the live plots of `vibrogas render` and the plots of a stored trajectory.

#include <vector>

#include "app/run_file/run_file.hpp"
#include "engine/observables/profiles.hpp"
#include "engine/observables/restitution.hpp"
#include "engine/observables/velocity_pdfs.hpp"
#include "engine/snapshot.hpp"
#include "engine/world.hpp"

namespace vg::app {

// Profiles in o.bins slices, with the "mid_cell" and "bulk" pooled regions, for the box and species
// of `snapshot` and the resolved pair restitutions `alpha` (WorldDef::alpha).
obs::ProfileConfig profile_config(const ObservablesDef& o, const Snapshot& snapshot,
                                  const std::vector<double>& alpha);
obs::VelocityPdfConfig velocity_pdf_config(const ObservablesDef& o, const Snapshot& snapshot);

// The same for a live world (its box is the snapshot's).
obs::ProfileConfig profile_config(const RunFile& run, const World& world, const Snapshot& snapshot);
obs::VelocityPdfConfig velocity_pdf_config(const RunFile& run, const World& world, const Snapshot& snapshot);
obs::RestitutionConfig restitution_config(const RunFile& run);

}  // namespace vg::app
