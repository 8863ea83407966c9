// Trajectories (app/trajectory/): the H5MD 1.1 layout, checked through the HDF5 library; frames
// equal to the World at k * DT and recording that changes nothing; a killed writer's file read to
// its last complete frame wherever it is cut; refusals by name; the extended XYZ export.
#include <gtest/gtest.h>
#include <hdf5.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>

#include "app/cli_errors.hpp"
#include "app/compare/trajectory_comparison.hpp"
#include "app/interruptible_advance.hpp"
#include "app/make_world.hpp"
#include "app/run/command.hpp"
#include "app/run_file/run_file.hpp"
#include "app/trajectory/frame_checksum.hpp"
#include "app/trajectory/h5.hpp"
#include "app/trajectory/trajectory_reader.hpp"
#include "app/trajectory/trajectory_recorder.hpp"
#include "app/trajectory/trajectory_writer.hpp"
#include "app/trajectory/xyz_export.hpp"
#include "tests/support/scratch_dir.hpp"

namespace fs = std::filesystem;
using namespace vg;
using namespace vg::app;

namespace {

// A small vibrated gas (sawtooth bottom, thermal top) that reaches a steady state fast.
RunFile small_run(const std::string& extra = "") {
    return parse_run_file(R"(
seed = 7
[box]
eta0 = 0.05
[particles]
n = 60
[restitution]
alpha = 0.9
[walls]
kind = "sawtooth"
[walls.top]
kind = "thermal"
[steady]
window_time = 20.0
tolerance = 0.5
max_time = 60.0
[average]
time = 40.0
blocks = 2
[observables]
bins = 6
[output]
progress = "none"
)" + extra,
                          "small.toml", {});
}

std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

// A world recorded every `every` up to t_end, advanced in steps of `step` (not multiples of every).
fs::path record(const fs::path& dir, double every, double t_end, double step, World* end_state = nullptr,
                const std::string& extra = "") {
    const RunFile run = small_run(extra);
    World world = make_world(run.world);
    InterruptibleAdvance advance([] { return false; });
    TrajectoryRecorder recorder(dir, every, run, world);
    for (double t = step; t < t_end + step; t += step) {
        EXPECT_TRUE(recorder.advance(advance, world, std::min(t, t_end)));
    }
    recorder.finish();
    if (end_state) *end_state = std::move(world);
    return dir / kTrajectoryFile;
}

// The metadata of a writer fed by hand: a frame every 1.0, no run file, single precision, spins.
TrajectoryMetadata frame_every_1(const World& world) {
    TrajectoryMetadata meta;
    meta.every = 1.0;
    meta.run_file_json = "{}";
    meta.alpha = world.definition().alpha;
    return meta;
}

// x as a trajectory of precision p stores it: rounded to the nearest float in single precision.
double stored(double x, TrajectoryPrecision p) {
    return p == TrajectoryPrecision::Single ? static_cast<double>(static_cast<float>(x)) : x;
}

// `a` (read from a trajectory of precision p) holds b's particles as p stores them, bit for bit.
void expect_same_particles(const Snapshot& a, const Snapshot& b,
                           TrajectoryPrecision p = TrajectoryPrecision::Double) {
    ASSERT_EQ(a.size(), b.size());
    EXPECT_EQ(a.time, b.time);
    EXPECT_EQ(a.wall_y[0], b.wall_y[0]);
    EXPECT_EQ(a.wall_y[1], b.wall_y[1]);
    EXPECT_EQ(a.counters.collisions, b.counters.collisions);
    EXPECT_EQ(a.species_of, b.species_of);
    for (std::size_t i = 0; i < a.size(); ++i) {
        ASSERT_EQ(a.position[i].x, stored(b.position[i].x, p)) << "disk " << i;
        ASSERT_EQ(a.position[i].y, stored(b.position[i].y, p)) << "disk " << i;
        ASSERT_EQ(a.velocity[i].x, stored(b.velocity[i].x, p)) << "disk " << i;
        ASSERT_EQ(a.velocity[i].y, stored(b.velocity[i].y, p)) << "disk " << i;
        ASSERT_EQ(a.omega[i], stored(b.omega[i], p)) << "disk " << i;
    }
}

// --- HDF5-level checks of the layout.
struct Obj {
    hid_t id;
    explicit Obj(hid_t i) : id(i) { EXPECT_GE(i, 0); }
    ~Obj() {
        if (id >= 0) H5Oclose(id);
    }
};

