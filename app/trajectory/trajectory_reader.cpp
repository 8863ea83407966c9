#include "app/trajectory/trajectory_reader.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "app/run_file/parts.hpp"
#include "app/run_file/run_file.hpp"
#include "app/trajectory/frame_checksum.hpp"
#include "app/trajectory/h5md_layout.hpp"

namespace vg::app {

namespace fs = std::filesystem;
using h5::Handle;
using h5::TrajectoryError;

bool is_trajectory_path(const std::string& path) {
    auto ends = [&](const std::string& tail) {
        return path.size() >= tail.size() && path.compare(path.size() - tail.size(), tail.size(), tail) == 0;
    };
    return ends(".h5") || ends(std::string(".h5") + h5md::kPartialSuffix);
}

namespace {

constexpr std::uint64_t kMaxDisks = std::uint64_t{1} << 31;  // the engine's limit
constexpr hsize_t kBlock = 4096;                             // rows of a 1-D series read at once

// A float dataset of single or double precision: its bytes per value.
std::size_t require_float_size(hid_t d, const std::string& name) {
    const std::size_t bytes = h5::float_size(d);
    if (bytes != 4 && bytes != 8)
        throw TrajectoryError(name + " is neither a single nor a double precision float dataset");
    return bytes;
}

// The dataset's type class must be `cls` (H5T_FLOAT or H5T_INTEGER) and its shape [*, row...].
void require_shape(hid_t d, const std::string& name, H5T_class_t cls, const std::vector<hsize_t>& row) {
    Handle type(h5::check(H5Dget_type(d), "type of " + name), H5Tclose);
    if (H5Tget_class(type.get()) != cls)
        throw TrajectoryError(name + " is not " + (cls == H5T_FLOAT ? "a float" : "an integer") + " dataset");
    const std::vector<hsize_t> dims = h5::extent(d);
    bool ok = dims.size() == row.size() + 1;
    for (std::size_t i = 0; ok && i < row.size(); ++i) ok = dims[i + 1] == row[i];
    if (!ok) {
        std::ostringstream m;
        m << name << " has shape [";
        for (std::size_t i = 0; i < dims.size(); ++i) m << (i ? "][" : "") << dims[i];
        m << "], expected [frames";
        for (hsize_t r : row) m << "][" << r;
        m << "]";
        throw TrajectoryError(m.str());
    }
}

// Reads the readable prefix of a 1-D (or [F][w]) series of `rows` rows into `out` (w values a row);
// returns how many rows were read.
template <class T>
hsize_t read_prefix(hid_t d, hsize_t rows, hsize_t width, hid_t mem_type, std::vector<T>& out) {
    out.assign(rows * width, T{});
    hsize_t done = 0;
    while (done < rows) {
        const hsize_t n = std::min(kBlock, rows - done);
        if (!h5::read_rows(d, done, n, mem_type, out.data() + done * width)) {
            // Row by row within the failing block: the rows before the damage are good.
            for (hsize_t r = done; r < done + n; ++r) {
                if (!h5::read_rows(d, r, 1, mem_type, out.data() + r * width)) {
                    out.resize(r * width);
                    return r;
                }
            }
        }
        done += n;
    }
    return rows;
}

std::string frames_text(std::uint64_t n) {
    return std::to_string(n) + (n == 1 ? " frame" : " frames");
}

}  // namespace

TrajectoryReader::TrajectoryReader(const fs::path& path) : path_(path) {
    h5::quiet_hdf5_errors();
    const std::string name = path.string();
    std::error_code ec;
    if (!fs::is_regular_file(path, ec)) throw TrajectoryError(name + ": no such trajectory file");
    const std::uintmax_t file_size = fs::file_size(path, ec);
    if (H5Fis_hdf5(name.c_str()) <= 0)
        throw TrajectoryError(name + " is not an HDF5 file (or is cut before its first bytes of metadata)");

    // A file closed cleanly opens as usual; one a killed run left (still marked as being written in
    // SWMR mode) opens for SWMR reading, which also accepts it cut short. One metadata read attempt:
    // SWMR readers otherwise retry a bad checksum 100 times, waiting for a writer that is gone.
    file_ = Handle(H5Fopen(name.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
    bool swmr = false;
    if (!file_.valid()) {
        Handle fapl(h5::check(H5Pcreate(H5P_FILE_ACCESS), "file properties"), H5Pclose);
        H5Pset_metadata_read_attempts(fapl.get(), 1);
        file_ = Handle(H5Fopen(name.c_str(), H5F_ACC_RDONLY | H5F_ACC_SWMR_READ, fapl.get()), H5Fclose);
        swmr = true;
    }
    if (!file_.valid()) {
        throw TrajectoryError(name +
                              ": HDF5 cannot open it: damaged, or a file closed cleanly and then cut short "
                              "(only a file left by a killed run can be read when cut)");
    }
    const hid_t f = file_.get();
    try {
        // --- H5MD metadata.
        Handle h5md = h5::open_group(f, "h5md");
        const auto version = h5::read_integer_attribute(h5md.get(), "version");
        if (version.size() != 2 || version[0] != 1)
            throw TrajectoryError("not an H5MD 1.x file (h5md +version)");
        creator_ = h5::read_string_attribute(h5::open_group(f, "h5md/creator").get(), "name");
        Handle p = h5::open_group(f, h5md::kParameters);
        const auto format = h5::read_integer_attribute(p.get(), "format");
        if (format.size() != 1 || format[0] < h5md::kOldestFormat || format[0] > h5md::kFormat)
            throw TrajectoryError("not a vibrogas trajectory of format " +
                                  std::to_string(h5md::kOldestFormat) + " to " +
                                  std::to_string(h5md::kFormat) + " (" + h5md::kParameters + " +format" +
                                  (format.size() == 1 ? " is " + std::to_string(format[0]) : "") +
                                  ": written by a newer vibrogas?)");
        format_ = static_cast<int>(format[0]);

        // --- Box, walls, species.
        Handle box = h5::open_group(f, h5md::kBox);
        const auto dimension = h5::read_integer_attribute(box.get(), "dimension");
        const auto boundary = h5::read_strings_attribute(box.get(), "boundary");
        if (dimension.size() != 1 || dimension[0] != 2 || boundary.size() != 2 || boundary[0] != "periodic" ||
            (boundary[1] != "periodic" && boundary[1] != "none"))
            throw TrajectoryError("the box is not 2-D, periodic in x (box +dimension, +boundary)");
        {
            Handle edges = h5::open_dataset(box.get(), "edges");
            require_shape(edges.get(), "box/edges", H5T_FLOAT, {});
            if (h5::extent(edges.get())[0] != 2) throw TrajectoryError("box/edges is not [2]");
            double e[2] = {0.0, 0.0};
            if (H5Dread(edges.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, e) < 0)
                throw TrajectoryError("cannot read box/edges");
            if (!(e[0] > 0 && e[1] > 0 && std::isfinite(e[0]) && std::isfinite(e[1])))
                throw TrajectoryError("box/edges are not positive lengths");
            layout_.lx = e[0];
            layout_.ly = e[1];
        }
        const auto kinds = h5::read_strings_attribute(p.get(), "wall_kinds");
        if (kinds.size() != 2) throw TrajectoryError("wall_kinds is not [bottom, top]");
        WallKind* ends[2] = {&layout_.bottom, &layout_.top};
        for (int i = 0; i < 2; ++i) {
            bool found = false;
            for (WallKind k : {WallKind::Periodic, WallKind::Elastic, WallKind::Sawtooth, WallKind::Thermal,
                               WallKind::Sinusoidal}) {
                if (kinds[i] == reading::to_string(k)) {
                    *ends[i] = k;
                    found = true;
                }
            }
            if (!found) throw TrajectoryError("unknown wall kind '" + kinds[i] + "'");
        }
        if ((layout_.bottom == WallKind::Periodic) != (boundary[1] == "periodic") ||
            (layout_.top == WallKind::Periodic) != (layout_.bottom == WallKind::Periodic))
            throw TrajectoryError("the walls and the box boundary disagree");
        const auto reach = h5::read_double_attribute(p.get(), "wall_reach");
        if (reach.size() != 2 || !(reach[0] >= 0 && reach[1] >= 0 && reach[0] < 1e300 && reach[1] < 1e300))
            throw TrajectoryError("wall_reach is not two lengths >= 0");
        layout_.wall_reach[0] = reach[0];
        layout_.wall_reach[1] = reach[1];
        const auto names = h5::read_strings_attribute(p.get(), "species_name");
        const auto mass = h5::read_double_attribute(p.get(), "species_mass");
        const auto diameter = h5::read_double_attribute(p.get(), "species_diameter");
        const auto inertia = h5::read_double_attribute(p.get(), "species_inertia");
        if (names.empty() || names.size() > 1024 || mass.size() != names.size() ||
            diameter.size() != names.size() || inertia.size() != names.size())
            throw TrajectoryError("the species table is empty or its columns differ in length");
        for (std::size_t s = 0; s < names.size(); ++s) {
            if (!(mass[s] > 0 && diameter[s] > 0 && inertia[s] >= 0) ||
                !std::isfinite(mass[s] + diameter[s] + inertia[s]))
                throw TrajectoryError("species '" + names[s] +
                                      "' has an impossible mass, diameter or inertia");
            layout_.species.push_back({names[s], mass[s], diameter[s], inertia[s]});
        }
        const auto every = h5::read_double_attribute(p.get(), "trajectory_every");
        if (every.size() != 1 || !(every[0] > 0) || !std::isfinite(every[0]))
            throw TrajectoryError("trajectory_every is not a positive time");
        every_ = every[0];
        alpha_ = h5::read_double_attribute(p.get(), "alpha");
        run_file_json_ = h5::read_text_dataset(p.get(), "run_file");

        // --- Datasets and their shapes.
        Handle species = h5::open_dataset(f, h5md::kSpecies);
        {
            Handle type(h5::check(H5Dget_type(species.get()), "species type"), H5Tclose);
            const auto dims = h5::extent(species.get());
            if (H5Tget_class(type.get()) != H5T_INTEGER || dims.size() != 1)
                throw TrajectoryError(std::string(h5md::kSpecies) + " is not an integer [N] dataset");
            if (dims[0] < 1 || dims[0] > kMaxDisks) throw TrajectoryError("impossible number of disks");
            n_ = static_cast<std::size_t>(dims[0]);
        }
        // Every frame of N disks takes at least 16 N bytes uncompressed (single precision, no spin), and
        // vibrogas never compresses: a file smaller than one frame's positions (8 N bytes) cannot hold
        // one (nor make the reader allocate for it).
        if (static_cast<std::uintmax_t>(n_) * 8 > file_size)
            throw TrajectoryError(name + " holds no complete frame of " + std::to_string(n_) + " disks");
        {
            std::vector<std::int32_t> s(n_);
            if (H5Dread(species.get(), H5T_NATIVE_INT32, H5S_ALL, H5S_ALL, H5P_DEFAULT, s.data()) < 0)
                throw TrajectoryError("cannot read " + std::string(h5md::kSpecies));
            species_of_.resize(n_);
            for (std::size_t i = 0; i < n_; ++i) {
                if (s[i] < 0 || static_cast<std::size_t>(s[i]) >= layout_.species.size())
                    throw TrajectoryError("disk " + std::to_string(i) + " has no species " +
                                          std::to_string(s[i]));
                species_of_[i] = static_cast<std::uint32_t>(s[i]);
            }
        }
        const hsize_t n = n_;
        position_ = h5::open_dataset(f, std::string(h5md::kPosition) + "/value");
        velocity_ = h5::open_dataset(f, std::string(h5md::kVelocity) + "/value");
        // Spins are stored unless every disk is smooth and never spins (h5md_layout.hpp).
        if (h5::exists(f, std::string(h5md::kSpin) + "/value"))
            spin_ = h5::open_dataset(f, std::string(h5md::kSpin) + "/value");
        Handle time = h5::open_dataset(f, std::string(h5md::kPosition) + "/time");
        Handle step = h5::open_dataset(f, std::string(h5md::kPosition) + "/step");
        Handle walls = h5::open_dataset(f, std::string(h5md::kWalls) + "/value");
        Handle collisions = h5::open_dataset(f, std::string(h5md::kCollisions) + "/value");
        Handle checksum = h5::open_dataset(p.get(), "frame_checksum");
        require_shape(checksum.get(), "frame_checksum", H5T_INTEGER, {});
        require_shape(position_.get(), "position/value", H5T_FLOAT, {n, 2});
        require_shape(velocity_.get(), "velocity/value", H5T_FLOAT, {n, 2});
        if (spin_.valid()) {
            require_shape(spin_.get(), "spin/value", H5T_FLOAT, {n});
            spin_bytes_ = require_float_size(spin_.get(), "spin/value");
        }
        position_bytes_ = require_float_size(position_.get(), "position/value");
        velocity_bytes_ = require_float_size(velocity_.get(), "velocity/value");
        require_shape(time.get(), "position/time", H5T_FLOAT, {});
        require_shape(step.get(), "position/step", H5T_INTEGER, {});
        require_shape(walls.get(), "walls/value", H5T_FLOAT, {2});
        require_shape(collisions.get(), "collisions/value", H5T_INTEGER, {});

        // --- The complete frames.
        recorded_ = std::numeric_limits<std::uint64_t>::max();
        for (hid_t d : {position_.get(), velocity_.get(), time.get(), step.get(), walls.get(),
                        collisions.get(), checksum.get()})
            recorded_ = std::min<std::uint64_t>(recorded_, h5::extent(d)[0]);
        if (spin_.valid()) recorded_ = std::min<std::uint64_t>(recorded_, h5::extent(spin_.get())[0]);
        // At most one frame per 8 N bytes of file (see above); more rows are a damaged extent.
        recorded_ = std::min<std::uint64_t>(recorded_, file_size / (8 * static_cast<std::uintmax_t>(n_)) + 1);
        std::uint64_t good = recorded_;
        good = std::min<std::uint64_t>(good, read_prefix(step.get(), good, 1, H5T_NATIVE_INT64, steps_));
        good = std::min<std::uint64_t>(good,
                                       read_prefix(checksum.get(), good, 1, H5T_NATIVE_UINT64, checksums_));
        good = std::min<std::uint64_t>(good, read_prefix(time.get(), good, 1, H5T_NATIVE_DOUBLE, time_));
        good = std::min<std::uint64_t>(good, read_prefix(walls.get(), good, 2, H5T_NATIVE_DOUBLE, walls_));
        good = std::min<std::uint64_t>(good,
                                       read_prefix(collisions.get(), good, 1, H5T_NATIVE_INT64, collisions_));
        // Steps count the frames and times increase: the first row that breaks this ends the file.
        for (std::uint64_t k = 0; k < good; ++k) {
            const bool time_ok = std::isfinite(time_[k]) && (k == 0 || time_[k] > time_[k - 1]);
            if (steps_[k] != static_cast<std::int64_t>(k) || !time_ok || !std::isfinite(walls_[2 * k]) ||
                !std::isfinite(walls_[2 * k + 1])) {
                good = k;
                break;
            }
        }
        // Particle data. A file closed cleanly: its last frame is checked (a frame damaged in the
        // middle of it is reported when read). A file a killed run left, or whose last frame fails:
        // every frame is checked from the start, and the complete ones are those before the first
        // that fails. (Not by bisection: HDF5 places chunk-index blocks between frames, so a cut can
        // lose frames in the middle and leave later ones readable.) That reads the file once.
        row_.resize(2 * n_);
        row32_.resize(2 * n_);
        if (good > 0 && (swmr || !particles_readable(good - 1))) {
            std::uint64_t k = 0;
            while (k < good && particles_readable(k)) ++k;
            good = k;
        }
        frames_ = good;
    } catch (const TrajectoryError& e) {
        throw TrajectoryError(name + ": " + e.what());
    }
    time_.resize(frames_);
    if (frames_ == 0) throw TrajectoryError(name + ": no complete frame");
    if (frames_ < recorded_ || swmr) {
        std::ostringstream m;
        m << name << ": ";
        if (swmr) m << "left open by its writer (a killed run?); ";
        if (frames_ < recorded_)
            m << "cut short: read " << frames_text(frames_) << " of " << recorded_
              << " recorded, to t = " << time_.back();
        else
            m << "all " << frames_text(frames_) << " are complete, to t = " << time_.back();
        warnings_.push_back(m.str());
    }
}

bool TrajectoryReader::particles_readable(std::uint64_t k) const {
    return read_particles(k, probe_);
}

bool TrajectoryReader::read_values(hid_t dataset, std::size_t bytes, std::uint64_t k, std::size_t values,
                                   double* out, FrameChecksum& sum) const {
    if (bytes == 8) {
        if (!h5::read_row(dataset, k, H5T_NATIVE_DOUBLE, out)) return false;
        sum.add(out, values * sizeof(double));
        return true;
    }
    // Single precision: the checksum covers the stored floats; each widens to a double exactly.
    if (!h5::read_row(dataset, k, H5T_NATIVE_FLOAT, row32_.data())) return false;
    sum.add(row32_.data(), values * sizeof(float));
    std::copy(row32_.begin(), row32_.begin() + static_cast<std::ptrdiff_t>(values), out);
    return true;
}

bool TrajectoryReader::read_particles(std::uint64_t k, Snapshot& out) const {
    out.position.resize(n_);
    out.velocity.resize(n_);
    out.omega.resize(n_);
    FrameChecksum sum(format_);
    if (!read_values(position_.get(), position_bytes_, k, 2 * n_, row_.data(), sum)) return false;
    for (std::size_t i = 0; i < n_; ++i) out.position[i] = {row_[2 * i], row_[2 * i + 1]};
    if (!read_values(velocity_.get(), velocity_bytes_, k, 2 * n_, row_.data(), sum)) return false;
    for (std::size_t i = 0; i < n_; ++i) out.velocity[i] = {row_[2 * i], row_[2 * i + 1]};
    if (spin_.valid()) {
        if (!read_values(spin_.get(), spin_bytes_, k, n_, out.omega.data(), sum)) return false;
    } else {
        std::fill(out.omega.begin(), out.omega.end(), 0.0);
    }
    sum.add(&walls_[2 * k], 2 * sizeof(double));
    sum.add(&collisions_[k], sizeof(std::int64_t));
    sum.add(&time_[k], sizeof(double));
    sum.add(&steps_[k], sizeof(std::int64_t));
    return sum.value() == checksums_[k];
}

void TrajectoryReader::read_frame(std::uint64_t k, Snapshot& out) const {
    if (k >= frames_) throw TrajectoryError(path_.string() + ": no frame " + std::to_string(k));
    out.time = time_[k];
    out.lx = layout_.lx;
    out.ly = layout_.ly;
    out.bottom = layout_.bottom;
    out.top = layout_.top;
    out.wall_y[0] = walls_[2 * k];
    out.wall_y[1] = walls_[2 * k + 1];
    out.wall_reach[0] = layout_.wall_reach[0];
    out.wall_reach[1] = layout_.wall_reach[1];
    out.species = layout_.species;
    out.species_of = species_of_;
    out.counters = Counters{};
    out.counters.collisions = static_cast<std::uint64_t>(std::max<std::int64_t>(collisions_[k], 0));
    if (!read_particles(k, out)) {
        throw TrajectoryError(path_.string() + ": frame " + std::to_string(k) +
                              " is damaged (HDF5 cannot read it, or it fails its checksum)");
    }
}

Snapshot TrajectoryReader::frame(std::uint64_t k) const {
    Snapshot s;
    read_frame(k, s);
    return s;
}

std::uint64_t TrajectoryReader::first_at_or_after(double t) const {
    return static_cast<std::uint64_t>(std::lower_bound(time_.begin(), time_.end(), t) - time_.begin());
}

}  // namespace vg::app
