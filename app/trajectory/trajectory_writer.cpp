#include "app/trajectory/trajectory_writer.hpp"

#include <algorithm>
#include <cstdlib>
#include <system_error>

#include "app/run_file/parts.hpp"
#include "app/run_file/run_file.hpp"
#include "app/trajectory/frame_checksum.hpp"
#include "app/trajectory/h5md_layout.hpp"
#include "app/version.hpp"

namespace vg::app {

namespace fs = std::filesystem;
using h5::check;
using h5::check_status;
using h5::Handle;

namespace {

// Rows of the 1-D series (time, step, walls, collisions) per chunk: one chunk rewritten per frame,
// a new one every 256 frames.
constexpr hsize_t kSeriesChunk = 256;

// Frames per batch (and rows per chunk of position, velocity and spin): ~4 MiB of frames
// (`disk_bytes` a disk: 16 in single precision without spins, up to 40), at most 1024. Measured at
// N = 500, a frame every 1.0 (README "Trajectories", Cost): with 1 MiB batches the H5Fflush after
// each batch was half the writer's CPU time; at 4 MiB there are a quarter as many, and a chunk
// (> 1 MB) is larger than HDF5's default 1 MiB chunk cache, so whole chunks go to the file directly
// instead of through a copy in the cache.
std::size_t default_batch_frames(std::size_t n, std::size_t disk_bytes) {
    constexpr std::size_t kBatchBytes = std::size_t{4} << 20, kMaxBatch = 1024;
    return std::clamp<std::size_t>(kBatchBytes / (disk_bytes * std::max<std::size_t>(n, 1)), 1, kMaxBatch);
}

std::size_t disk_bytes(bool single, bool spin) {
    return (single ? 4 : 8) * (spin ? 5 : 4);
}

// Copies one frame into rows of T (float or double).
template <class T>
void copy_frame(const Snapshot& s, T* position, T* velocity, T* spin) {
    for (std::size_t i = 0; i < s.size(); ++i) {
        position[2 * i] = static_cast<T>(s.position[i].x);
        position[2 * i + 1] = static_cast<T>(s.position[i].y);
        velocity[2 * i] = static_cast<T>(s.velocity[i].x);
        velocity[2 * i + 1] = static_cast<T>(s.velocity[i].y);
    }
    if (spin) {
        for (std::size_t i = 0; i < s.size(); ++i) spin[i] = static_cast<T>(s.omega[i]);
    }
}

void link_time(hid_t file, const std::string& from_element, const std::string& to_element) {
    for (const char* name : {"step", "time"}) {
        const std::string src = from_element + "/" + name, dst = to_element + "/" + name;
        check_status(H5Lcreate_hard(file, src.c_str(), file, dst.c_str(), H5P_DEFAULT, H5P_DEFAULT),
                     "linking " + dst);
    }
}

std::string author() {
    for (const char* var : {"VIBROGAS_AUTHOR", "USER", "LOGNAME"}) {
        if (const char* v = std::getenv(var); v && *v) return v;
    }
    return "unknown";
}

}  // namespace

TrajectoryWriter::TrajectoryWriter(fs::path final_path, const Snapshot& first, const TrajectoryMetadata& meta,
                                   std::size_t frames_per_write)
    : final_(std::move(final_path)),
      partial_(final_.string() + h5md::kPartialSuffix),
      n_(first.size()),
      single_(meta.precision == TrajectoryPrecision::Single) {
    batch_frames_ =
        frames_per_write > 0 ? frames_per_write : default_batch_frames(n_, disk_bytes(single_, meta.spin));
    h5::quiet_hdf5_errors();
    Handle fapl(check(H5Pcreate(H5P_FILE_ACCESS), "file properties"), H5Pclose);
    // SWMR needs the latest format (HDF5 >= 1.10 reads it).
    check_status(H5Pset_libver_bounds(fapl.get(), H5F_LIBVER_LATEST, H5F_LIBVER_LATEST), "file format");
    // EXCL: never write over a file, a killed run's .partial included (the commands refuse first).
    file_ = Handle(H5Fcreate(partial_.c_str(), H5F_ACC_EXCL, H5P_DEFAULT, fapl.get()), H5Fclose);
    if (!file_.valid()) throw h5::TrajectoryError("cannot create " + partial_.string());
    const hid_t f = file_.get();

    {
        Handle h5md = h5::create_group(f, "h5md");
        h5::write_attribute(h5md.get(), "version", std::vector<std::int32_t>{1, 1});
        Handle a = h5::create_group(h5md.get(), "author");
        h5::write_attribute(a.get(), "name", author());
        Handle c = h5::create_group(h5md.get(), "creator");
        h5::write_attribute(c.get(), "name", std::string("vibrogas"));
        h5::write_attribute(c.get(), "version", std::string(kVersion) + " (" + kGitRevision + ")");
    }
    Handle particles_group = h5::create_group(f, "particles");
    Handle all = h5::create_group(particles_group.get(), "all");
    {
        Handle box = h5::create_group(all.get(), "box");
        h5::write_attribute(box.get(), "dimension", std::vector<std::int32_t>{2}, true);
        const bool periodic_y = first.bottom == WallKind::Periodic;
        h5::write_attribute(box.get(), "boundary",
                            std::vector<std::string>{"periodic", periodic_y ? "periodic" : "none"});
        h5::write_dataset(box.get(), "edges", std::vector<double>{first.lx, first.ly});
    }
    const hsize_t n = n_;
    const hsize_t rows = batch_frames_;  // a batch is whole chunks
    auto element = [&](const char* path) { return h5::create_group(f, path); };
    const hid_t value_type = single_ ? H5T_IEEE_F32LE : H5T_IEEE_F64LE;
    {
        Handle g = element(h5md::kPosition);
        position_ = h5::create_series(g.get(), "value", value_type, {n, 2}, rows);
        step_ = h5::create_series(g.get(), "step", H5T_STD_I64LE, {}, kSeriesChunk);
        time_ = h5::create_series(g.get(), "time", H5T_IEEE_F64LE, {}, kSeriesChunk);
    }
    {
        Handle g = element(h5md::kVelocity);
        velocity_ = h5::create_series(g.get(), "value", value_type, {n, 2}, rows);
    }
    if (meta.spin) {
        Handle g = element(h5md::kSpin);
        spin_ = h5::create_series(g.get(), "value", value_type, {n}, rows);
        h5::write_attribute(g.get(), "description", std::string("angular velocity omega of each disk"));
    }
    {
        std::vector<std::int32_t> species(first.species_of.begin(), first.species_of.end());
        h5::write_dataset(all.get(), "species", species);
    }
    Handle observables = h5::create_group(f, "observables");
    {
        Handle g = element(h5md::kWalls);
        walls_ = h5::create_series(g.get(), "value", H5T_IEEE_F64LE, {2}, kSeriesChunk);
        h5::write_attribute(g.get(), "description",
                            std::string("heights of the bottom and top wall surfaces"));
    }
    {
        Handle g = element(h5md::kCollisions);
        collisions_ = h5::create_series(g.get(), "value", H5T_STD_I64LE, {}, kSeriesChunk);
        h5::write_attribute(g.get(), "description", std::string("pair collisions since t = 0"));
    }
    for (const char* e : {h5md::kVelocity, h5md::kWalls, h5md::kCollisions}) link_time(f, h5md::kPosition, e);
    if (meta.spin) link_time(f, h5md::kPosition, h5md::kSpin);
    {
        Handle parameters = h5::create_group(f, "parameters");
        Handle p = h5::create_group(parameters.get(), "vibrogas");
        h5::write_attribute(p.get(), "format", std::vector<std::int32_t>{h5md::kFormat}, true);
        h5::write_attribute(p.get(), "trajectory_every", std::vector<double>{meta.every});
        h5::write_attribute(
            p.get(), "wall_kinds",
            std::vector<std::string>{reading::to_string(first.bottom), reading::to_string(first.top)});
        h5::write_attribute(p.get(), "wall_reach",
                            std::vector<double>{first.wall_reach[0], first.wall_reach[1]});
        std::vector<std::string> names;
        std::vector<double> mass, diameter, inertia;
        for (const SpeciesInfo& s : first.species) {
            names.push_back(s.name);
            mass.push_back(s.mass);
            diameter.push_back(s.diameter);
            inertia.push_back(s.inertia);
        }
        h5::write_attribute(p.get(), "species_name", names);
        h5::write_attribute(p.get(), "species_mass", mass);
        h5::write_attribute(p.get(), "species_diameter", diameter);
        h5::write_attribute(p.get(), "species_inertia", inertia);
        h5::write_attribute(p.get(), "alpha", meta.alpha);
        h5::write_text_dataset(p.get(), "run_file", meta.run_file_json);
        checksum_ = h5::create_series(p.get(), "frame_checksum", H5T_STD_U64LE, {}, kSeriesChunk);
    }
    // From here on no object is created: frames only grow datasets, which SWMR allows.
    check_status(H5Fstart_swmr_write(f), "starting SWMR writing");
    wait_for_writes_ = frames_per_write > 0;
    start_writer_thread();
}

// The batches sized once, then the writer thread (after the file is open, by both constructors).
void TrajectoryWriter::start_writer_thread() {
    for (Batch* b : {&gathering_, &writing_}) {
        const std::size_t spins = spin_.valid() ? batch_frames_ * n_ : 0;
        if (single_) {
            b->position.f32.resize(batch_frames_ * 2 * n_);
            b->velocity.f32.resize(batch_frames_ * 2 * n_);
            b->spin.f32.resize(spins);
        } else {
            b->position.f64.resize(batch_frames_ * 2 * n_);
            b->velocity.f64.resize(batch_frames_ * 2 * n_);
            b->spin.f64.resize(spins);
        }
    }
    last_hand_over_ = std::chrono::steady_clock::now();
    thread_ = std::thread([this] { writer_loop(); });
}

TrajectoryWriter::TrajectoryWriter(Continue, fs::path final_path, std::size_t n, std::uint64_t frames)
    : final_(std::move(final_path)), partial_(final_.string() + h5md::kPartialSuffix), n_(n) {
    h5::quiet_hdf5_errors();
    std::error_code ec;
    if (!fs::exists(partial_, ec)) {
        if (!fs::exists(final_, ec))
            throw h5::TrajectoryError(final_.string() + " is missing: the checkpoint continues its " +
                                      std::to_string(frames) + " frames");
        fs::rename(final_, partial_, ec);
        if (ec) throw h5::TrajectoryError("cannot rename " + final_.string() + ": " + ec.message());
    }
    Handle fapl(check(H5Pcreate(H5P_FILE_ACCESS), "file properties"), H5Pclose);
    check_status(H5Pset_libver_bounds(fapl.get(), H5F_LIBVER_LATEST, H5F_LIBVER_LATEST), "file format");
    file_ = Handle(H5Fopen(partial_.c_str(), H5F_ACC_RDWR, fapl.get()), H5Fclose);
    if (!file_.valid()) throw h5::TrajectoryError("cannot open " + partial_.string() + " to continue it");
    const hid_t f = file_.get();
    auto series = [&](const std::string& element, const char* name) {
        return h5::open_dataset(f, element + "/" + name);
    };
    {
        // Frames appended to an older format's file take that format's checksum.
        Handle p = h5::open_group(f, h5md::kParameters);
        const auto format = h5::read_integer_attribute(p.get(), "format");
        if (format.size() != 1 || format[0] < h5md::kOldestFormat || format[0] > h5md::kFormat)
            throw h5::TrajectoryError(partial_.string() + " is not a trajectory format this build writes");
        format_ = static_cast<int>(format[0]);
    }
    position_ = series(h5md::kPosition, "value");
    velocity_ = series(h5md::kVelocity, "value");
    if (h5::exists(f, std::string(h5md::kSpin) + "/value")) spin_ = series(h5md::kSpin, "value");
    walls_ = series(h5md::kWalls, "value");
    collisions_ = series(h5md::kCollisions, "value");
    checksum_ = series(h5md::kParameters, "frame_checksum");
    time_ = series(h5md::kPosition, "time");
    step_ = series(h5md::kPosition, "step");
    const std::vector<hsize_t> shape = h5::extent(position_.get());
    if (shape.size() != 3 || shape[1] != n_)
        throw h5::TrajectoryError(partial_.string() + " holds another number of disks than the checkpoint");
    // Appended in the precision the file has (its run file asked for it).
    const std::size_t value_bytes = h5::float_size(position_.get());
    single_ = value_bytes == 4;
    for (const Handle* h : {&position_, &velocity_, &spin_}) {
        if (h->valid() && h5::float_size(h->get()) != value_bytes)
            throw h5::TrajectoryError(partial_.string() + " stores its particle data in mixed float types");
    }
    if (value_bytes != 4 && value_bytes != 8)
        throw h5::TrajectoryError(partial_.string() +
                                  " stores positions in neither single nor double precision");
    batch_frames_ = default_batch_frames(n_, disk_bytes(single_, spin_.valid()));
    std::vector<const Handle*> all{&position_, &velocity_, &walls_, &collisions_, &checksum_, &time_, &step_};
    if (spin_.valid()) all.push_back(&spin_);
    // The frames complete are the fewest rows of any series (h5md_layout.hpp): step is written last.
    for (const Handle* h : all) {
        if (h5::extent(h->get()).at(0) < frames) {
            throw h5::TrajectoryError(partial_.string() + " holds fewer frames than the checkpoint's " +
                                      std::to_string(frames) + ": it cannot be continued");
        }
    }
    for (const Handle* h : all) {
        std::vector<hsize_t> dims = h5::extent(h->get());
        dims[0] = frames;
        check_status(H5Dset_extent(h->get(), dims.data()),
                     "cutting " + partial_.string() + " to the checkpoint");
    }
    check_status(H5Fflush(f, H5F_SCOPE_LOCAL), "flushing " + partial_.string());
    check_status(H5Fstart_swmr_write(f), "starting SWMR writing");
    frames_ = written_ = frames;
    start_writer_thread();
}

TrajectoryWriter::~TrajectoryWriter() {
    // Not finished (the run failed): the gathered frames are complete, keep them in the .partial file.
    if (!finished_) {
        try {
            hand_over(true);
        } catch (const std::exception&) {
        }
    }
    stop_thread();
}  // then the handles close the datasets, then the file

void TrajectoryWriter::append(const Snapshot& s) {
    if (finished_) throw h5::TrajectoryError("trajectory already finished");
    if (s.size() != n_) throw h5::TrajectoryError("a snapshot with another number of disks");
    if (!spin_.valid()) {
        // Smooth disks keep their spins; a spin here means the recorder misjudged the world.
        const auto spinning = std::find_if(s.omega.begin(), s.omega.end(), [](double w) { return w != 0.0; });
        if (spinning != s.omega.end())
            throw h5::TrajectoryError("disk " + std::to_string(spinning - s.omega.begin()) + " spins, but " +
                                      partial_.string() + " stores no spins");
    }
    Batch& b = gathering_;
    // The only per-frame work on the caller's thread: copies (rounded to float in single precision)
    // into rows sized once.
    const std::size_t at = b.frames * n_;
    if (single_) {
        copy_frame(s, b.position.f32.data() + 2 * at, b.velocity.f32.data() + 2 * at,
                   spin_.valid() ? b.spin.f32.data() + at : nullptr);
    } else {
        copy_frame(s, b.position.f64.data() + 2 * at, b.velocity.f64.data() + 2 * at,
                   spin_.valid() ? b.spin.f64.data() + at : nullptr);
    }
    b.walls.insert(b.walls.end(), {s.wall_y[0], s.wall_y[1]});
    b.collisions.push_back(static_cast<std::int64_t>(s.counters.collisions));
    b.time.push_back(s.time);
    b.step.push_back(static_cast<std::int64_t>(frames_));
    ++b.frames;
    ++frames_;
    if (b.frames >= batch_frames_ ||
        std::chrono::steady_clock::now() - last_hand_over_ >= std::chrono::seconds(1))
        hand_over(wait_for_writes_);
}

void TrajectoryWriter::hand_over(bool wait) {
    std::unique_lock lock(mutex_);
    cv_.wait(lock, [this] { return !busy_ || error_; });
    if (error_) std::rethrow_exception(error_);
    last_hand_over_ = std::chrono::steady_clock::now();
    if (gathering_.frames == 0) return;
    std::swap(gathering_, writing_);
    busy_ = true;
    cv_.notify_all();
    if (wait) {
        cv_.wait(lock, [this] { return !busy_ || error_; });
        if (error_) std::rethrow_exception(error_);
    }
}

void TrajectoryWriter::writer_loop() {
    std::unique_lock lock(mutex_);
    while (true) {
        cv_.wait(lock, [this] { return busy_ || stop_; });
        if (!busy_) return;  // stopped with nothing left to write
        lock.unlock();
        std::exception_ptr error;
        try {
            write_batch(writing_);
        } catch (...) {
            error = std::current_exception();
        }
        lock.lock();
        busy_ = false;
        if (error) error_ = error;
        cv_.notify_all();
        if (error_) return;
    }
}

void TrajectoryWriter::stop_thread() noexcept {
    if (!thread_.joinable()) return;
    {
        const std::lock_guard lock(mutex_);
        stop_ = true;
    }
    cv_.notify_all();
    thread_.join();
}

const void* TrajectoryWriter::frame_values(const Rows& rows, std::size_t f, std::size_t values) const {
    return single_ ? static_cast<const void*>(rows.f32.data() + f * values)
                   : static_cast<const void*>(rows.f64.data() + f * values);
}

void TrajectoryWriter::write_rows(hid_t dataset, hsize_t first, hsize_t count, const Rows& rows) const {
    h5::append_rows(
        dataset, first, count, single_ ? H5T_NATIVE_FLOAT : H5T_NATIVE_DOUBLE,
        single_ ? static_cast<const void*>(rows.f32.data()) : static_cast<const void*>(rows.f64.data()));
}

void TrajectoryWriter::write_batch(Batch& b) {
    const hsize_t k = written_, c = b.frames;
    const std::size_t value_bytes = single_ ? sizeof(float) : sizeof(double);
    // The checksums of frame_checksum.hpp, over the rows as they will be stored.
    b.checksum.clear();
    for (std::size_t f = 0; f < b.frames; ++f) {
        FrameChecksum sum(format_);
        sum.add(frame_values(b.position, f, 2 * n_), 2 * n_ * value_bytes);
        sum.add(frame_values(b.velocity, f, 2 * n_), 2 * n_ * value_bytes);
        if (spin_.valid()) sum.add(frame_values(b.spin, f, n_), n_ * value_bytes);
        sum.add(&b.walls[2 * f], 2 * sizeof(double));
        sum.add(&b.collisions[f], sizeof(std::int64_t));
        sum.add(&b.time[f], sizeof(double));
        sum.add(&b.step[f], sizeof(std::int64_t));
        b.checksum.push_back(sum.value());
    }
    write_rows(position_.get(), k, c, b.position);
    write_rows(velocity_.get(), k, c, b.velocity);
    if (spin_.valid()) write_rows(spin_.get(), k, c, b.spin);
    h5::append_rows(walls_.get(), k, c, H5T_NATIVE_DOUBLE, b.walls.data());
    h5::append_rows(collisions_.get(), k, c, H5T_NATIVE_INT64, b.collisions.data());
    h5::append_rows(checksum_.get(), k, c, H5T_NATIVE_UINT64, b.checksum.data());
    // time, then step last: a frame is complete when its step is there.
    h5::append_rows(time_.get(), k, c, H5T_NATIVE_DOUBLE, b.time.data());
    h5::append_rows(step_.get(), k, c, H5T_NATIVE_INT64, b.step.data());
    check_status(H5Fflush(file_.get(), H5F_SCOPE_LOCAL), "flushing " + partial_.string());
    written_ += c;
    b.walls.clear();
    b.time.clear();
    b.collisions.clear();
    b.step.clear();
    b.frames = 0;
}

void TrajectoryWriter::finish() {
    if (finished_) return;
    hand_over(true);
    finished_ = true;
    stop_thread();
    for (Handle* h : {&position_, &velocity_, &spin_, &walls_, &collisions_, &checksum_, &time_, &step_})
        h->close();
    if (!file_.close()) throw h5::TrajectoryError("closing " + partial_.string() + " failed");
    std::error_code ec;
    fs::rename(partial_, final_, ec);
    if (ec) {
        throw h5::TrajectoryError("cannot rename " + partial_.string() + " to " + final_.string() + ": " +
                                  ec.message());
    }
}

}  // namespace vg::app
