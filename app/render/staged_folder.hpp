#pragma once
// A folder written under a staging name and swapped in when complete: `vibrogas render` writes
// DIR/frames as a fresh folder beside it, so a failed or interrupted render leaves the frames of the
// last complete one, never a mix, and a shorter render leaves no stale frames behind.

#include <filesystem>

namespace vg::app {

class StagedFolder {
  public:
    // Creates the empty staging folder ".<name>.tmp-<pid>" beside `final_dir`; UsageError if it cannot.
    explicit StagedFolder(std::filesystem::path final_dir);
    // Removes the staging folder unless it was committed.
    ~StagedFolder();
    StagedFolder(const StagedFolder&) = delete;
    StagedFolder& operator=(const StagedFolder&) = delete;

    const std::filesystem::path& path() const { return staging_; }

    // Moves the staging folder onto the final name (an earlier folder there is replaced, or put
    // back if the move fails); throws std::runtime_error with the reason.
    void commit();

  private:
    std::filesystem::path final_, staging_;
    bool committed_ = false;
};

}  // namespace vg::app
