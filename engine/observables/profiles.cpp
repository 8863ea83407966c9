#include "engine/observables/profiles.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "engine/observables/block_average.hpp"
#include "engine/observables/eos.hpp"
#include "engine/species_label.hpp"

namespace vg::obs {

const Column* Profiles::find(std::string_view name) const {
    for (const auto& c : columns)
        if (c.name == name) return &c;
    return nullptr;
}

const Column& Profiles::at(std::string_view name) const {
    if (const Column* c = find(name)) return *c;
    throw std::out_of_range("profile column '" + std::string(name) + "' not present");
}

const Scalar& RegionValues::at(std::string_view key) const {
    for (const auto& v : values)
        if (v.name == key) return v;
    throw std::out_of_range("region value '" + std::string(key) + "' not present in " + name);
}

std::string species_label(const std::vector<SpeciesInfo>& species, std::size_t s) {
    return vg::species_label(species[s].name, s);
}

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// "T" + "_" + label, built by appends (GCC 12 at -O3 warns falsely on operator+ chains here).
std::string suffixed(std::string_view base, const std::string& label) {
    std::string out;
    out.reserve(base.size() + 1 + label.size());
    out.append(base);
    out.push_back('_');
    out.append(label);
    return out;
}

// The per-slice and per-region arrays of ProfileSums, by length: ns * bins, bins, regions * ns.
using SumArray = std::vector<double> ProfileSums::*;
constexpr SumArray kSpeciesSliceArrays[] = {&ProfileSums::n,     &ProfileSums::mvx2, &ProfileSums::mvy2,
                                            &ProfileSums::mvxvy, &ProfileSums::iw2,  &ProfileSums::vy};
constexpr SumArray kSliceArrays[] = {&ProfileSums::coll_xx, &ProfileSums::coll_yy, &ProfileSums::coll_xy};
constexpr SumArray kRegionArrays[] = {&ProfileSums::rn, &ProfileSums::rmvx2, &ProfileSums::rmvy2,
                                      &ProfileSums::riw2};

void resize_sums(ProfileSums& s, std::size_t ns, std::size_t bins, std::size_t regions) {
    s = ProfileSums{};
    for (SumArray v : kSpeciesSliceArrays) (s.*v).assign(ns * bins, 0.0);
    for (SumArray v : kSliceArrays) (s.*v).assign(bins, 0.0);
    for (SumArray v : kRegionArrays) (s.*v).assign(regions * ns, 0.0);
}

void add_sums(ProfileSums& a, const ProfileSums& b) {
    a.samples += b.samples;
    a.duration += b.duration;
    auto add = [&](SumArray v) {
        std::vector<double>& x = a.*v;
        const std::vector<double>& y = b.*v;
        for (std::size_t k = 0; k < x.size(); ++k) x[k] += y[k];
    };
    for (SumArray v : kSpeciesSliceArrays) add(v);
    for (SumArray v : kSliceArrays) add(v);
    for (SumArray v : kRegionArrays) add(v);
    a.wall_impulse[0] += b.wall_impulse[0];
    a.wall_impulse[1] += b.wall_impulse[1];
}

double ratio(double a, double b) {
    return b > 0.0 ? a / b : kNaN;
}

// Temperatures of one group of particles from its sums.
struct Temps {
    double n = 0, tx = kNaN, ty = kNaN, t = kNaN, tr = kNaN, a = kNaN;
};
Temps temps(double n, double mvx2, double mvy2, double iw2) {
    Temps r;
    r.n = n;
    r.tx = ratio(mvx2, n);
    r.ty = ratio(mvy2, n);
    r.t = 0.5 * (r.tx + r.ty);
    r.tr = ratio(iw2, n);
    r.a = (r.ty - r.tx) / (2.0 * r.t);
    return r;
}

// Where each profile column is in the list, by index: adding a column may reallocate the list,
// which an index survives and a reference or pointer into it would not.
constexpr std::size_t kAbsent = std::numeric_limits<std::size_t>::max();
struct ColumnIndex {
    std::size_t rho, eta, eta_rel, T, Tx, Ty, Tr, A, uy;
    std::size_t p_ideal, pyy_ideal, p_eos, pyy_eos, p_v2, pyy_v2;
    std::size_t p_11 = kAbsent, pyy_11 = kAbsent;  // binary mixtures only
    std::size_t pyy_meas, pyy_kin, pyy_coll, pxx_meas, pxy_meas;
    struct Species {
        std::size_t rho, eta, T, Tx, Ty, Tr, A;
    };
    std::vector<Species> species;
    std::size_t g = kAbsent, gx = kAbsent, gy = kAbsent, gr = kAbsent;  // binary mixtures only
};

// Appends every column (all NaN) in the order of the CSV header and says where each one went.
ColumnIndex add_columns(const ProfileConfig& cfg, std::size_t nb, std::vector<Column>& cols) {
    auto col = [&](const std::string& name) {
        cols.push_back(Column{name, std::vector<double>(nb, kNaN), {}});
        return cols.size() - 1;
    };
    const std::size_t ns = cfg.species.size();
    ColumnIndex c;
    c.rho = col("rho");
    c.eta = col("eta");
    c.eta_rel = col("eta_over_eta0");
    c.T = col("T");
    c.Tx = col("Tx");
    c.Ty = col("Ty");
    c.Tr = col("Tr");
    c.A = col("A");
    c.uy = col("u_y");
    c.p_ideal = col("P_ideal");
    c.pyy_ideal = col("P_yy_ideal");
    c.p_eos = col("P_eos");
    c.pyy_eos = col("P_yy_eos");
    c.p_v2 = col("P_virial2");
    c.pyy_v2 = col("P_yy_virial2");
    if (ns == 2) {
        c.p_11 = col("P_eq11");
        c.pyy_11 = col("P_yy_eq11");
    }
    c.pyy_meas = col("P_yy_measured");
    c.pyy_kin = col("P_yy_kinetic");
    c.pyy_coll = col("P_yy_collisional");
    c.pxx_meas = col("P_xx_measured");
    c.pxy_meas = col("P_xy_measured");
    for (std::size_t sp = 0; sp < ns; ++sp) {
        const std::string l = species_label(cfg.species, sp);
        ColumnIndex::Species p{};
        p.rho = col(suffixed("rho", l));
        p.eta = col(suffixed("eta", l));
        p.T = col(suffixed("T", l));
        p.Tx = col(suffixed("Tx", l));
        p.Ty = col(suffixed("Ty", l));
        p.Tr = col(suffixed("Tr", l));
        p.A = col(suffixed("A", l));
        c.species.push_back(p);
    }
    if (ns == 2) {
        c.g = col("gamma");
        c.gx = col("gamma_x");
        c.gy = col("gamma_y");
        c.gr = col("gamma_r");
    }
    return c;
}

// Global packing fraction from the mean number of particles.
double mean_packing_fraction(const ProfileConfig& cfg, const ProfileSums& s) {
    const std::size_t nb = static_cast<std::size_t>(cfg.bins);
    const double samples = static_cast<double>(s.samples);
    double eta0 = 0.0;
    for (std::size_t sp = 0; sp < cfg.species.size(); ++sp) {
        double nsum = 0.0;
        for (std::size_t b = 0; b < nb; ++b) nsum += s.n[sp * nb + b];
        const double sigma = cfg.species[sp].diameter;
        eta0 += ratio(nsum, samples) * std::numbers::pi / 4.0 * sigma * sigma / (cfg.lx * cfg.ly);
    }
    return eta0;
}

// One slice's sums over all species, and each species' state for the equations of state.
struct Slice {
    double n = 0, mvx2 = 0, mvy2 = 0, iw2 = 0, vy = 0, mvxvy = 0;
    double eta = 0.0;
    std::vector<SpeciesState> st, st_y;  // with T, and with T_y (for P_yy)
    std::vector<Temps> tt;
};

// Sums slice b over the species, writing each species' own columns on the way.
Slice species_columns(const ProfileConfig& cfg, const ProfileSums& s, std::size_t b, double area,
                      const ColumnIndex& c, std::vector<Column>& cols) {
    const std::size_t ns = cfg.species.size();
    const std::size_t nb = static_cast<std::size_t>(cfg.bins);
    const double samples = static_cast<double>(s.samples);
    Slice sl;
    sl.st.resize(ns);
    sl.st_y.resize(ns);
    sl.tt.resize(ns);
    for (std::size_t sp = 0; sp < ns; ++sp) {
        const std::size_t k = sp * nb + b;
        sl.n += s.n[k];
        sl.mvx2 += s.mvx2[k];
        sl.mvy2 += s.mvy2[k];
        sl.iw2 += s.iw2[k];
        sl.vy += s.vy[k];
        sl.mvxvy += s.mvxvy[k];
        const Temps t = sl.tt[sp] = temps(s.n[k], s.mvx2[k], s.mvy2[k], s.iw2[k]);
        const double r = ratio(s.n[k], samples * area);
        const double sigma = cfg.species[sp].diameter;
        const double e = std::numbers::pi / 4.0 * r * sigma * sigma;
        sl.eta += e;
        const ColumnIndex::Species& p = c.species[sp];
        cols[p.rho].value[b] = r;
        cols[p.eta].value[b] = e;
        cols[p.T].value[b] = t.t;
        cols[p.Tx].value[b] = t.tx;
        cols[p.Ty].value[b] = t.ty;
        cols[p.Tr].value[b] = t.tr;
        cols[p.A].value[b] = t.a;
        // An empty slice contributes rho = 0 (and no temperature) to the EOS.
        const double t_use = s.n[k] > 0.0 ? t.t : 0.0;
        const double ty_use = s.n[k] > 0.0 ? t.ty : 0.0;
        sl.st[sp] = SpeciesState{r, t_use, cfg.species[sp].mass, sigma};
        sl.st_y[sp] = SpeciesState{r, ty_use, cfg.species[sp].mass, sigma};
    }
    return sl;
}

// The mixture's columns of slice b: density, temperatures, flow, and the pressures of the paper's
// equations of state (eq. 4 with two contact values, eq. 11 for binary mixtures).
void mixture_columns(const ProfileConfig& cfg, const Slice& sl, std::size_t b, double rho_area, double eta0,
                     const ColumnIndex& c, std::vector<Column>& cols) {
    auto at = [&](std::size_t column) -> double& { return cols[column].value[b]; };
    const Temps all = temps(sl.n, sl.mvx2, sl.mvy2, sl.iw2);
    at(c.rho) = ratio(sl.n, rho_area);
    at(c.eta) = sl.eta;
    at(c.eta_rel) = sl.eta / eta0;
    at(c.T) = all.t;
    at(c.Tx) = all.tx;
    at(c.Ty) = all.ty;
    at(c.Tr) = all.tr;
    at(c.A) = all.a;
    at(c.uy) = ratio(sl.vy, sl.n);
    at(c.p_ideal) = pressure_ideal(sl.st);
    at(c.pyy_ideal) = pressure_ideal(sl.st_y);
    at(c.p_eos) = pressure_eq4(sl.st, cfg.alpha, ContactValue::JenkinsMancini);
    at(c.pyy_eos) = pressure_eq4(sl.st_y, cfg.alpha, ContactValue::JenkinsMancini);
    at(c.p_v2) = pressure_eq4(sl.st, cfg.alpha, ContactValue::One);
    at(c.pyy_v2) = pressure_eq4(sl.st_y, cfg.alpha, ContactValue::One);
    if (c.p_11 != kAbsent) {
        at(c.p_11) = pressure_eq11(sl.st[0], sl.st[1], cfg.alpha[0], cfg.alpha[1], cfg.alpha[3]);
        at(c.pyy_11) = pressure_eq11(sl.st_y[0], sl.st_y[1], cfg.alpha[0], cfg.alpha[1], cfg.alpha[3]);
    }
    if (c.g != kAbsent) {
        at(c.g) = sl.tt[1].t / sl.tt[0].t;
        at(c.gx) = sl.tt[1].tx / sl.tt[0].tx;
        at(c.gy) = sl.tt[1].ty / sl.tt[0].ty;
        at(c.gr) = sl.tt[1].tr / sl.tt[0].tr;
    }
}

// The measured stress of slice b: kinetic (momentum flux) plus collisional (impulse per area and time).
void measured_stress_columns(const ProfileSums& s, const Slice& sl, std::size_t b, double rho_area,
                             double area_tau, const ColumnIndex& c, std::vector<Column>& cols) {
    auto at = [&](std::size_t column) -> double& { return cols[column].value[b]; };
    const double kin = ratio(sl.mvy2, rho_area);
    const double coll = ratio(s.coll_yy[b], area_tau);
    at(c.pyy_kin) = kin;
    at(c.pyy_coll) = coll;
    at(c.pyy_meas) = kin + coll;
    at(c.pxx_meas) = ratio(sl.mvx2, rho_area) + ratio(s.coll_xx[b], area_tau);
    at(c.pxy_meas) = ratio(sl.mvxvy, rho_area) + ratio(s.coll_xy[b], area_tau);
}

// All profile columns from one set of sums (values only).
std::vector<Column> compute_columns(const ProfileConfig& cfg, const ProfileSums& s) {
    const std::size_t nb = static_cast<std::size_t>(cfg.bins);
    const double area = cfg.lx * (cfg.ly / static_cast<double>(cfg.bins));  // of one slice
    const double rho_area = static_cast<double>(s.samples) * area;
    const double area_tau = area * s.duration;
    std::vector<Column> cols;
    const ColumnIndex c = add_columns(cfg, nb, cols);
    const double eta0 = mean_packing_fraction(cfg, s);
    for (std::size_t b = 0; b < nb; ++b) {
        const Slice sl = species_columns(cfg, s, b, area, c, cols);
        mixture_columns(cfg, sl, b, rho_area, eta0, c, cols);
        measured_stress_columns(s, sl, b, rho_area, area_tau, c, cols);
    }
    return cols;
}

std::vector<Scalar> compute_region(const ProfileConfig& cfg, const ProfileSums& s, std::size_t r) {
    const std::size_t ns = cfg.species.size();
    const RegionDef& def = cfg.regions[r];
    const double area = cfg.lx * cfg.ly * (def.hi - def.lo);
    std::vector<Scalar> out;
    auto put = [&](const std::string& name, double v) { out.push_back(Scalar{name, v, kNaN}); };
    double n = 0, x = 0, y = 0, w = 0;
    std::vector<Temps> tt(ns);
    for (std::size_t sp = 0; sp < ns; ++sp) {
        const std::size_t k = r * ns + sp;
        n += s.rn[k];
        x += s.rmvx2[k];
        y += s.rmvy2[k];
        w += s.riw2[k];
        tt[sp] = temps(s.rn[k], s.rmvx2[k], s.rmvy2[k], s.riw2[k]);
    }
    const Temps all = temps(n, x, y, w);
    const double samples = static_cast<double>(s.samples);
    put("rho", ratio(n, samples * area));
    put("T", all.t);
    put("Tx", all.tx);
    put("Ty", all.ty);
    put("Tr", all.tr);
    put("A", all.a);
    for (std::size_t sp = 0; sp < ns; ++sp) {
        const std::string l = species_label(cfg.species, sp);
        put(suffixed("rho", l), ratio(tt[sp].n, samples * area));
        put(suffixed("T", l), tt[sp].t);
        put(suffixed("Tx", l), tt[sp].tx);
        put(suffixed("Ty", l), tt[sp].ty);
        put(suffixed("Tr", l), tt[sp].tr);
        put(suffixed("A", l), tt[sp].a);
    }
    if (ns == 2) {
        put("gamma", tt[1].t / tt[0].t);
        put("gamma_x", tt[1].tx / tt[0].tx);
        put("gamma_y", tt[1].ty / tt[0].ty);
        put("gamma_r", tt[1].tr / tt[0].tr);
    }
    return out;
}

}  // namespace

