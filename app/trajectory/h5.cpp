#include "app/trajectory/h5.hpp"

#include <algorithm>
#include <limits>
#include <sstream>

namespace vg::app::h5 {

namespace {

// An attribute or dataset larger than this is not one vibrogas wrote (and must not make a damaged
// file allocate gigabytes): 64 MiB of text, 2^24 numbers.
constexpr hsize_t kMaxTextBytes = hsize_t{1} << 26;
constexpr hsize_t kMaxAttributeValues = hsize_t{1} << 24;

Handle fixed_string_type(std::size_t length) {
    Handle t(check(H5Tcopy(H5T_C_S1), "string type"), H5Tclose);
    check_status(H5Tset_size(t.get(), std::max<std::size_t>(length, 1)), "string size");
    check_status(H5Tset_strpad(t.get(), H5T_STR_NULLPAD), "string padding");
    return t;
}

Handle open_attribute(hid_t obj, const std::string& name) {
    if (H5Aexists(obj, name.c_str()) <= 0) throw TrajectoryError("no attribute '" + name + "'");
    return Handle(check(H5Aopen(obj, name.c_str(), H5P_DEFAULT), "attribute '" + name + "'"), H5Aclose);
}

// The number of values in the attribute's dataspace (scalar = 1), bounded.
hsize_t attribute_count(hid_t attr, const std::string& name) {
    Handle space(check(H5Aget_space(attr), "attribute space"), H5Sclose);
    const hssize_t n = H5Sget_simple_extent_npoints(space.get());
    if (n < 0 || static_cast<hsize_t>(n) > kMaxAttributeValues)
        throw TrajectoryError("attribute '" + name + "' has an impossible size");
    return static_cast<hsize_t>(n);
}

void write_attribute_raw(hid_t obj, const std::string& name, hid_t file_type, hid_t mem_type,
                         const std::vector<hsize_t>& dims, const void* data) {
    const bool none = !dims.empty() && dims[0] == 0;  // an empty list: HDF5's null dataspace
    Handle space(check(none           ? H5Screate(H5S_NULL)
                       : dims.empty() ? H5Screate(H5S_SCALAR)
                                      : H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr),
                       "attribute space"),
                 H5Sclose);
    Handle attr(check(H5Acreate2(obj, name.c_str(), file_type, space.get(), H5P_DEFAULT, H5P_DEFAULT),
                      "creating attribute '" + name + "'"),
                H5Aclose);
    if (!none) check_status(H5Awrite(attr.get(), mem_type, data), "writing attribute '" + name + "'");
}

// Fixed-length strings of `size` bytes each, NUL-padded or not, into std::strings.
std::vector<std::string> split_fixed(const std::vector<char>& raw, std::size_t size, std::size_t count) {
    std::vector<std::string> out;
    for (std::size_t i = 0; i < count; ++i) {
        const char* p = raw.data() + i * size;
        out.emplace_back(p, std::find(p, p + size, '\0'));
    }
    return out;
}

std::vector<std::string> read_strings(hid_t attr, const std::string& name) {
    Handle type(check(H5Aget_type(attr), "attribute type"), H5Tclose);
    if (H5Tget_class(type.get()) != H5T_STRING)
        throw TrajectoryError("attribute '" + name + "' is not a string");
    const hsize_t count = attribute_count(attr, name);
    if (count == 0) return {};
    if (H5Tis_variable_str(type.get()) > 0) {
        // Variable-length strings (h5py's default): read as char* and free with HDF5's allocator.
        std::vector<char*> ptrs(count, nullptr);
        Handle mem = Handle(check(H5Tcopy(H5T_C_S1), "string type"), H5Tclose);
        check_status(H5Tset_size(mem.get(), H5T_VARIABLE), "string size");
        check_status(H5Aread(attr, mem.get(), ptrs.data()), "reading attribute '" + name + "'");
        std::vector<std::string> out;
        for (char* p : ptrs) {
            out.emplace_back(p ? p : "");
            if (p) H5free_memory(p);
        }
        return out;
    }
    const std::size_t size = H5Tget_size(type.get());
    if (size == 0 || size > kMaxTextBytes || count * size > kMaxTextBytes)
        throw TrajectoryError("attribute '" + name + "' has an impossible size");
    Handle mem = fixed_string_type(size);
    std::vector<char> raw(count * size + 1, '\0');
    check_status(H5Aread(attr, mem.get(), raw.data()), "reading attribute '" + name + "'");
    return split_fixed(raw, size, count);
}

std::vector<hsize_t> space_dims(hid_t space) {
    const int rank = H5Sget_simple_extent_ndims(space);
    if (rank < 0 || rank > 8) throw TrajectoryError("a dataset has an impossible rank");
    std::vector<hsize_t> dims(static_cast<std::size_t>(rank));
    if (rank > 0 && H5Sget_simple_extent_dims(space, dims.data(), nullptr) < 0)
        throw TrajectoryError("cannot read a dataset's shape");
    return dims;
}

}  // namespace

