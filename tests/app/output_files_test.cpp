// Output files: atomic writes and the CSV layout other tools read.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "app/cli_errors.hpp"
#include "app/output_files.hpp"
#include "tests/scratch_dir.hpp"

namespace fs = std::filesystem;

TEST(OutputFiles, AtomicWriteLeavesOnlyTheFinalFile) {
    const fs::path dir = vg::testing::scratch_dir();
    vg::app::prepare_output_dir(dir.string());
    vg::app::write_file_atomic((dir / "a.txt").string(), "first");
    vg::app::write_file_atomic((dir / "a.txt").string(), "second");
    std::ifstream in(dir / "a.txt");
    std::stringstream s;
    s << in.rdbuf();
    EXPECT_EQ(s.str(), "second");
    int files = 0;
    for (const auto& e : fs::directory_iterator(dir)) files += e.is_regular_file() ? 1 : 0;
    EXPECT_EQ(files, 1) << "no temporary left behind";
    fs::remove_all(dir);
}

// A write that fails part-way must leave the earlier file as it was: the text goes to a temporary
// ".<name>.tmp.<pid>" first, renamed only when complete. A folder in the temporary's place makes
// the write fail; a plain write to the final name would have replaced "first".
TEST(OutputFiles, AFailedWriteLeavesTheEarlierFileIntact) {
    const fs::path dir = vg::testing::scratch_dir();
    const fs::path file = dir / "a.txt";
    vg::app::write_file_atomic(file.string(), "first");
    fs::create_directories(dir / (".a.txt.tmp." + std::to_string(::getpid())) / "blocker");
    EXPECT_THROW(vg::app::write_file_atomic(file.string(), "second"), std::runtime_error);
    std::ifstream in(file);
    std::stringstream s;
    s << in.rdbuf();
    EXPECT_EQ(s.str(), "first");
    // A final name that cannot be replaced (a folder) fails too, leaving no temporary behind.
    fs::remove_all(dir / (".a.txt.tmp." + std::to_string(::getpid())));
    fs::create_directories(dir / "b.txt" / "inside");
    EXPECT_THROW(vg::app::write_file_atomic((dir / "b.txt").string(), "x"), std::runtime_error);
    EXPECT_FALSE(fs::exists(dir / (".b.txt.tmp." + std::to_string(::getpid()))));
    fs::remove_all(dir);
}

TEST(OutputFiles, UnwritableFolderIsAUsageError) {
    EXPECT_THROW(vg::app::prepare_output_dir("/proc/vibrogas_cannot_be_here"), vg::app::UsageError);
}

// A file named "distributions" in the way was found only after the whole simulation.
TEST(OutputFiles, BlockedDistributionsFolderIsAUsageErrorBeforeTheRun) {
    const fs::path dir = vg::testing::scratch_dir();
    std::ofstream(dir / "distributions") << "in the way";
    try {
        vg::app::prepare_output_dir(dir.string());
        FAIL() << "expected a usage error";
    } catch (const vg::app::UsageError& e) {
        EXPECT_NE(std::string(e.what()).find("distributions"), std::string::npos) << e.what();
    }
    fs::remove_all(dir);
}

TEST(OutputFiles, ProfilesCsvHasNamedHeaderAndOneRowPerSlice) {
    vg::obs::Profiles p;
    p.y = {0.5, 1.5};
    p.columns = {{.name = "rho", .value = {1.0, 2.0}, .error = {0.1, 0.2}},
                 {.name = "T", .value = {3.0, std::nan("")}, .error = {0.3, 0.4}}};
    const std::string csv = vg::app::profiles_csv(p, {"note one"});
    EXPECT_EQ(csv, "# note one\ny,rho,rho_err,T,T_err\n0.5,1,0.1,3,0.3\n1.5,2,0.2,nan,0.4\n");
}