ProfileAccumulator::ProfileAccumulator(const ProfileConfig& config) : config_(config) {
    if (config_.bins < 1 || !(config_.lx > 0.0) || !(config_.ly > 0.0) || config_.species.empty()) {
        throw std::invalid_argument(
            "ProfileAccumulator: need bins >= 1, lx, ly > 0 and at least one species");
    }
    ns_ = config_.species.size();
    if (config_.alpha.size() != ns_ * ns_) {
        throw std::invalid_argument("ProfileAccumulator: alpha must be an ns x ns matrix");
    }
    start(0.0);
}

namespace {

void save_sums(ByteWriter& out, const ProfileSums& s) {
    out.put<std::uint64_t>(s.samples);
    out.put(s.duration);
    for (SumArray v : kSpeciesSliceArrays) out.put_values(s.*v);
    for (SumArray v : kSliceArrays) out.put_values(s.*v);
    for (SumArray v : kRegionArrays) out.put_values(s.*v);
    out.put(s.wall_impulse[0]);
    out.put(s.wall_impulse[1]);
}

// Into `s`, already sized for the accumulator's layout (resize_sums).
void load_sums(ByteReader& in, ProfileSums& s) {
    s.samples = in.get<std::uint64_t>("profile samples");
    s.duration = in.get<double>("profile duration");
    for (SumArray v : kSpeciesSliceArrays) in.get_values(s.*v, "profile sums", (s.*v).size());
    for (SumArray v : kSliceArrays) in.get_values(s.*v, "profile stress sums", (s.*v).size());
    for (SumArray v : kRegionArrays) in.get_values(s.*v, "profile region sums", (s.*v).size());
    s.wall_impulse[0] = in.get<double>("profile wall impulse");
    s.wall_impulse[1] = in.get<double>("profile wall impulse");
}

}  // namespace