void quiet_hdf5_errors() {
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
}

hid_t check(hid_t id, const std::string& what) {
    if (id < 0) throw TrajectoryError("HDF5 failed: " + what);
    return id;
}

void check_status(herr_t status, const std::string& what) {
    if (status < 0) throw TrajectoryError("HDF5 failed: " + what);
}

Handle create_group(hid_t parent, const std::string& name) {
    return Handle(check(H5Gcreate2(parent, name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                        "creating group " + name),
                  H5Gclose);
}

bool exists(hid_t parent, const std::string& path) {
    // H5Lexists on "a/b" fails if "a" is missing: check every prefix.
    std::size_t pos = 0;
    while (true) {
        const std::size_t slash = path.find('/', pos);
        const std::string prefix = path.substr(0, slash);
        if (prefix.empty() || H5Lexists(parent, prefix.c_str(), H5P_DEFAULT) <= 0) return false;
        if (slash == std::string::npos) return true;
        pos = slash + 1;
    }
}

Handle open_group(hid_t parent, const std::string& path) {
    if (!exists(parent, path)) throw TrajectoryError("no group " + path);
    H5O_info_t info;
    if (H5Oget_info_by_name2(parent, path.c_str(), &info, H5O_INFO_BASIC, H5P_DEFAULT) < 0 ||
        info.type != H5O_TYPE_GROUP)
        throw TrajectoryError(path + " is not a group");
    return Handle(check(H5Gopen2(parent, path.c_str(), H5P_DEFAULT), "opening group " + path), H5Gclose);
}

Handle open_dataset(hid_t parent, const std::string& path) {
    if (!exists(parent, path)) throw TrajectoryError("no dataset " + path);
    H5O_info_t info;
    if (H5Oget_info_by_name2(parent, path.c_str(), &info, H5O_INFO_BASIC, H5P_DEFAULT) < 0 ||
        info.type != H5O_TYPE_DATASET)
        throw TrajectoryError(path + " is not a dataset");
    return Handle(check(H5Dopen2(parent, path.c_str(), H5P_DEFAULT), "opening dataset " + path), H5Dclose);
}

void write_attribute(hid_t obj, const std::string& name, const std::string& value) {
    Handle type = fixed_string_type(value.size());
    write_attribute_raw(obj, name, type.get(), type.get(), {}, value.empty() ? "" : value.data());
}

void write_attribute(hid_t obj, const std::string& name, const std::vector<std::string>& values) {
    std::size_t size = 1;
    for (const auto& v : values) size = std::max(size, v.size());
    std::vector<char> raw(values.size() * size, '\0');
    for (std::size_t i = 0; i < values.size(); ++i)
        std::copy(values[i].begin(), values[i].end(), &raw[i * size]);
    Handle type = fixed_string_type(size);
    write_attribute_raw(obj, name, type.get(), type.get(), {values.size()}, raw.data());
}

void write_attribute(hid_t obj, const std::string& name, const std::vector<std::int32_t>& values,
                     bool scalar) {
    std::vector<hsize_t> dims;
    if (!scalar || values.size() != 1) dims = {values.size()};
    write_attribute_raw(obj, name, H5T_STD_I32LE, H5T_NATIVE_INT32, dims, values.data());
}

void write_attribute(hid_t obj, const std::string& name, const std::vector<double>& values) {
    write_attribute_raw(obj, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, {values.size()}, values.data());
}

std::string read_string_attribute(hid_t obj, const std::string& name) {
    Handle attr = open_attribute(obj, name);
    const std::vector<std::string> v = read_strings(attr.get(), name);
    if (v.size() != 1) throw TrajectoryError("attribute '" + name + "' is not one string");
    return v.front();
}

std::vector<std::string> read_strings_attribute(hid_t obj, const std::string& name) {
    Handle attr = open_attribute(obj, name);
    return read_strings(attr.get(), name);
}

std::vector<std::int64_t> read_integer_attribute(hid_t obj, const std::string& name) {
    Handle attr = open_attribute(obj, name);
    Handle type(check(H5Aget_type(attr.get()), "attribute type"), H5Tclose);
    if (H5Tget_class(type.get()) != H5T_INTEGER)
        throw TrajectoryError("attribute '" + name + "' is not an integer");
    std::vector<std::int64_t> v(attribute_count(attr.get(), name));
    if (!v.empty())
        check_status(H5Aread(attr.get(), H5T_NATIVE_INT64, v.data()), "reading attribute '" + name + "'");
    return v;
}

std::vector<double> read_double_attribute(hid_t obj, const std::string& name) {
    Handle attr = open_attribute(obj, name);
    Handle type(check(H5Aget_type(attr.get()), "attribute type"), H5Tclose);
    const H5T_class_t c = H5Tget_class(type.get());
    if (c != H5T_FLOAT && c != H5T_INTEGER) throw TrajectoryError("attribute '" + name + "' is not a number");
    std::vector<double> v(attribute_count(attr.get(), name));
    if (!v.empty())
        check_status(H5Aread(attr.get(), H5T_NATIVE_DOUBLE, v.data()), "reading attribute '" + name + "'");
    return v;
}

namespace {
void write_dataset_raw(hid_t parent, const std::string& name, hid_t file_type, hid_t mem_type, hsize_t n,
                       const void* data) {
    Handle space(check(H5Screate_simple(1, &n, nullptr), "dataset space"), H5Sclose);
    Handle d(
        check(H5Dcreate2(parent, name.c_str(), file_type, space.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
              "creating dataset " + name),
        H5Dclose);
    if (n > 0)
        check_status(H5Dwrite(d.get(), mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), "writing " + name);
}
}  // namespace

void write_dataset(hid_t parent, const std::string& name, const std::vector<double>& values) {
    write_dataset_raw(parent, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, values.size(), values.data());
}

void write_dataset(hid_t parent, const std::string& name, const std::vector<std::int32_t>& values) {
    write_dataset_raw(parent, name, H5T_STD_I32LE, H5T_NATIVE_INT32, values.size(), values.data());
}

void write_text_dataset(hid_t parent, const std::string& name, const std::string& text) {
    Handle type = fixed_string_type(text.size());
    Handle space(check(H5Screate(H5S_SCALAR), "text space"), H5Sclose);
    Handle d(check(H5Dcreate2(parent, name.c_str(), type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT,
                              H5P_DEFAULT),
                   "creating dataset " + name),
             H5Dclose);
    check_status(
        H5Dwrite(d.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, text.empty() ? "" : text.data()),
        "writing " + name);
}

std::string read_text_dataset(hid_t parent, const std::string& name) {
    Handle d = open_dataset(parent, name);
    Handle type(check(H5Dget_type(d.get()), "dataset type"), H5Tclose);
    if (H5Tget_class(type.get()) != H5T_STRING || H5Tis_variable_str(type.get()) != 0)
        throw TrajectoryError(name + " is not a fixed-length string");
    Handle space(check(H5Dget_space(d.get()), "dataset space"), H5Sclose);
    if (H5Sget_simple_extent_npoints(space.get()) != 1) throw TrajectoryError(name + " is not one string");
    const std::size_t size = H5Tget_size(type.get());
    if (size == 0 || size > kMaxTextBytes) throw TrajectoryError(name + " has an impossible size");
    Handle mem = fixed_string_type(size);
    std::vector<char> raw(size + 1, '\0');
    check_status(H5Dread(d.get(), mem.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, raw.data()), "reading " + name);
    return split_fixed(raw, size, 1).front();
}

std::vector<hsize_t> extent(hid_t dataset) {
    Handle space(check(H5Dget_space(dataset), "dataset space"), H5Sclose);
    return space_dims(space.get());
}

std::size_t float_size(hid_t dataset) {
    Handle type(check(H5Dget_type(dataset), "dataset type"), H5Tclose);
    return H5Tget_class(type.get()) == H5T_FLOAT ? H5Tget_size(type.get()) : 0;
}

Handle create_series(hid_t parent, const std::string& name, hid_t file_type, const std::vector<hsize_t>& row,
                     hsize_t chunk_rows) {
    std::vector<hsize_t> dims{0}, max_dims{H5S_UNLIMITED}, chunk{chunk_rows};
    // A chunk holds at most 2^21 particles (32 MiB of 2-vectors): HDF5 chunks must stay below 4 GiB.
    constexpr hsize_t kMaxChunkParticles = hsize_t{1} << 21;
    for (std::size_t i = 0; i < row.size(); ++i) {
        dims.push_back(row[i]);
        max_dims.push_back(row[i]);
        chunk.push_back(std::max<hsize_t>(i == 0 ? std::min(row[i], kMaxChunkParticles) : row[i], 1));
    }
    Handle space(
        check(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), max_dims.data()), "series space"),
        H5Sclose);
    Handle dcpl(check(H5Pcreate(H5P_DATASET_CREATE), "dataset properties"), H5Pclose);
    check_status(H5Pset_chunk(dcpl.get(), static_cast<int>(chunk.size()), chunk.data()), "chunking " + name);
    // Every row is written before it is read (the reader checks each frame's checksum): filling new
    // chunks with the fill value first was a memset of every chunk, ~5% of the writer's time.
    check_status(H5Pset_fill_time(dcpl.get(), H5D_FILL_TIME_NEVER), "fill time of " + name);
    return Handle(
        check(H5Dcreate2(parent, name.c_str(), file_type, space.get(), H5P_DEFAULT, dcpl.get(), H5P_DEFAULT),
              "creating dataset " + name),
        H5Dclose);
}

