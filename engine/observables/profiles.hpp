#pragma once
// Height profiles of the steady state (paper III.B, III.C, IV.A, IV.B): time averages over sampling
// ticks in n_bins horizontal slices, per species and total, with block-average error bars.
//
// What is measured (per species s, slice b; sums run over samples and the particles whose centre is
// in the slice; Ns = number of samples, A_b = lx * dy the slice area):
//   rho_s  = sum 1 / (Ns A_b)                eta = pi/4 sum_s rho_s sigma_s^2
//   Tx_s   = sum m v_x^2 / sum 1             Ty_s likewise; T_s = (Tx_s + Ty_s) / 2 (2D, paper II)
//   Tr_s   = sum I w^2 / sum 1               (one rotational degree of freedom in 2D)
//   A      = (Ty - Tx) / (2 T)
//   total T, Tx, Ty, Tr: number-weighted over species (sum over all particles / total count).
// No mean flow is subtracted (the steady state has none; a check column u_y is written).
//
// Measured pressure tensor (the paper never had it): Irving-Kirkwood slab averages,
//   P_ab(b) = [ sum m v_a v_b ] / (Ns A_b)                                  kinetic
//           + sum_collisions dp_i,a (r_i - r_j)_b f_b / (lx dy tau)         collisional
//           + sum_wall hits  dp_a (r - r_wall)_b f_b / (lx dy tau)          wall contact
// where f_b is the fraction of the segment between the two centres (or between the wall and the
// centre) that lies in slice b, and tau the averaging time. For yy this is the momentum flux through
// every horizontal line, averaged over the slice: in a steady state it is flat and equals the mean
// wall force per unit length, including the layers within sigma/2 of a wall that centres cannot
// enter (there the wall-contact term carries the whole flux). P_yy_measured excludes nothing.

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "engine/event_observer.hpp"
#include "engine/snapshot.hpp"
#include "engine/state_bytes.hpp"

namespace vg::obs {

// One named column of a profile table: a value and its error (block averaging) per slice.
struct Column {
    std::string name;  // CSV header name: "rho", "T_1", "P_yy_measured", ...
    std::vector<double> value;
    std::vector<double> error;  // standard error of the mean from block averages (NaN if unknown)
};

// A complete profile table: slice centres and named columns (per species names end in "_<name>").
struct Profiles {
    std::vector<double> y;  // slice centres
    double dy = 0.0;        // slice height
    double lx = 0.0, ly = 0.0;
    std::size_t samples = 0;  // sampling ticks averaged
    double duration = 0.0;    // simulated averaging time tau
    int blocks = 0;           // blocks used for the error bars
    std::vector<std::string> species_names;
    std::vector<Column> columns;

    // The column named `name`; throws std::out_of_range naming it when absent.
    const Column& at(std::string_view name) const;
    const Column* find(std::string_view name) const;
    bool empty() const { return y.empty(); }
};

// Named scalars with errors (region averages, fit results, summary values).
struct Scalar {
    std::string name;
    double value = 0.0;
    double error = 0.0;
};

// A pooled region [lo, hi] * ly (e.g. "mid_cell" 0.4-0.6): all particles in it pooled, per species.
struct RegionDef {
    std::string name;
    double lo = 0.4, hi = 0.6;  // in units of ly
};

struct RegionValues {
    std::string name;
    double lo = 0.0, hi = 0.0;   // units of ly
    std::vector<Scalar> values;  // rho, T, Tx, Ty, Tr, A (+ _<species>), gamma* for 2 species
    const Scalar& at(std::string_view name) const;
};

struct ProfileConfig {
    int bins = 50;
    double lx = 0.0, ly = 0.0;
    // y periodic: a stress segment leaving [0, ly] continues at the other side. With walls it ends
    // there: a sinusoidal wall dips below 0 (rises above ly), and the part of a wall-contact segment
    // beyond the profile crosses no line of it.
    bool periodic_y = false;
    std::vector<SpeciesInfo> species;  // from the Snapshot / resolved definition
    std::vector<double> alpha;         // resolved ns x ns normal restitution (for the EOS columns)
    std::vector<RegionDef> regions{{"mid_cell", 0.4, 0.6}};
};

// The raw sums of one block (public so accumulators are plain copyable values).
struct ProfileSums {
    std::size_t samples = 0;
    double duration = 0.0;
    // Per species and slice, index s * bins + b: sums over samples of particle quantities.
    std::vector<double> n, mvx2, mvy2, mvxvy, iw2, vy;
    // Per slice: collisional + wall-contact stress sums (momentum x length, before / (A_b tau)).
    std::vector<double> coll_xx, coll_yy, coll_xy;
    double wall_impulse[2] = {0.0, 0.0};  // momentum given by bottom / top walls (top < 0)
    // Per region and species, index r * ns + s (over the same `samples` ticks).
    std::vector<double> rn, rmvx2, rmvy2, riw2;
};

// What species s is called (vg::species_label): the suffix of per-species columns.
std::string species_label(const std::vector<SpeciesInfo>& species, std::size_t s);

// Accumulates profiles. Feed it snapshots with sample() at fixed sim-time intervals and register it
// as an EventObserver for the collisional and wall-contact stress; end_block() closes a block.
class ProfileAccumulator : public EventObserver {
  public:
    explicit ProfileAccumulator(const ProfileConfig& config);

    // Starts (or restarts) averaging at sim time t: forgets everything accumulated.
    void start(double t);
    void sample(const Snapshot& snapshot);
    void on_collision(const CollisionRecord& c) override;
    void on_wall(const WallRecord& w) override;
    // Closes the current block at sim time t (its duration is t - previous boundary).
    void end_block(double t);

    // Averages over all closed blocks plus the open one up to sim time t (errors from the closed
    // blocks, or NaN when fewer than two are closed).
    Profiles profiles(double t) const;
    std::vector<RegionValues> regions(double t) const;

    // Mean force per unit length exerted by the bottom [0] and top [1] walls on the gas over the
    // averaging time (both positive for a confined gas), with block errors.
    Scalar wall_pressure(int side, double t) const;

    const ProfileConfig& config() const { return config_; }
    // The accumulated values as bytes (checkpoints, engine/state_bytes.hpp). load() reads them into
    // one made with the same configuration, and throws StateError if the layout differs.
    void save(ByteWriter& out) const;
    void load(ByteReader& in);
    int bin_of(double y) const;
    std::size_t closed_blocks() const { return closed_.size(); }

  private:
    void deposit_segment(double y_a, double y_b, double dpx, double dpy, double dx, double dy);
    ProfileSums total(double t) const;

    ProfileConfig config_;
    std::size_t ns_ = 1;
    double t_start_ = 0.0, t_block_ = 0.0;
    std::vector<ProfileSums> closed_;
    ProfileSums open_;
};

}  // namespace vg::obs
