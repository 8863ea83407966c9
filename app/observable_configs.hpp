#pragma once
// What a run file asks the observables to measure, for the world it describes: one place for
// `vibrogas run` and the live plots of `vibrogas render`.

#include "app/run_file/run_file.hpp"
#include "engine/observables/profiles.hpp"
#include "engine/observables/restitution.hpp"
#include "engine/observables/velocity_pdfs.hpp"
#include "engine/snapshot.hpp"
#include "engine/world.hpp"

namespace vg::app {

// Profiles in run.observables.bins slices, with the "mid_cell" and "bulk" pooled regions.
obs::ProfileConfig profile_config(const RunFile& run, const World& world, const Snapshot& snapshot);
obs::VelocityPdfConfig velocity_pdf_config(const RunFile& run, const World& world, const Snapshot& snapshot);
obs::RestitutionConfig restitution_config(const RunFile& run);

}  // namespace vg::app
