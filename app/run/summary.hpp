#pragma once
// What `vibrogas run` reports from its averages: summary.json (pooled regions, the anisotropy
// plateau, temperature ratios, the eq. (8) fit, the alpha_1d tail, P_yy against the walls and the
// equations of state, the energy balance, bulk P(c_x) moments) and the '#' notes of profiles.csv.

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/run_file/run_file.hpp"
#include "engine/observables/pdf_table.hpp"
#include "engine/observables/profiles.hpp"
#include "engine/observables/restitution.hpp"
#include "engine/observables/steady_state.hpp"

namespace vg::app {

// The averages of one run at its end, t_end.
struct RunAverages {
    const obs::ProfileAccumulator& accumulator;
    const obs::Profiles& profiles;  // accumulator.profiles(t_end)
    double t_end;
    const obs::RestitutionAccumulator& restitution;
    const obs::PdfTable& cx;   // bulk P(c_x), moments with the final field
    obs::EnergyWindow energy;  // walls and driving over the averaging window
    bool walls;                // false in a y-periodic box: no wall force
};

nlohmann::json summary_json(const RunFile& run, const RunAverages& a, bool complete);

// The '#' lines of profiles.csv: what the columns are and how they were averaged.
std::vector<std::string> profiles_notes(const RunFile& run, const obs::Profiles& profiles,
                                        double sample_interval, bool complete);

// A finite number, or null (JSON has no nan).
nlohmann::json json_number(double v);

}  // namespace vg::app
