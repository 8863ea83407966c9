// `vibrogas resume DIR` as a process: a run stopped anywhere (during equilibration, just after
// averaging began, mid-averaging, by SIGTERM, killed after a periodic checkpoint) and resumed gives
// the same bits in profiles.csv, summary.json, distributions/*.csv and every trajectory frame as
// the run never stopped; a checkpoint with a flipped byte, cut short, of another run or of another
// build is refused by name with exit status 2.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fcntl.h>
#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "app/checkpoint/checkpoint_file.hpp"
#include "app/trajectory/trajectory_reader.hpp"
#include "tests/support/scratch_dir.hpp"
#include "tests/support/subprocess.hpp"

namespace fs = std::filesystem;

namespace {

using vg::testing::slurp;

using vg::testing::Child;
using vg::testing::Logs;

// Runs the binary with `args` to its end, stdout and stderr to `log`; its exit code.
constexpr auto run = vg::testing::run_to_end;

// About half a second of work: equilibration capped at t = 1000 (windows of 100), averaging 400.
fs::path run_file(const fs::path& dir, double average_time = 400.0, int seed = 5) {
    const fs::path p = dir / ("r" + std::to_string(seed) + ".toml");
    std::ofstream(p) << "seed = " << seed
                     << "\n[particles]\nn = 200\n[steady]\nwindow_time = 100.0\ntolerance = 0.1\n"
                        "max_time = 1000.0\n[average]\ntime = "
                     << average_time
                     << "\nblocks = 4\n[observables]\nbins = 10\n[output]\nprogress = \"none\"\n";
    return p;
}

// Every result file of two run folders, byte for byte, and every trajectory frame bit for bit.
void expect_same_results(const fs::path& a, const fs::path& b) {
    std::vector<fs::path> files = {"profiles.csv", "summary.json"};
    for (const auto& e : fs::directory_iterator(a / "distributions"))
        files.push_back(fs::path("distributions") / e.path().filename());
    ASSERT_GT(files.size(), 5u);
    for (const auto& f : files) {
        ASSERT_TRUE(fs::exists(b / f)) << b / f;
        EXPECT_TRUE(slurp(a / f) == slurp(b / f)) << f << " differs between " << a << " and " << b;
    }
    if (!fs::exists(a / "trajectory.h5")) return;
    const vg::app::TrajectoryReader ta(a / "trajectory.h5"), tb(b / "trajectory.h5");
    ASSERT_EQ(ta.frames(), tb.frames());
    ASSERT_GT(ta.frames(), 10u);
    EXPECT_TRUE(tb.warnings().empty());
    for (std::uint64_t k = 0; k < ta.frames(); ++k) {
        const vg::Snapshot fa = ta.frame(k), fb = tb.frame(k);
        ASSERT_EQ(fa.time, fb.time) << "frame " << k;
        ASSERT_EQ(fa.counters.collisions, fb.counters.collisions) << "frame " << k;
        ASSERT_EQ(std::memcmp(fa.position.data(), fb.position.data(), fa.position.size() * sizeof(vg::Vec2)),
                  0)
            << "frame " << k;
        ASSERT_EQ(std::memcmp(fa.velocity.data(), fb.velocity.data(), fa.velocity.size() * sizeof(vg::Vec2)),
                  0)
            << "frame " << k;
        ASSERT_EQ(fa.omega, fb.omega) << "frame " << k;
    }
}

double averaging_began(const fs::path& dir) {
    return nlohmann::json::parse(slurp(dir / "run.json"))["averaging"]["began_at_time"].get<double>();
}

class Resume : public ::testing::Test {
  protected:
    void SetUp() override {
        dir_ = vg::testing::scratch_dir();
        rf_ = run_file(dir_).string();
        ASSERT_EQ(run({"run", rf_, "--out", ref().string(), "--trajectory-every", "20"}, dir_ / "ref.log"), 0)
            << slurp(dir_ / "ref.log");
    }
    fs::path ref() const { return dir_ / "uninterrupted"; }
    // Stops a run at simulated time t (--stop-at: the stop a signal makes, at a reproducible time),
    // then resumes it, and compares it with the run never stopped.
    void stop_at_then_resume(double t, const std::string& name) {
        const fs::path out = dir_ / name;
        ASSERT_EQ(run({"run", rf_, "--out", out.string(), "--trajectory-every", "20", "--stop-at",
                       std::to_string(t)},
                      dir_ / (name + ".log")),
                  3)
            << slurp(dir_ / (name + ".log"));
        ASSERT_TRUE(fs::exists(out / "checkpoint.vgck"));
        EXPECT_FALSE(nlohmann::json::parse(slurp(out / "run.json")).value("complete", true));
        ASSERT_EQ(run({"resume", out.string()}, dir_ / (name + "_resume.log")), 0)
            << slurp(dir_ / (name + "_resume.log"));
        EXPECT_FALSE(fs::exists(out / "checkpoint.vgck")) << "a complete run leaves no checkpoint";
        EXPECT_TRUE(nlohmann::json::parse(slurp(out / "run.json")).value("complete", false));
        expect_same_results(ref(), out);
    }
    fs::path dir_;
    std::string rf_;
};

TEST_F(Resume, StoppedDuringEquilibrationGivesTheUninterruptedBits) {
    stop_at_then_resume(0.5 * averaging_began(ref()), "equilibration");
}

TEST_F(Resume, StoppedJustAfterAveragingBeganGivesTheUninterruptedBits) {
    // Within the first sample interval of the averaging (about 1.7 time units here).
    stop_at_then_resume(averaging_began(ref()) + 0.3, "averaging_start");
}

TEST_F(Resume, StoppedMidAveragingGivesTheUninterruptedBits) {
    stop_at_then_resume(averaging_began(ref()) + 201.0, "mid_averaging");
}

TEST_F(Resume, StoppedTwiceAndResumedTwiceGivesTheUninterruptedBits) {
    const fs::path out = dir_ / "twice";
    const double t0 = averaging_began(ref());
    ASSERT_EQ(run({"run", rf_, "--out", out.string(), "--trajectory-every", "20", "--stop-at", "333.3"},
                  dir_ / "twice1.log"),
              3);
    ASSERT_EQ(run({"resume", out.string(), "--stop-at", std::to_string(t0 + 100.5)}, dir_ / "twice2.log"), 3)
        << slurp(dir_ / "twice2.log");
    ASSERT_EQ(run({"resume", out.string()}, dir_ / "twice3.log"), 0) << slurp(dir_ / "twice3.log");
    expect_same_results(ref(), out);
    EXPECT_EQ(nlohmann::json::parse(slurp(out / "run.json"))["resumed"].size(), 2u);
}

TEST_F(Resume, KilledAfterAPeriodicCheckpointResumesFromItWithTheUninterruptedBits) {
    // SIGKILL writes nothing: the last periodic checkpoint is what is left, and the trajectory has
    // frames beyond it, which the resumed run cuts and writes again.
    const fs::path out = dir_ / "killed";
    Child child({"run", rf_, "--out", out.string(), "--trajectory-every", "20", "--checkpoint-every", "150",
                 "--set", "average.time=4000"},
                (dir_ / "killed.log").string(), Logs::Combined);
    // The run writes into its staging folder beside DIR (app/output_set.hpp) until it publishes.
    const fs::path staged = dir_ / (".killed.tmp-" + std::to_string(child.pid())) / "checkpoint.vgck";
    const auto t0 = std::chrono::steady_clock::now();
    while (!fs::exists(staged) && std::chrono::steady_clock::now() - t0 < std::chrono::seconds(60))
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    child.signal(SIGKILL);
    child.wait();
    ASSERT_TRUE(fs::exists(staged));
    ASSERT_FALSE(fs::exists(out / "summary.json")) << "the run was too short to be killed in the middle";
    // resume finds the killed run's checkpoint: the staging folder is kept as DIR/incomplete/.
    ASSERT_EQ(run({"resume", out.string()}, dir_ / "killed_resume.log"), 0)
        << slurp(dir_ / "killed_resume.log");
    EXPECT_FALSE(fs::exists(staged.parent_path())) << "the killed run's staging folder is left";
    EXPECT_FALSE(fs::exists(out / "incomplete")) << "the complete run replaces the stopped one";
    const fs::path full = dir_ / "full";
    ASSERT_EQ(
        run({"run", rf_, "--out", full.string(), "--trajectory-every", "20", "--set", "average.time=4000"},
            dir_ / "full.log"),
        0);
    expect_same_results(full, out);
}

TEST_F(Resume, StoppedOverACompleteRunWaitsBesideItAndResumingReplacesIt) {
    // A stopped rerun over a complete run goes to DIR/incomplete/ (the complete files stay byte
    // for byte); `resume DIR` continues it from there and, complete, replaces the set.
    const fs::path out = dir_ / "rerun";
    ASSERT_EQ(run({"run", rf_, "--out", out.string(), "--seed", "9"}, dir_ / "rerun0.log"), 0);
    const std::string old_profiles = slurp(out / "profiles.csv");
    ASSERT_EQ(run({"run", rf_, "--out", out.string(), "--trajectory-every", "20", "--stop-at",
                   std::to_string(averaging_began(ref()) + 150.0)},
                  dir_ / "rerun1.log"),
              3)
        << slurp(dir_ / "rerun1.log");
    ASSERT_TRUE(fs::exists(out / "incomplete" / "checkpoint.vgck"));
    EXPECT_FALSE(fs::exists(out / "checkpoint.vgck"));
    EXPECT_TRUE(slurp(out / "profiles.csv") == old_profiles) << "the complete run's files changed";
    ASSERT_EQ(run({"resume", out.string()}, dir_ / "rerun2.log"), 0) << slurp(dir_ / "rerun2.log");
    EXPECT_FALSE(fs::exists(out / "incomplete"));
    EXPECT_FALSE(fs::exists(out / "checkpoint.vgck"));
    expect_same_results(ref(), out);
}

TEST(ResumeSignal, StoppedBySigtermWritesACheckpointAndResumesToTheUninterruptedBits) {
    const fs::path dir = vg::testing::scratch_dir();
    const std::string rf = run_file(dir, 8000.0).string();
    const fs::path out = dir / "sigterm";
    Child child({"run", rf, "--out", out.string(), "--trajectory-every", "20"},
                (dir / "sigterm.log").string(), Logs::Combined);
    const auto t0 = std::chrono::steady_clock::now();
    // Written first, into the staging folder beside DIR (app/output_set.hpp).
    const fs::path started = dir / (".sigterm.tmp-" + std::to_string(child.pid())) / "run.json";
    while (!fs::exists(started) && std::chrono::steady_clock::now() - t0 < std::chrono::seconds(60))
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
    std::this_thread::sleep_for(std::chrono::milliseconds(400));
    child.signal(SIGTERM);
    ASSERT_EQ(child.wait(), 128 + SIGTERM) << slurp(dir / "sigterm.log");
    ASSERT_TRUE(fs::exists(out / "checkpoint.vgck")) << slurp(dir / "sigterm.log");
    EXPECT_NE(slurp(dir / "sigterm.log").find("vibrogas resume " + out.string()), std::string::npos);
    ASSERT_EQ(run({"resume", out.string()}, dir / "resume.log"), 0) << slurp(dir / "resume.log");
    const fs::path full = dir / "full";
    ASSERT_EQ(run({"run", rf, "--out", full.string(), "--trajectory-every", "20"}, dir / "full.log"), 0);
    expect_same_results(full, out);
}

// --- one command at a time per folder (app/folder_lock.hpp)

// Waits until DIR/.vibrogas.lock names `command` of process `pid` (the lock is taken before that
// note is written); false after 60 s.
bool lock_names(const fs::path& dir, const std::string& command, pid_t pid) {
    const std::string note = "vibrogas " + command + " (pid " + std::to_string(pid) + ")";
    const auto t0 = std::chrono::steady_clock::now();
    while (slurp(dir / ".vibrogas.lock").find(note) == std::string::npos) {
        if (std::chrono::steady_clock::now() - t0 > std::chrono::seconds(60)) return false;
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    return true;
}

TEST(ResumeLock, ASecondResumeOrRunIntoAFolderBeingResumedIsRefusedNamingTheResume) {
    const fs::path dir = vg::testing::scratch_dir();
    const std::string rf = run_file(dir, 20000.0).string();  // seconds of averaging left to resume
    const fs::path out = dir / "stopped";
    ASSERT_EQ(run({"run", rf, "--out", out.string(), "--stop-at", "300"}, dir / "stop.log"), 3)
        << slurp(dir / "stop.log");
    Child resume({"resume", out.string()}, (dir / "resume.log").string(), Logs::Combined);
    ASSERT_TRUE(lock_names(out, "resume", resume.pid())) << resume.log();
    const std::string holder = "is in use by vibrogas resume (pid " + std::to_string(resume.pid()) + ")";
    for (const auto& [args, log] :
         {std::pair{std::vector<std::string>{"resume", out.string()}, dir / "second_resume.log"},
          std::pair{std::vector<std::string>{"run", rf, "--out", out.string()}, dir / "second_run.log"}}) {
        EXPECT_EQ(run(args, log), 2) << slurp(log);
        const std::string message = slurp(log);
        EXPECT_NE(message.find(holder), std::string::npos) << message;
        EXPECT_EQ(std::count(message.begin(), message.end(), '\n'), 1) << message;
    }
    EXPECT_FALSE(resume.done()) << "the refused commands left the resume running: " << resume.log();
    // Stopped again (a checkpoint), it is resumed once more: the lock went with the process.
    resume.signal(SIGTERM);
    EXPECT_EQ(resume.wait(), 128 + SIGTERM) << resume.log();
    Child again({"resume", out.string()}, (dir / "again.log").string(), Logs::Combined);
    EXPECT_TRUE(lock_names(out, "resume", again.pid())) << again.log();
    again.signal(SIGTERM);
    EXPECT_EQ(again.wait(), 128 + SIGTERM) << again.log();
}

TEST(ResumeLock, AResumeIntoAFolderARunIsWritingIsRefusedNamingTheRun) {
    const fs::path dir = vg::testing::scratch_dir();
    const std::string rf = run_file(dir, 20000.0).string();
    const fs::path out = dir / "running";
    Child running({"run", rf, "--out", out.string()}, (dir / "run.log").string(), Logs::Combined);
    ASSERT_TRUE(lock_names(out, "run", running.pid())) << running.log();
    EXPECT_EQ(run({"resume", out.string()}, dir / "resume.log"), 2) << slurp(dir / "resume.log");
    EXPECT_NE(slurp(dir / "resume.log")
                  .find("is in use by vibrogas run (pid " + std::to_string(running.pid()) + ")"),
              std::string::npos)
        << slurp(dir / "resume.log");
    EXPECT_FALSE(running.done()) << running.log();
}

// --- refusals

class ResumeRefuses : public ::testing::Test {
  protected:
    void SetUp() override {
        dir_ = vg::testing::scratch_dir();
        for (int seed : {5, 6}) {
            const fs::path out = dir_ / ("stopped" + std::to_string(seed));
            ASSERT_EQ(
                run({"run", run_file(dir_, 400.0, seed).string(), "--out", out.string(), "--stop-at", "300"},
                    dir_ / "stop.log"),
                3);
        }
        file_ = dir_ / "stopped5" / "checkpoint.vgck";
        bytes_ = slurp(file_);
    }
    // Resumes stopped5 with its checkpoint replaced by `bytes`: exit status and the one message line.
    std::pair<int, std::string> resume_with(const std::string& bytes, std::vector<std::string> extra = {}) {
        std::ofstream(file_, std::ios::binary | std::ios::trunc) << bytes;
        std::vector<std::string> args = {"resume", (dir_ / "stopped5").string()};
        args.insert(args.end(), extra.begin(), extra.end());
        const int rc = run(args, dir_ / "resume.log");
        return {rc, slurp(dir_ / "resume.log")};
    }
    fs::path dir_, file_;
    std::string bytes_;
};

TEST_F(ResumeRefuses, ACheckpointWithOneFlippedByteAsCorrupt) {
    for (std::size_t at : {std::size_t{20}, bytes_.size() / 2, bytes_.size() - 3}) {
        std::string b = bytes_;
        b[at] = static_cast<char>(b[at] ^ 0x10);
        const auto [rc, log] = resume_with(b);
        EXPECT_EQ(rc, 2) << log;
        EXPECT_NE(log.find("checkpoint.vgck: corrupt"), std::string::npos) << "byte " << at << ": " << log;
    }
}

TEST_F(ResumeRefuses, ATruncatedCheckpointAsTruncated) {
    for (std::size_t keep : {std::size_t{12}, bytes_.size() / 3, bytes_.size() - 1}) {
        const auto [rc, log] = resume_with(bytes_.substr(0, keep));
        EXPECT_EQ(rc, 2) << log;
        EXPECT_NE(log.find("truncated"), std::string::npos) << keep << " bytes: " << log;
    }
}

TEST_F(ResumeRefuses, ACheckpointOfAnotherRunFileAsAnotherRun) {
    const auto [rc, log] = resume_with(slurp(dir_ / "stopped6" / "checkpoint.vgck"));
    EXPECT_EQ(rc, 2) << log;
    EXPECT_NE(log.find("belongs to another run than"), std::string::npos) << log;
    EXPECT_NE(log.find("/seed"), std::string::npos) << "names the first difference: " << log;
}

TEST_F(ResumeRefuses, ACheckpointOfAnotherBuildUnlessAllowedThenWarns) {
    vg::app::Checkpoint c =
        vg::app::decode_checkpoint(std::vector<std::uint8_t>(bytes_.begin(), bytes_.end()), "test");
    c.meta.revision = "0123456789ab";
    const vg::ByteReader state = c.state();
    std::vector<std::uint8_t> rest(c.payload.begin() + static_cast<std::ptrdiff_t>(c.state_offset),
                                   c.payload.end());
    (void)state;
    const std::vector<std::uint8_t> other = vg::app::encode_checkpoint(c.meta, rest);
    const std::string other_bytes(other.begin(), other.end());
    {
        const auto [rc, log] = resume_with(other_bytes);
        EXPECT_EQ(rc, 2) << log;
        EXPECT_NE(log.find("written by vibrogas"), std::string::npos) << log;
        EXPECT_NE(log.find("--allow-other-build"), std::string::npos) << log;
    }
    const auto [rc, log] = resume_with(other_bytes, {"--allow-other-build"});
    EXPECT_EQ(rc, 0) << log;
    EXPECT_NE(log.find("warning"), std::string::npos) << log;
    EXPECT_NE(log.find("may differ in the last bits"), std::string::npos) << log;
}

TEST(ResumeRefusesFolder, AFolderWithoutACheckpointSaysSo) {
    const fs::path dir = vg::testing::scratch_dir();
    const int rc = run({"resume", dir.string()}, dir / "log");
    EXPECT_EQ(rc, 2);
    EXPECT_NE(slurp(dir / "log").find("no checkpoint there"), std::string::npos) << slurp(dir / "log");
}

}  // namespace
