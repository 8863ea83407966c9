#pragma once
// Thin, typed wrappers over the HDF5 C API for the trajectory writer and reader: owning handles
// (closed once, by the right H5?close), attributes of strings / integers / doubles, and datasets
// with an unlimited first (frame) dimension that grow one row at a time.
//
// Every failure becomes a TrajectoryError naming what was being done; HDF5's own error stack
// printing is switched off (quiet_hdf5_errors), since a damaged file is reported by the reader in
// one line, not by a page of HDF5 traceback.

#include <hdf5.h>

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace vg::app::h5 {

struct TrajectoryError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// Turns off HDF5's automatic printing of its error stack (for the whole process, idempotent).
void quiet_hdf5_errors();

class Handle {
  public:
    using Closer = herr_t (*)(hid_t);
    Handle() = default;
    Handle(hid_t id, Closer closer) : id_(id), close_(closer) {}
    ~Handle() { reset(); }
    Handle(Handle&& o) noexcept : id_(o.id_), close_(o.close_) { o.id_ = -1; }
    Handle& operator=(Handle&& o) noexcept {
        if (this != &o) {
            reset();
            id_ = o.id_;
            close_ = o.close_;
            o.id_ = -1;
        }
        return *this;
    }
    Handle(const Handle&) = delete;
    Handle& operator=(const Handle&) = delete;

    hid_t get() const { return id_; }
    bool valid() const { return id_ >= 0; }
    // Closes now; false if HDF5 reported an error (a file's last flush failed, say).
    bool close() {
        const bool ok = id_ < 0 || close_(id_) >= 0;
        id_ = -1;
        return ok;
    }

  private:
    void reset() {
        if (id_ >= 0) close_(id_);
        id_ = -1;
    }
    hid_t id_ = -1;
    Closer close_ = nullptr;
};

// Throws TrajectoryError(what) when an HDF5 call failed (negative id or status).
hid_t check(hid_t id, const std::string& what);
void check_status(herr_t status, const std::string& what);

Handle create_group(hid_t parent, const std::string& name);
Handle open_group(hid_t parent, const std::string& path);    // TrajectoryError "no group PATH"
Handle open_dataset(hid_t parent, const std::string& path);  // TrajectoryError "no dataset PATH"
bool exists(hid_t parent, const std::string& path);          // every link on the path exists

// Attributes. Strings are fixed-length, NUL-padded ASCII, as H5MD asks for its metadata.
void write_attribute(hid_t obj, const std::string& name, const std::string& value);
void write_attribute(hid_t obj, const std::string& name, const std::vector<std::string>& values);
void write_attribute(hid_t obj, const std::string& name, const std::vector<std::int32_t>& values,
                     bool scalar = false);
void write_attribute(hid_t obj, const std::string& name, const std::vector<double>& values);
std::string read_string_attribute(hid_t obj, const std::string& name);
std::vector<std::string> read_strings_attribute(hid_t obj, const std::string& name);
std::vector<std::int64_t> read_integer_attribute(hid_t obj, const std::string& name);
std::vector<double> read_double_attribute(hid_t obj, const std::string& name);

// A time-independent dataset written once.
void write_dataset(hid_t parent, const std::string& name, const std::vector<double>& values);
void write_dataset(hid_t parent, const std::string& name, const std::vector<std::int32_t>& values);
// A dataset holding one string (the run file's JSON, say), any length.
void write_text_dataset(hid_t parent, const std::string& name, const std::string& text);
std::string read_text_dataset(hid_t parent, const std::string& name);

// The shape of a dataset: its current dimensions.
std::vector<hsize_t> extent(hid_t dataset);
// Bytes per value of a float dataset (4: single, 8: double); 0 if its type is not a float.
std::size_t float_size(hid_t dataset);

// A dataset of shape [0][row...] growing along the first dimension, chunked `chunk_rows` rows at a
// time (no filter: the trajectory's own frame checksums catch damage, frame_checksum.hpp).
Handle create_series(hid_t parent, const std::string& name, hid_t file_type, const std::vector<hsize_t>& row,
                     hsize_t chunk_rows);

// Grows `dataset` to `first + count` rows and writes rows [first, first + count) from `data`.
void append_rows(hid_t dataset, hsize_t first, hsize_t count, hid_t mem_type, const void* data);
// Reads row `frame` into `data`; false if HDF5 cannot (a chunk missing or failing its checksum).
bool read_row(hid_t dataset, hsize_t frame, hid_t mem_type, void* data);
// Reads rows [first, first + count) of a 1-D dataset; false if HDF5 cannot.
bool read_rows(hid_t dataset, hsize_t first, hsize_t count, hid_t mem_type, void* data);

}  // namespace vg::app::h5