void ProfileAccumulator::save(ByteWriter& out) const {
    out.tag("PROF");
    out.put(t_start_);
    out.put(t_block_);
    out.put<std::uint64_t>(closed_.size());
    for (const ProfileSums& s : closed_) save_sums(out, s);
    save_sums(out, open_);
}

void ProfileAccumulator::load(ByteReader& in) {
    in.expect_tag("PROF");
    const double t_start = in.get<double>("profile start"), t_block = in.get<double>("profile block");
    start(t_start);
    t_block_ = t_block;
    const std::uint64_t blocks = in.count(64, "profile blocks");
    closed_.assign(blocks, open_);
    for (ProfileSums& s : closed_) load_sums(in, s);
    load_sums(in, open_);
}

void ProfileAccumulator::start(double t) {
    t_start_ = t_block_ = t;
    closed_.clear();
    resize_sums(open_, ns_, static_cast<std::size_t>(config_.bins), config_.regions.size());
}

int ProfileAccumulator::bin_of(double y) const {
    const int b = static_cast<int>(std::floor(y / config_.ly * config_.bins));
    return std::clamp(b, 0, config_.bins - 1);
}

void ProfileAccumulator::sample(const Snapshot& snap) {
    const std::size_t nb = static_cast<std::size_t>(config_.bins);
    ++open_.samples;
    for (std::size_t p = 0; p < snap.size(); ++p) {
        const std::size_t sp = snap.species_of[p];
        const double m = config_.species[sp].mass;
        const double inertia = config_.species[sp].inertia;
        const Vec2 v = snap.velocity[p];
        const double w = snap.omega.empty() ? 0.0 : snap.omega[p];
        const double y = snap.position[p].y;
        const double mvx2 = m * v.x * v.x, mvy2 = m * v.y * v.y, iw2 = inertia * w * w;
        const std::size_t k = sp * nb + static_cast<std::size_t>(bin_of(y));
        open_.n[k] += 1.0;
        open_.mvx2[k] += mvx2;
        open_.mvy2[k] += mvy2;
        open_.mvxvy[k] += m * v.x * v.y;
        open_.iw2[k] += iw2;
        open_.vy[k] += v.y;
        for (std::size_t r = 0; r < config_.regions.size(); ++r) {
            const auto& reg = config_.regions[r];
            if (y >= reg.lo * config_.ly && y < reg.hi * config_.ly) {
                const std::size_t q = r * ns_ + sp;
                open_.rn[q] += 1.0;
                open_.rmvx2[q] += mvx2;
                open_.rmvy2[q] += mvy2;
                open_.riw2[q] += iw2;
            }
        }
    }
}

