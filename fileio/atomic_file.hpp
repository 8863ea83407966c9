#pragma once
// Atomic output, the one way every file the program writes reaches the disk: the bytes go to a
// temporary name in the same folder, created with O_EXCL so no other writer (thread or process)
// holds it, and are renamed onto the final name when complete. A killed or failed writer leaves the
// old file (or none), never a half-written one. Files get mode 0666 under the umask, as fopen gives.
//
//   vg::fileio::AtomicFile file(path);          // creates "<dir>/.<name>.tmp-<pid>-<k>"
//   write into file.temporary() (fopen, avio_open, ...), close it
//   file.commit();                               // rename onto `path`; the destructor otherwise removes it

#include <string>
#include <string_view>

namespace vg::fileio {

// A new empty file "<dir>/.<name>.tmp-<pid>-<k>" beside `path`, no other writer's (O_EXCL); throws
// std::runtime_error saying so when the folder is missing or not writable.
std::string temporary_name_for(const std::string& path);

// Renames `temporary` onto `path`; on failure removes `temporary` and throws std::runtime_error
// naming both.
void commit_file(const std::string& temporary, const std::string& path);

// A file being written under a temporary name (temporary_name_for) until commit() renames it onto
// its final path. Destroyed uncommitted (an error, an interruption), it removes the temporary.
class AtomicFile {
  public:
    explicit AtomicFile(std::string path);  // throws std::runtime_error (see temporary_name_for)
    ~AtomicFile();
    AtomicFile(const AtomicFile&) = delete;
    AtomicFile& operator=(const AtomicFile&) = delete;

    const std::string& path() const { return path_; }
    const std::string& temporary() const { return temporary_; }
    // Renames the temporary onto path(); throws std::runtime_error (the temporary is then removed).
    void commit();
    bool committed() const { return committed_; }

  private:
    std::string path_, temporary_;
    bool committed_ = false;
};

// Writes `bytes` to `path` atomically. Throws std::runtime_error naming the path on failure, leaving
// an earlier file at `path` as it was.
void write_file_atomic(const std::string& path, std::string_view bytes);

}  // namespace vg::fileio