std::vector<hsize_t> dims_of(hid_t dataset) {
    const hid_t space = H5Dget_space(dataset);
    std::vector<hsize_t> d(static_cast<std::size_t>(H5Sget_simple_extent_ndims(space)));
    std::vector<hsize_t> max(d.size());
    H5Sget_simple_extent_dims(space, d.data(), max.data());
    H5Sclose(space);
    return d;
}

H5T_class_t class_of(hid_t dataset) {
    const hid_t t = H5Dget_type(dataset);
    const H5T_class_t c = H5Tget_class(t);
    H5Tclose(t);
    return c;
}

// A fixed-length (H5MD asks for fixed-length strings), scalar string attribute.
std::string fixed_string(hid_t obj, const char* name) {
    const hid_t a = H5Aopen(obj, name, H5P_DEFAULT);
    EXPECT_GE(a, 0) << name;
    const hid_t t = H5Aget_type(a);
    EXPECT_EQ(H5Tget_class(t), H5T_STRING) << name;
    EXPECT_EQ(H5Tis_variable_str(t), 0) << name << " must be fixed-length";
    std::string s(H5Tget_size(t), '\0');
    H5Aread(a, t, s.data());
    H5Tclose(t);
    H5Aclose(a);
    return s.substr(0, s.find('\0'));
}

std::size_t float_bytes(hid_t dataset) {
    const hid_t t = H5Dget_type(dataset);
    const std::size_t size = H5Tget_class(t) == H5T_FLOAT ? H5Tget_size(t) : 0;
    H5Tclose(t);
    return size;
}

haddr_t address_of(hid_t file, const char* path) {
    H5O_info_t info;
    EXPECT_GE(H5Oget_info_by_name2(file, path, &info, H5O_INFO_BASIC, H5P_DEFAULT), 0) << path;
    return info.addr;
}

}  // namespace