namespace {
// File and memory selections of rows [first, first + count) of `dataset` whose shape is `dims`.
std::pair<Handle, Handle> row_selection(hid_t dataset, hsize_t first, hsize_t count) {
    Handle file_space(check(H5Dget_space(dataset), "dataset space"), H5Sclose);
    std::vector<hsize_t> dims = space_dims(file_space.get());
    if (dims.empty() || first > dims[0] || count > dims[0] - first)
        throw TrajectoryError("rows outside a dataset");
    std::vector<hsize_t> start(dims.size(), 0), n = dims;
    start[0] = first;
    n[0] = count;
    check_status(
        H5Sselect_hyperslab(file_space.get(), H5S_SELECT_SET, start.data(), nullptr, n.data(), nullptr),
        "selecting rows");
    Handle mem_space(check(H5Screate_simple(static_cast<int>(n.size()), n.data(), nullptr), "memory space"),
                     H5Sclose);
    return {std::move(file_space), std::move(mem_space)};
}
}  // namespace

void append_rows(hid_t dataset, hsize_t first, hsize_t count, hid_t mem_type, const void* data) {
    std::vector<hsize_t> dims = extent(dataset);
    dims[0] = first + count;
    check_status(H5Dset_extent(dataset, dims.data()), "growing a dataset");
    auto [file_space, mem_space] = row_selection(dataset, first, count);
    check_status(H5Dwrite(dataset, mem_type, mem_space.get(), file_space.get(), H5P_DEFAULT, data),
                 "writing a frame");
}