// Spreads one momentum transfer over the slices crossed by the segment from height y_a to y_b
// (any order; may leave [0, ly) when y is periodic, in which case it is wrapped).
void ProfileAccumulator::deposit_segment(double y_a, double y_b, double dpx, double dpy, double dx,
                                         double dy) {
    const double cxx = dpx * dx, cyy = dpy * dy, cxy = dpx * dy;
    const double lo = std::min(y_a, y_b), hi = std::max(y_a, y_b);
    const double len = hi - lo;
    const double h = config_.ly / config_.bins;
    auto put = [&](int b, double f) {
        open_.coll_xx[static_cast<std::size_t>(b)] += cxx * f;
        open_.coll_yy[static_cast<std::size_t>(b)] += cyy * f;
        open_.coll_xy[static_cast<std::size_t>(b)] += cxy * f;
    };
    if (len <= 1e-12 * config_.ly) {  // a horizontal segment lies in one slice
        const double y = config_.periodic_y ? lo - std::floor(lo / config_.ly) * config_.ly : lo;
        if (config_.periodic_y || (y >= 0.0 && y < config_.ly)) put(bin_of(y), 1.0);
        return;
    }
    // Walk the slices in unwrapped coordinates, wrapping the slice index (periodic y) or leaving out
    // what lies beyond the profile (walls).
    const auto first = static_cast<long>(std::floor(lo / h));
    const auto last = static_cast<long>(std::floor(hi / h));
    for (long k = first; k <= last; ++k) {
        const double a = std::max(lo, static_cast<double>(k) * h);
        const double b = std::min(hi, static_cast<double>(k + 1) * h);
        if (b <= a) continue;
        long idx = k % config_.bins;
        if (idx < 0) idx += config_.bins;
        if (!config_.periodic_y && idx != k) continue;
        put(static_cast<int>(idx), (b - a) / len);
    }
}