// Rough disks in double precision: every element, spin included.
TEST(Trajectory, RunWritesTheLayoutH5md11Requires) {
    const fs::path out = vg::testing::scratch_dir();
    RunFile run = small_run("trajectory_precision = \"double\"\n");
    run.world.alpha_t_all = 0.5;
    run.output.trajectory_every = 2.5;
    const RunOutcome r = execute_run(run, out.string(), nullptr, false);
    ASSERT_TRUE(r.complete);
    ASSERT_TRUE(fs::is_regular_file(out / "trajectory.h5"));
    EXPECT_FALSE(fs::exists(out / "trajectory.h5.partial")) << "renamed when the run ended";

    const hid_t f = H5Fopen((out / "trajectory.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    ASSERT_GE(f, 0) << "a finished trajectory opens without SWMR";
    {
        // h5md: +version Integer[2] = [1, 1]; author +name; creator +name, +version.
        Obj h5md(H5Oopen(f, "h5md", H5P_DEFAULT));
        const hid_t a = H5Aopen(h5md.id, "version", H5P_DEFAULT);
        const hid_t space = H5Aget_space(a);
        EXPECT_EQ(H5Sget_simple_extent_npoints(space), 2);
        const hid_t t = H5Aget_type(a);
        EXPECT_EQ(H5Tget_class(t), H5T_INTEGER);
        int v[2] = {0, 0};
        H5Aread(a, H5T_NATIVE_INT, v);
        EXPECT_EQ(v[0], 1);
        EXPECT_EQ(v[1], 1);
        H5Tclose(t);
        H5Sclose(space);
        H5Aclose(a);
        Obj author(H5Oopen(f, "h5md/author", H5P_DEFAULT));
        EXPECT_FALSE(fixed_string(author.id, "name").empty());
        Obj creator(H5Oopen(f, "h5md/creator", H5P_DEFAULT));
        EXPECT_EQ(fixed_string(creator.id, "name"), "vibrogas");
        EXPECT_FALSE(fixed_string(creator.id, "version").empty());
    }
    {
        // box: +dimension Integer[] = 2, +boundary String[2] = periodic (x), none (walls in y), edges.
        Obj box(H5Oopen(f, "particles/all/box", H5P_DEFAULT));
        const hid_t a = H5Aopen(box.id, "dimension", H5P_DEFAULT);
        const hid_t space = H5Aget_space(a);
        EXPECT_EQ(H5Sget_simple_extent_type(space), H5S_SCALAR);
        int d = 0;
        H5Aread(a, H5T_NATIVE_INT, &d);
        EXPECT_EQ(d, 2);
        H5Sclose(space);
        H5Aclose(a);
        const hid_t b = H5Aopen(box.id, "boundary", H5P_DEFAULT);
        const hid_t bt = H5Aget_type(b);
        const hid_t bs = H5Aget_space(b);
        EXPECT_EQ(H5Sget_simple_extent_npoints(bs), 2);
        EXPECT_EQ(H5Tis_variable_str(bt), 0);
        const std::size_t size = H5Tget_size(bt);
        std::string raw(2 * size, '\0');
        H5Aread(b, bt, raw.data());
        auto entry = [&](std::size_t i) {  // NUL-padded, not NUL-terminated
            const char* p = raw.data() + i * size;
            return std::string(p, std::find(p, p + size, '\0'));
        };
        EXPECT_EQ(entry(0), "periodic");
        EXPECT_EQ(entry(1), "none");
        H5Tclose(bt);
        H5Sclose(bs);
        H5Aclose(b);
        Obj edges(H5Oopen(box.id, "edges", H5P_DEFAULT));
        EXPECT_EQ(dims_of(edges.id), (std::vector<hsize_t>{2}));
    }
    const World world = make_world(run.world);
    const hsize_t n = world.size();
    const std::uint64_t frames = TrajectoryReader(out / "trajectory.h5").frames();
    EXPECT_EQ(frames, static_cast<std::uint64_t>(
                          std::floor(r.manifest["averaging"]["ended_at_time"].get<double>() / 2.5)) +
                          1)
        << "a frame at every multiple of 2.5 from t = 0 to the end";
    // Time-dependent elements: value [F][N][D] (or [F][N]), step Integer[F], time Float[F].
    for (const char* e : {"particles/all/position", "particles/all/velocity"}) {
        Obj value(H5Oopen(f, (std::string(e) + "/value").c_str(), H5P_DEFAULT));
        EXPECT_EQ(dims_of(value.id), (std::vector<hsize_t>{frames, n, 2})) << e;
        EXPECT_EQ(class_of(value.id), H5T_FLOAT) << e;
        EXPECT_EQ(float_bytes(value.id), 8u) << e << ": output.trajectory_precision = \"double\"";
    }
    {
        Obj spin(H5Oopen(f, "particles/all/spin/value", H5P_DEFAULT));
        EXPECT_EQ(dims_of(spin.id), (std::vector<hsize_t>{frames, n}));
        EXPECT_EQ(float_bytes(spin.id), 8u);
        Obj step(H5Oopen(f, "particles/all/position/step", H5P_DEFAULT));
        EXPECT_EQ(class_of(step.id), H5T_INTEGER);
        EXPECT_EQ(dims_of(step.id), (std::vector<hsize_t>{frames}));
        Obj time(H5Oopen(f, "particles/all/position/time", H5P_DEFAULT));
        EXPECT_EQ(class_of(time.id), H5T_FLOAT);
        std::vector<double> t(frames);
        H5Dread(time.id, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, t.data());
        for (std::size_t k = 0; k < frames; ++k) EXPECT_EQ(t[k], 2.5 * static_cast<double>(k));
        // The value datasets grow without bound along the frame axis.
        const hid_t space = H5Dget_space(time.id);
        hsize_t cur = 0, max = 0;
        H5Sget_simple_extent_dims(space, &cur, &max);
        EXPECT_EQ(max, H5S_UNLIMITED);
        H5Sclose(space);
        Obj species(H5Oopen(f, "particles/all/species", H5P_DEFAULT));
        EXPECT_EQ(dims_of(species.id), (std::vector<hsize_t>{n}));
        EXPECT_EQ(class_of(species.id), H5T_INTEGER);
    }
    // Elements sampled together share step and time by hard links (H5MD: same object).
    for (const char* e :
         {"particles/all/velocity", "particles/all/spin", "observables/walls", "observables/collisions"}) {
        EXPECT_EQ(address_of(f, (std::string(e) + "/step").c_str()),
                  address_of(f, "particles/all/position/step"))
            << e;
        EXPECT_EQ(address_of(f, (std::string(e) + "/time").c_str()),
                  address_of(f, "particles/all/position/time"))
            << e;
    }
    {
        // The run file is the metadata: its JSON, with the seed.
        const hid_t d = H5Dopen2(f, "parameters/vibrogas/run_file", H5P_DEFAULT);
        ASSERT_GE(d, 0);
        const hid_t t = H5Dget_type(d);
        std::string text(H5Tget_size(t), '\0');
        H5Dread(d, t, H5S_ALL, H5S_ALL, H5P_DEFAULT, text.data());
        H5Tclose(t);
        H5Dclose(d);
        const auto j = nlohmann::json::parse(text.c_str());
        EXPECT_EQ(j["seed"].get<int>(), 7);
        EXPECT_EQ(j["walls"]["top"]["kind"].get<std::string>(), "thermal");
    }
    H5Fclose(f);
}

TEST(Trajectory, RecordingChangesNoResultOfARun) {
    const fs::path a = vg::testing::scratch_dir("plain"), b = vg::testing::scratch_dir("recorded");
    RunFile run = small_run();
    execute_run(run, a.string(), nullptr, false);
    run.output.trajectory_every = 0.7;
    execute_run(run, b.string(), nullptr, false);
    EXPECT_EQ(slurp(a / "profiles.csv"), slurp(b / "profiles.csv"));
    EXPECT_EQ(slurp(a / "summary.json"), slurp(b / "summary.json"));
    EXPECT_EQ(slurp(a / "distributions/cx.csv"), slurp(b / "distributions/cx.csv"));
}

// In both precisions: frame k holds the World at k * DT as the file's floats store it (single: each
// number rounded to the nearest float, then widened back exactly).
TEST(Trajectory, FrameKIsTheWorldAtKTimesDt) {
    for (const char* precision : {"single", "double"}) {
        SCOPED_TRACE(precision);
        const fs::path dir = vg::testing::scratch_dir(precision);
        World recorded_end = make_world(small_run().world);
        const std::string extra = std::string("trajectory_precision = \"") + precision + "\"\n";
        const fs::path file = record(dir, 1.5, 12.0, 0.7, &recorded_end, extra);
        const TrajectoryReader reader(file);
        const TrajectoryPrecision p =
            std::string(precision) == "single" ? TrajectoryPrecision::Single : TrajectoryPrecision::Double;
        EXPECT_EQ(reader.precision(), p);
        ASSERT_EQ(reader.frames(), 9u);  // t = 0, 1.5, ..., 12
        EXPECT_TRUE(reader.warnings().empty());
        EXPECT_EQ(reader.size(), 60u);
        EXPECT_EQ(reader.every(), 1.5);

        // The same world advanced straight to each frame time, without a recorder.
        World world = make_world(small_run().world);
        for (std::uint64_t k = 0; k < reader.frames(); ++k) {
            world.advance_to(1.5 * static_cast<double>(k));
            expect_same_particles(reader.frame(k), world.snapshot(), p);
        }
        // And the recorded world ended where the unrecorded one does.
        world.advance_to(12.0);
        expect_same_particles(recorded_end.snapshot(), world.snapshot());
        const Snapshot s = reader.frame(3);
        EXPECT_EQ(s.species.size(), 1u);
        EXPECT_EQ(s.bottom, WallKind::Sawtooth);
        EXPECT_EQ(s.top, WallKind::Thermal);
        EXPECT_EQ(s.lx, world.lx());
    }
}

// Smooth disks (every alpha_t = -1, spins zero at t = 0) keep zero spins: the file has no spin
// element (H5MD: a non-standard element is optional), the reader gives zeros, and the default is
// float32 particle data. Rough disks get their spins stored.
TEST(Trajectory, SmoothDisksStoreNoSpinsAndTheDefaultIsSinglePrecision) {
    const fs::path dir = vg::testing::scratch_dir("smooth");
    const fs::path file = record(dir, 1.0, 6.0, 1.0);
    {
        const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
        ASSERT_GE(f, 0);
        EXPECT_EQ(H5Lexists(f, "particles/all/spin", H5P_DEFAULT), 0) << "no spin element for smooth disks";
        for (const char* e : {"particles/all/position/value", "particles/all/velocity/value"}) {
            Obj value(H5Oopen(f, e, H5P_DEFAULT));
            EXPECT_EQ(float_bytes(value.id), 4u) << e << ": float32 by default";
        }
        Obj time(H5Oopen(f, "particles/all/position/time", H5P_DEFAULT));
        EXPECT_EQ(float_bytes(time.id), 8u) << "times stay double";
        H5Fclose(f);
    }
    const TrajectoryReader smooth(file);
    EXPECT_FALSE(smooth.has_spin());
    EXPECT_EQ(smooth.precision(), TrajectoryPrecision::Single);
    ASSERT_EQ(smooth.frames(), 7u);
    for (std::uint64_t k = 0; k < smooth.frames(); ++k) {
        const Snapshot s = smooth.frame(k);
        for (double w : s.omega) ASSERT_EQ(w, 0.0);
    }

    // Rough disks: spins stored, as floats, equal to the world's.
    const fs::path rough_dir = vg::testing::scratch_dir("rough");
    RunFile run = small_run();
    run.world.alpha_t_all = 0.5;
    World world = make_world(run.world);
    {
        InterruptibleAdvance advance([] { return false; });
        TrajectoryRecorder recorder(rough_dir, 1.0, run, world);
        ASSERT_TRUE(recorder.advance(advance, world, 3.0));
        recorder.finish();
    }
    const TrajectoryReader rough(rough_dir / kTrajectoryFile);
    EXPECT_TRUE(rough.has_spin());
    ASSERT_EQ(rough.frames(), 4u);
    expect_same_particles(rough.frame(3), world.snapshot(), TrajectoryPrecision::Single);
    bool spins = false;
    for (double w : rough.frame(3).omega) spins = spins || w != 0.0;
    EXPECT_TRUE(spins) << "rough disks spin";
}

// The frame checksums of two files compare frames only when they checksum the same bytes the same
// way: one run in single and in double precision has other stored bytes, and `compare` says so
// instead of "first frame that differs: 0"; the same run twice agrees.
TEST(Trajectory, ChecksumsOfOtherPrecisionsAreNotCompared) {
    const TrajectoryReader single(record(vg::testing::scratch_dir("single"), 1.0, 4.0, 1.0));
    const TrajectoryReader again(record(vg::testing::scratch_dir("again"), 1.0, 4.0, 1.0));
    const TrajectoryReader twice(record(vg::testing::scratch_dir("double"), 1.0, 4.0, 1.0, nullptr,
                                        "trajectory_precision = \"double\"\n"));
    EXPECT_EQ(compare::checksums_incomparable(single, again), "");
    EXPECT_EQ(compare::first_differing_frame(single, again), std::nullopt);
    EXPECT_NE(compare::checksums_incomparable(single, twice).find("single precision"), std::string::npos);
    const TrajectoryReader old("tests/fuzz/corpus/trajectory/format1_rough.h5");
    EXPECT_NE(compare::checksums_incomparable(old, twice).find("formats 1 and 2"), std::string::npos);
}

// A writer told the disks never spin refuses a frame where one does, by name, instead of
// dropping its spin.
TEST(Trajectory, AWriterWithoutSpinsRefusesASpinningDisk) {
    const fs::path dir = vg::testing::scratch_dir();
    World world = make_world(small_run().world);
    Snapshot s = world.snapshot();
    TrajectoryMetadata meta = frame_every_1(world);
    meta.spin = false;
    TrajectoryWriter writer(dir / "trajectory.h5", s, meta, 1);
    writer.append(s);
    s.omega[7] = 0.25;
    try {
        writer.append(s);
        FAIL() << "a spin was dropped";
    } catch (const h5::TrajectoryError& e) {
        EXPECT_NE(std::string(e.what()).find("disk 7 spins"), std::string::npos) << e.what();
    }
    EXPECT_EQ(writer.frames(), 1u);
}

// A trajectory of format 1 (float64 particle data, always spins: written before the precision
// option) is still read, its frames passing their checksums: a fuzz seed of 4 rough disks, 11 frames,
// written by main at 4862853.
TEST(Trajectory, AFormat1FileIsStillRead) {
    const TrajectoryReader old("tests/fuzz/corpus/trajectory/format1_rough.h5");
    EXPECT_EQ(old.precision(), TrajectoryPrecision::Double);
    EXPECT_TRUE(old.has_spin());
    EXPECT_EQ(old.size(), 4u);
    ASSERT_EQ(old.frames(), 11u);
    EXPECT_TRUE(old.warnings().empty());
    const Snapshot last = old.frame(10);
    EXPECT_EQ(last.time, 20.0);
    bool spins = false;
    for (double w : last.omega) spins = spins || w != 0.0;
    EXPECT_TRUE(spins) << "rough disks, spins read";
}

// The frame checksum as frame_checksum.hpp defines it, computed the plain way: the words of every
// piece (its tail zero-padded), then format 1's one FNV-1a chain over them all, or format 2's four
// chains over words k = 0, 1, 2, 3 (mod 4) and FNV-1a over the four results. Pieces of any length
// and alignment, as the writer and reader add them (floats of a row, then doubles, then integers).
TEST(Trajectory, FrameChecksumsAreFnv1aInOneChainOrFourLanes) {
    constexpr std::uint64_t basis = 0xcbf29ce484222325ULL, prime = 0x100000001b3ULL;
    std::mt19937_64 rng(5);
    for (int trial = 0; trial < 50; ++trial) {
        std::vector<std::string> pieces(1 + rng() % 6);
        for (std::string& piece : pieces) {
            piece.resize(rng() % 100);
            for (char& c : piece) c = static_cast<char>(rng());
        }
        std::vector<std::uint64_t> words;
        for (const std::string& piece : pieces) {
            for (std::size_t i = 0; i < piece.size(); i += 8) {
                std::uint64_t w = 0;
                std::memcpy(&w, piece.data() + i, std::min<std::size_t>(8, piece.size() - i));
                words.push_back(w);
            }
        }
        std::uint64_t chain = basis, lane[4] = {basis, basis, basis, basis};
        for (std::size_t k = 0; k < words.size(); ++k) {
            chain = (chain ^ words[k]) * prime;
            lane[k % 4] = (lane[k % 4] ^ words[k]) * prime;
        }
        std::uint64_t lanes = basis;
        for (std::uint64_t l : lane) lanes = (lanes ^ l) * prime;
        FrameChecksum one(1), four(2);
        for (const std::string& piece : pieces) {
            one.add(piece.data(), piece.size());
            four.add(piece.data(), piece.size());
        }
        EXPECT_EQ(one.value(), chain) << "trial " << trial;
        EXPECT_EQ(four.value(), lanes) << "trial " << trial;
    }
    // A frame of zeros (a cut file reads as zeros) never checks out as zero; one changed word shows.
    const std::vector<double> zeros(1000, 0.0);
    std::vector<double> changed = zeros;
    changed[777] = 1e-300;
    for (int format : {1, 2}) {
        FrameChecksum z(format), c(format);
        z.add(zeros.data(), zeros.size() * sizeof(double));
        c.add(changed.data(), changed.size() * sizeof(double));
        EXPECT_NE(z.value(), 0u) << "format " << format;
        EXPECT_NE(z.value(), c.value()) << "format " << format;
    }
}

// A writer killed (no close: SIGKILL) leaves trajectory.h5.partial marked open in SWMR mode. Cut at
// random bytes (a crash losing the end of the file), it is read to its last complete frame: the
// frames whose flush had ended before the cut, perhaps one more whose data all made it, never a
// frame with missing data, and with a warning.
TEST(Trajectory, AKilledRunsFileCutAtARandomByteIsReadToItsLastCompleteFrame) {
    const fs::path dir = vg::testing::scratch_dir();
    const fs::path final_path = dir / "trajectory.h5", partial = dir / "trajectory.h5.partial";
    const fs::path sizes_file = dir / "sizes.txt";
    constexpr int kFrames = 12;
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
        try {
            World world = make_world(small_run().world);
            Snapshot s = world.snapshot();
            TrajectoryWriter writer(final_path, s, frame_every_1(world), 1);  // a write and flush per frame
            std::ofstream sizes(sizes_file);
            for (int k = 0; k < kFrames; ++k) {
                world.advance_to(static_cast<double>(k));
                world.fill_snapshot(s);
                writer.append(s);
                sizes << fs::file_size(partial) << std::endl;
            }
            ::kill(::getpid(), SIGKILL);
        } catch (...) {
        }
        ::_exit(3);  // never back into the test runner
    }
    int status = 0;
    ::waitpid(child, &status, 0);
    ASSERT_TRUE(WIFSIGNALED(status));
    ASSERT_TRUE(fs::is_regular_file(partial));
    std::vector<std::uintmax_t> flushed;  // file size after frame k's flush
    {
        std::ifstream in(sizes_file);
        for (std::uintmax_t v; in >> v;) flushed.push_back(v);
    }
    ASSERT_EQ(flushed.size(), static_cast<std::size_t>(kFrames));

    // Uncut, the killed file has every frame, with a warning that its writer left it open.
    const TrajectoryReader whole(partial);
    ASSERT_EQ(whole.frames(), static_cast<std::uint64_t>(kFrames));
    EXPECT_FALSE(whole.warnings().empty());

    const std::string bytes = slurp(partial);
    std::mt19937_64 rng(17);
    std::uniform_int_distribution<std::uintmax_t> cut_at(flushed.front(), bytes.size() - 1);
    for (int trial = 0; trial < 25; ++trial) {
        const std::uintmax_t cut = trial == 0 ? flushed.front() : cut_at(rng);
        const fs::path cut_file = dir / "cut.h5.partial";
        std::ofstream(cut_file, std::ios::binary).write(bytes.data(), static_cast<std::streamsize>(cut));
        const auto complete = static_cast<std::uint64_t>(
            std::upper_bound(flushed.begin(), flushed.end(), cut) - flushed.begin());
        const TrajectoryReader reader(cut_file);
        EXPECT_GE(reader.frames(), complete) << "cut at byte " << cut;
        EXPECT_LE(reader.frames(), complete + 1) << "cut at byte " << cut;
        ASSERT_FALSE(reader.warnings().empty());
        if (reader.frames() < static_cast<std::uint64_t>(kFrames)) {
            EXPECT_NE(reader.warnings().front().find("cut short"), std::string::npos)
                << reader.warnings().front();
        }
        for (std::uint64_t k = 0; k < reader.frames(); ++k)
            expect_same_particles(reader.frame(k), whole.frame(k));
    }
}

// The default writer hands a batch to its own thread at least once a second; killed (SIGKILL, no
// close) after ~1.5 s of frames, its file holds the frames of the batches handed over, each the
// World at k * DT bit for bit, and none that is incomplete (the reader checks every frame's
// checksum in a file its writer left open).
TEST(Trajectory, AKilledRunsFileFromTheWriterThreadHoldsItsHandedOverFramesExactly) {
    const fs::path dir = vg::testing::scratch_dir();
    const fs::path final_path = dir / "trajectory.h5", partial = dir / "trajectory.h5.partial";
    constexpr int kFrames = 40;
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
        try {
            World world = make_world(small_run().world);
            Snapshot s = world.snapshot();
            TrajectoryWriter writer(final_path, s, frame_every_1(world));  // batches on the writer's thread
            const std::uintmax_t empty = fs::file_size(partial);
            for (int k = 0; k < kFrames; ++k) {
                world.advance_to(static_cast<double>(k));
                world.fill_snapshot(s);
                writer.append(s);
                ::usleep(35000);  // 40 frames over ~1.4 s: one hand-over by time, then more gathered
            }
            // Until the handed-over batch (~29 frames of 60 disks, 20 bytes each: floats, with spins)
            // is on disk, at most 10 s on a loaded machine; the batch gathering is never written.
            for (int wait = 0; wait < 1000 && fs::file_size(partial) < empty + 20 * 60 * 20; ++wait)
                ::usleep(10000);
            ::kill(::getpid(), SIGKILL);
        } catch (...) {
        }
        ::_exit(3);
    }
    int status = 0;
    ::waitpid(child, &status, 0);
    ASSERT_TRUE(WIFSIGNALED(status));
    const TrajectoryReader reader(partial);
    EXPECT_GT(reader.frames(), 0u) << "a batch was handed over after a second";
    EXPECT_LT(reader.frames(), static_cast<std::uint64_t>(kFrames)) << "the last batch was still gathering";
    EXPECT_FALSE(reader.warnings().empty());
    World world = make_world(small_run().world);
    for (std::uint64_t k = 0; k < reader.frames(); ++k) {
        world.advance_to(static_cast<double>(k));
        expect_same_particles(reader.frame(k), world.snapshot(), TrajectoryPrecision::Single);
    }
}

