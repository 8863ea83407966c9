// The one atomic writer (fileio/): a reader, or a run killed or failing part-way, sees the complete
// earlier file or the complete new one, never a mixture, and no temporary is left behind.
#include "fileio/atomic_file.hpp"

#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "tests/support/scratch_dir.hpp"

namespace fs = std::filesystem;
using vg::fileio::AtomicFile;
using vg::fileio::write_file_atomic;

namespace {

std::string contents(const fs::path& file) {
    std::ifstream in(file);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

int entries(const fs::path& dir) {
    int n = 0;
    for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++n;
    return n;
}

// Files may grow to `bytes` only while this lives (RLIMIT_FSIZE; SIGXFSZ ignored, so a write beyond
// fails with EFBIG instead of killing the test): a disk that fills up part-way through a write.
class FileSizeLimit {
  public:
    explicit FileSizeLimit(rlim_t bytes) {
        ::getrlimit(RLIMIT_FSIZE, &old_);
        old_handler_ = std::signal(SIGXFSZ, SIG_IGN);
        rlimit limit = old_;
        limit.rlim_cur = bytes;
        ::setrlimit(RLIMIT_FSIZE, &limit);
    }
    ~FileSizeLimit() {
        ::setrlimit(RLIMIT_FSIZE, &old_);
        std::signal(SIGXFSZ, old_handler_);
    }
    FileSizeLimit(const FileSizeLimit&) = delete;
    FileSizeLimit& operator=(const FileSizeLimit&) = delete;

  private:
    rlimit old_{};
    void (*old_handler_)(int) = nullptr;
};

}  // namespace

TEST(AtomicFile, AtomicWriteLeavesOnlyTheFinalFile) {
    const fs::path dir = vg::testing::scratch_dir();
    write_file_atomic((dir / "a.txt").string(), "first");
    write_file_atomic((dir / "a.txt").string(), "second");
    EXPECT_EQ(contents(dir / "a.txt"), "second");
    int files = 0;
    for (const auto& e : fs::directory_iterator(dir)) files += e.is_regular_file() ? 1 : 0;
    EXPECT_EQ(files, 1) << "no temporary left behind";
    fs::remove_all(dir);
}

// A write that fails part-way (the file size limit reached after 3 of 6 bytes, as on a full disk)
// must leave the earlier file as it was: the text goes to a temporary first, renamed only when
// complete. A plain write to the final name would have left "sec" there.
TEST(AtomicFile, AFailedWriteLeavesTheEarlierFileIntact) {
    const fs::path dir = vg::testing::scratch_dir();
    const fs::path file = dir / "a.txt";
    write_file_atomic(file.string(), "first");
    {
        const FileSizeLimit limit(3);
        EXPECT_THROW(write_file_atomic(file.string(), "second"), std::runtime_error);
    }
    EXPECT_EQ(contents(file), "first");
    EXPECT_EQ(entries(dir), 1) << "the temporary of the failed write is removed";
    // A final name that cannot be replaced (a folder) fails too, leaving no temporary behind.
    fs::create_directories(dir / "b.txt" / "inside");
    EXPECT_THROW(write_file_atomic((dir / "b.txt").string(), "x"), std::runtime_error);
    EXPECT_EQ(entries(dir), 2) << "a.txt and the folder b.txt only";
    fs::remove_all(dir);
}

// O_EXCL: a temporary is never another writer's file. Whatever holds the first temporary name (here
// a file of someone else's) is left alone, and two writers of one path get two temporaries.
TEST(AtomicFile, TemporariesAreNeverAnotherWritersFile) {
    const fs::path dir = vg::testing::scratch_dir();
    const std::string path = (dir / "a.txt").string();
    std::string first;
    {
        const AtomicFile probe(path);
        first = probe.temporary();
    }
    EXPECT_FALSE(fs::exists(first)) << "an uncommitted file removes its temporary";
    std::ofstream(first) << "someone else's";
    const AtomicFile one(path), two(path);
    EXPECT_NE(one.temporary(), first);
    EXPECT_NE(two.temporary(), first);
    EXPECT_NE(one.temporary(), two.temporary());
    EXPECT_EQ(fs::path(one.temporary()).parent_path(), dir) << "beside the final name: rename is atomic";
    EXPECT_EQ(contents(first), "someone else's");
    fs::remove_all(dir);
}

// An interrupted writer (destroyed before commit) leaves the earlier file and no temporary.
TEST(AtomicFile, AnUncommittedFileLeavesTheEarlierOne) {
    const fs::path dir = vg::testing::scratch_dir();
    const fs::path file = dir / "a.txt";
    write_file_atomic(file.string(), "first");
    {
        const AtomicFile pending(file.string());
        std::ofstream(pending.temporary()) << "half of the sec";
    }
    EXPECT_EQ(contents(file), "first");
    EXPECT_EQ(entries(dir), 1);
    fs::remove_all(dir);
}

// Files get 0666 under the umask, as fopen would give them (mkstemp's 0600 once survived the rename).
TEST(AtomicFile, WrittenFilesHonourTheUmask) {
    const fs::path dir = vg::testing::scratch_dir();
    const mode_t old = ::umask(022);
    write_file_atomic((dir / "a.txt").string(), "x");
    ::umask(old);
    struct stat st {};
    ASSERT_EQ(::stat((dir / "a.txt").c_str(), &st), 0);
    EXPECT_EQ(st.st_mode & 0777, 0644u);
    fs::remove_all(dir);
}

TEST(AtomicFile, AMissingFolderIsAnErrorNamingThePath) {
    try {
        write_file_atomic("/nonexistent-folder/a.txt", "x");
        FAIL() << "expected an error";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("/nonexistent-folder/a.txt"), std::string::npos) << e.what();
    }
}