void ProfileAccumulator::on_collision(const CollisionRecord& c) {
    const Vec2 rij = c.r_i - c.r_j;
    deposit_segment(c.r_i.y, c.r_j.y, c.impulse.x, c.impulse.y, rij.x, rij.y);
}

void ProfileAccumulator::on_wall(const WallRecord& w) {
    const int side = w.side == WallSide::Bottom ? 0 : 1;
    // The wall acts at the contact point below (above) the centre: the segment from the wall's
    // surface at that moment (0 or ly for fixed walls; where a sinusoidal wall is) to the centre.
    deposit_segment(w.wall_y, w.r.y, w.impulse_x, w.impulse_y, 0.0, w.r.y - w.wall_y);
    open_.wall_impulse[side] += w.impulse_y;
}

void ProfileAccumulator::end_block(double t) {
    // A block of no samples and no time is no block: closing it would count it among the error
    // bars' blocks (a run of one sample reported "2 blocks" and NaN errors from an empty one).
    if (open_.samples == 0 && t == t_block_) return;
    open_.duration = t - t_block_;
    closed_.push_back(open_);
    t_block_ = t;
    resize_sums(open_, ns_, static_cast<std::size_t>(config_.bins), config_.regions.size());
}

ProfileSums ProfileAccumulator::total(double t) const {
    ProfileSums sum;
    resize_sums(sum, ns_, static_cast<std::size_t>(config_.bins), config_.regions.size());
    for (const auto& b : closed_) add_sums(sum, b);
    ProfileSums open = open_;
    open.duration = t - t_block_;
    add_sums(sum, open);
    return sum;
}