TEST(Trajectory, ACleanlyClosedFileCutShortIsRefusedByName) {
    const fs::path dir = vg::testing::scratch_dir();
    const fs::path file = record(dir, 1.0, 8.0, 1.0);
    const std::string bytes = slurp(file);
    const fs::path cut = dir / "cut.h5";
    std::ofstream(cut, std::ios::binary).write(bytes.data(), static_cast<std::streamsize>(bytes.size() / 2));
    try {
        const TrajectoryReader reader(cut);
        FAIL() << "read a cut file";
    } catch (const h5::TrajectoryError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find(cut.string()), std::string::npos) << what;
        EXPECT_NE(what.find("cut short"), std::string::npos) << what;
    }
}

TEST(Trajectory, WhatIsNotAVibrogasTrajectoryIsRefusedByName) {
    const fs::path dir = vg::testing::scratch_dir();
    std::ofstream(dir / "text.h5") << "not hdf5\n";
    EXPECT_THROW(TrajectoryReader(dir / "text.h5"), h5::TrajectoryError);
    EXPECT_THROW(TrajectoryReader(dir / "missing.h5"), h5::TrajectoryError);
    // An HDF5 file without the H5MD groups.
    const hid_t f = H5Fcreate((dir / "empty.h5").c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    H5Fclose(f);
    try {
        const TrajectoryReader reader(dir / "empty.h5");
        FAIL();
    } catch (const h5::TrajectoryError& e) {
        EXPECT_NE(std::string(e.what()).find("no group h5md"), std::string::npos) << e.what();
    }
}

TEST(Trajectory, AKilledRunsPartialFileIsNeverOverwritten) {
    const fs::path dir = vg::testing::scratch_dir();
    std::ofstream(dir / "trajectory.h5.partial") << "frames of a killed run";
    try {
        check_trajectory_request(1.0, 100.0, dir);
        FAIL();
    } catch (const UsageError& e) {
        EXPECT_NE(std::string(e.what()).find("trajectory.h5.partial"), std::string::npos) << e.what();
    }
    EXPECT_THROW(check_trajectory_request(0.0, 100.0, dir / "x"), UsageError);
    EXPECT_THROW(check_trajectory_request(1e-9, 100.0, dir / "x"), UsageError);  // 10^11 frames
    EXPECT_EQ(slurp(dir / "trajectory.h5.partial"), "frames of a killed run");
}

// Extended XYZ: the printed numbers are the stored ones to 10 significant digits from a double
// trajectory, and from a single one to 9 (float's max_digits10: each reads back as the stored float
// exactly), in the columns the Properties key declares; --every and --from/--to pick frames by
// number and time.
TEST(Trajectory, XyzExportRoundTripsPositionsToThePrintedPrecision) {
    for (const char* precision : {"single", "double"}) {
        SCOPED_TRACE(precision);
        const bool single = std::string(precision) == "single";
        const fs::path dir = vg::testing::scratch_dir(precision);
        const TrajectoryReader reader(record(dir, 0.5, 10.0, 0.5, nullptr,
                                             std::string("trajectory_precision = \"") + precision + "\"\n"));
        ASSERT_EQ(reader.frames(), 21u);
        std::stringstream xyz;
        const std::uint64_t written = write_xyz(reader, XyzSelection{3, 2.0, 8.0}, xyz);
        EXPECT_EQ(written, 5u);  // frames 4, 7, 10, 13, 16 (t = 2, 3.5, 5, 6.5, 8)
        const int digits = single ? kXyzSingleDigits : kXyzDigits;
        const double rel = 0.5 * std::pow(10.0, 1 - digits);
        for (std::uint64_t f = 0; f < written; ++f) {
            const Snapshot s = reader.frame(4 + 3 * f);
            std::string line;
            std::getline(xyz, line);
            ASSERT_EQ(std::stoul(line), s.size());
            std::getline(xyz, line);
            EXPECT_NE(line.find("Properties=species:S:1:pos:R:3:velo:R:3:spin:R:1:radius:R:1"),
                      std::string::npos);
            EXPECT_NE(line.find("pbc=\"T F F\""), std::string::npos);
            const auto t_at = line.find("Time=");
            ASSERT_NE(t_at, std::string::npos);
            EXPECT_EQ(std::stod(line.substr(t_at + 5)), s.time);
            for (std::size_t i = 0; i < s.size(); ++i) {
                std::getline(xyz, line);
                std::istringstream in(line);
                std::string species;
                double x, y, z, vx, vy, vz, w, r;
                ASSERT_TRUE(in >> species >> x >> y >> z >> vx >> vy >> vz >> w >> r) << line;
                EXPECT_EQ(species, s.species[s.species_of[i]].name);
                EXPECT_LE(std::abs(x - s.position[i].x), rel * std::abs(s.position[i].x)) << line;
                EXPECT_LE(std::abs(y - s.position[i].y), rel * std::abs(s.position[i].y)) << line;
                EXPECT_LE(std::abs(vx - s.velocity[i].x), rel * std::abs(s.velocity[i].x)) << line;
                if (single) {
                    EXPECT_EQ(static_cast<float>(x), static_cast<float>(s.position[i].x)) << line;
                    EXPECT_EQ(static_cast<float>(vy), static_cast<float>(s.velocity[i].y)) << line;
                }
                EXPECT_EQ(z, 0.0);
                EXPECT_EQ(w, 0.0) << "smooth disks";
                EXPECT_EQ(r, 0.5 * s.species[s.species_of[i]].diameter);
            }
        }
        std::string rest;
        EXPECT_FALSE(std::getline(xyz, rest)) << "nothing after the last frame";
    }
}
