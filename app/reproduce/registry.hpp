#pragma once
// The paper's figures and tables as a registry: each Item names the runs it needs (Studies: a
// preset swept over the keys the caption varies, as `vibrogas sweep` does), and a build function
// that turns their results into plots, files and claim checks. `vibrogas reproduce` runs the
// studies (app/reproduce/command.cpp) and writes what the builds return (app/reproduce/report.hpp).
//
// A study's runs go to DIR/runs/<full|quick>/<study name>/<point>/rep<r>/ (merged/ with replicas),
// so runs of other statistics never mix and a complete run is reused by the next call.

#include <functional>
#include <string>
#include <vector>

#include "app/reproduce/claims.hpp"
#include "app/reproduce/study_data.hpp"
#include "render/draw/figure.hpp"

namespace vg::app::reproduce {

struct Study {
    std::string name;                  // unique over the registry: the folder under DIR/runs/<mode>/
    std::string preset;                // a preset's name (assets/presets/<preset>.toml)
    std::vector<std::string> vary;     // "KEY=v1,v2,..." as for `vibrogas sweep --vary`
    bool zip = false;                  // the --vary lists side by side
    int replicas = 4;                  // full statistics: seeds S..S+R-1, merged (replica-spread errors)
    int quick_replicas = 3;            // --quick
    double quick_average_time = 4000;  // --quick: average.time (full: the preset's)
    std::vector<std::string> sets;     // --set for every run of the study
};

struct PlotFile {
    std::string name;  // file stem: DIR/<name>.png and DIR/<name>.csv
    render::Figure figure;
    int width = 900, height = 640;
};

struct TextFile {
    std::string name;  // DIR/<name>
    std::string text;
};

struct ItemOutput {
    std::vector<PlotFile> plots;
    std::vector<TextFile> files;
    std::vector<Claim> claims;
    std::string html;   // extra HTML for the report (a table), may be empty
    std::string notes;  // what was chosen where the paper is silent, findings (plain text)
};

struct Item {
    std::string id;       // "fig3", "table1": what --only takes
    std::string title;    // "Fig. 3: temperature profiles and anisotropy"
    std::string caption;  // the paper's caption, abridged
    std::vector<Study> studies;
    std::function<ItemOutput(const Inputs&)> build;
};

// Every figure and table, in the paper's order.
const std::vector<Item>& paper_items();

// The figures and tables of each part (figures_profiles.cpp: Figs. 1, 2, 4, 5; figures_mono.cpp:
// 3, 8; figures_distributions.cpp: 6, 7, 9, 10; figures_mixture.cpp: 11-17; tables.cpp).
void add_profile_items(std::vector<Item>& items);
void add_mono_items(std::vector<Item>& items);
void add_distribution_items(std::vector<Item>& items);
void add_mixture_items(std::vector<Item>& items);
void add_table_items(std::vector<Item>& items);

}  // namespace vg::app::reproduce
