#include "app/render/staged_folder.hpp"

#include <unistd.h>

#include <stdexcept>
#include <string>
#include <system_error>

#include "app/cli_errors.hpp"

namespace vg::app {

namespace fs = std::filesystem;

namespace {
// ".<name>.<what>-<pid>" beside `dir`.
fs::path beside(const fs::path& dir, const char* what) {
    std::string name(1, '.');
    name.append(dir.filename().string())
        .append(".")
        .append(what)
        .append("-")
        .append(std::to_string(::getpid()));
    return dir.parent_path() / name;
}
}  // namespace

StagedFolder::StagedFolder(fs::path final_dir)
    : final_(std::move(final_dir)), staging_(beside(final_, "tmp")) {
    std::error_code ec;
    fs::remove_all(staging_, ec);
    fs::create_directories(staging_, ec);
    if (ec) throw UsageError("cannot create the frames folder " + staging_.string() + ": " + ec.message());
}

StagedFolder::~StagedFolder() {
    std::error_code ec;
    if (!committed_) fs::remove_all(staging_, ec);
}

void StagedFolder::commit() {
    std::error_code ec;
    const fs::path old = beside(final_, "old");
    const bool had_old = fs::exists(final_);
    if (had_old) fs::rename(final_, old, ec);
    if (!ec) fs::rename(staging_, final_, ec);
    if (ec) {
        const std::string reason = ec.message();
        if (had_old && !fs::exists(final_)) fs::rename(old, final_, ec);  // put the earlier frames back
        throw std::runtime_error("cannot move the new frames into " + final_.string() + ": " + reason);
    }
    committed_ = true;
    fs::remove_all(old, ec);
}

}  // namespace vg::app