bool read_row(hid_t dataset, hsize_t frame, hid_t mem_type, void* data) {
    return read_rows(dataset, frame, 1, mem_type, data);
}

namespace {
// Whether every chunk holding rows [first, first + count) was written: HDF5 reads a chunk never
// written as the fill value, without error, so a frame whose data never reached the file (the
// writer killed between growing a dataset and writing it) would read as zeros.
bool rows_allocated(hid_t dataset, hsize_t first, hsize_t count) {
    Handle dcpl(check(H5Dget_create_plist(dataset), "dataset properties"), H5Pclose);
    if (H5Pget_layout(dcpl.get()) != H5D_CHUNKED) return false;  // the reader's series are chunked
    const std::vector<hsize_t> dims = extent(dataset);
    std::vector<hsize_t> chunk(dims.size(), 0);
    if (H5Pget_chunk(dcpl.get(), static_cast<int>(chunk.size()), chunk.data()) !=
        static_cast<int>(dims.size()))
        return false;
    for (std::size_t d = 0; d < dims.size(); ++d) {
        if (chunk[d] == 0) return false;
        if (d >= 2 && chunk[d] < dims[d]) return false;  // only rows and particles are split
    }
    std::vector<hsize_t> offset(dims.size(), 0);
    for (hsize_t r = first - first % chunk[0]; r < first + count; r += chunk[0]) {
        offset[0] = r;
        const hsize_t particles = dims.size() >= 2 ? dims[1] : 1;
        const hsize_t step = dims.size() >= 2 ? chunk[1] : 1;
        for (hsize_t p = 0; p < particles; p += step) {
            if (dims.size() >= 2) offset[1] = p;
            unsigned filter_mask = 0;
            haddr_t address = HADDR_UNDEF;
            hsize_t size = 0;
            if (H5Dget_chunk_info_by_coord(dataset, offset.data(), &filter_mask, &address, &size) < 0 ||
                address == HADDR_UNDEF || size == 0)
                return false;
        }
    }
    return true;
}
}  // namespace

bool read_rows(hid_t dataset, hsize_t first, hsize_t count, hid_t mem_type, void* data) {
    try {
        if (count == 0) return true;
        if (!rows_allocated(dataset, first, count)) return false;
        auto [file_space, mem_space] = row_selection(dataset, first, count);
        return H5Dread(dataset, mem_type, mem_space.get(), file_space.get(), H5P_DEFAULT, data) >= 0;
    } catch (const TrajectoryError&) {
        return false;
    }
}

}  // namespace vg::app::h5