Profiles ProfileAccumulator::profiles(double t) const {
    Profiles out;
    const std::size_t nb = static_cast<std::size_t>(config_.bins);
    out.dy = config_.ly / config_.bins;
    out.lx = config_.lx;
    out.ly = config_.ly;
    for (std::size_t b = 0; b < nb; ++b) out.y.push_back((static_cast<double>(b) + 0.5) * out.dy);
    for (std::size_t s = 0; s < ns_; ++s) out.species_names.push_back(species_label(config_.species, s));
    const ProfileSums sum = total(t);
    out.samples = sum.samples;
    out.duration = sum.duration;
    out.blocks = static_cast<int>(closed_.size());
    out.columns = compute_columns(config_, sum);

    std::vector<std::vector<Column>> per_block;
    for (const auto& b : closed_) per_block.push_back(compute_columns(config_, b));
    for (std::size_t c = 0; c < out.columns.size(); ++c) {
        auto& col = out.columns[c];
        col.error.assign(nb, kNaN);
        for (std::size_t b = 0; b < nb; ++b) {
            std::vector<double> v;
            for (const auto& pb : per_block) v.push_back(pb[c].value[b]);
            col.error[b] = standard_error(v);
        }
    }
    return out;
}

std::vector<RegionValues> ProfileAccumulator::regions(double t) const {
    std::vector<RegionValues> out;
    const ProfileSums sum = total(t);
    for (std::size_t r = 0; r < config_.regions.size(); ++r) {
        RegionValues rv{config_.regions[r].name, config_.regions[r].lo, config_.regions[r].hi,
                        compute_region(config_, sum, r)};
        std::vector<std::vector<Scalar>> per_block;
        for (const auto& b : closed_) per_block.push_back(compute_region(config_, b, r));
        for (std::size_t k = 0; k < rv.values.size(); ++k) {
            std::vector<double> v;
            for (const auto& pb : per_block) v.push_back(pb[k].value);
            rv.values[k].error = standard_error(v);
        }
        out.push_back(std::move(rv));
    }
    return out;
}

Scalar ProfileAccumulator::wall_pressure(int side, double t) const {
    const double sign = side == 0 ? 1.0 : -1.0;
    const ProfileSums sum = total(t);
    Scalar out{side == 0 ? "P_wall_bottom" : "P_wall_top",
               sign * sum.wall_impulse[side] / (config_.lx * sum.duration), kNaN};
    std::vector<double> v;
    for (const auto& b : closed_) v.push_back(sign * b.wall_impulse[side] / (config_.lx * b.duration));
    out.error = standard_error(v);
    return out;
}

}  // namespace vg::obs
