// The checkpoint file's envelope (see checkpoint_file.hpp).
#include "app/checkpoint/checkpoint_file.hpp"

#include <zlib.h>

#include <cstring>
#include <fstream>
#include <ostream>

#include "app/version.hpp"
#include "fileio/atomic_file.hpp"

namespace vg::app {
namespace {

namespace fs = std::filesystem;

constexpr char kMagic[8] = {'V', 'G', 'C', 'K', 'P', 'T', '1', '\n'};
constexpr std::uint32_t kByteOrder = 0x01020304u;
constexpr std::size_t kHeaderBytes = 32;

std::uint32_t crc32_of(const std::uint8_t* data, std::size_t n) {
    return static_cast<std::uint32_t>(crc32_z(crc32_z(0L, Z_NULL, 0), data, n));
}

template <class T>
T read_at(const std::vector<std::uint8_t>& b, std::size_t at) {
    T v;
    std::memcpy(&v, b.data() + at, sizeof(T));
    return v;
}
template <class T>
void write_at(std::vector<std::uint8_t>& b, std::size_t at, T v) {
    std::memcpy(b.data() + at, &v, sizeof(T));
}

// Fills in the header of b (kHeaderBytes, then the payload).
void seal(std::vector<std::uint8_t>& b) {
    const std::size_t payload = b.size() - kHeaderBytes;
    std::memcpy(b.data(), kMagic, sizeof kMagic);
    write_at<std::uint32_t>(b, 8, kCheckpointFormat);
    write_at<std::uint32_t>(b, 12, kByteOrder);
    write_at<std::uint64_t>(b, 16, payload);
    write_at<std::uint32_t>(b, 24, crc32_of(b.data() + kHeaderBytes, payload));
    write_at<std::uint32_t>(b, 28, crc32_of(b.data(), 28));
}

void save_meta(ByteWriter& out, const CheckpointMeta& m) {
    out.tag("META");
    out.put_string(m.version);
    out.put_string(m.revision);
    out.put(m.parameters_hash);
    out.put_string(m.parameters_json);
    out.put(m.time);
    out.put_string(m.phase);
    out.put<std::uint8_t>(m.recipe.has_value());
    if (m.recipe) save_recipe(out, *m.recipe);
}

CheckpointMeta load_meta(ByteReader& in) {
    in.expect_tag("META");
    CheckpointMeta m;
    m.version = in.get_string("program version");
    m.revision = in.get_string("build revision");
    m.parameters_hash = in.get<std::uint64_t>("parameters hash");
    m.parameters_json = in.get_string("parameters");
    m.time = in.get<double>("time");
    m.phase = in.get_string("phase");
    if (in.get_bool("recipe")) m.recipe = load_recipe_bytes(in);
    return m;
}

}  // namespace

std::vector<std::uint8_t> encode_checkpoint(const CheckpointMeta& meta,
                                            const std::vector<std::uint8_t>& state) {
    ByteWriter w;
    w.reserve(kHeaderBytes + state.size() + meta.parameters_json.size() + 4096);
    w.bytes().resize(kHeaderBytes);
    save_meta(w, meta);
    w.bytes().insert(w.bytes().end(), state.begin(), state.end());
    seal(w.bytes());
    return std::move(w.bytes());
}

std::vector<std::uint8_t> wrap_payload(const std::vector<std::uint8_t>& payload) {
    std::vector<std::uint8_t> b(kHeaderBytes + payload.size());
    if (!payload.empty()) std::memcpy(b.data() + kHeaderBytes, payload.data(), payload.size());
    seal(b);
    return b;
}

void write_checkpoint(const fs::path& path, const CheckpointMeta& meta,
                      const std::vector<std::uint8_t>& state) {
    const std::vector<std::uint8_t> bytes = encode_checkpoint(meta, state);
    fileio::write_file_atomic(path.string(),
                              std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
}

Checkpoint decode_checkpoint(std::vector<std::uint8_t> b, const std::string& name) {
    auto refuse = [&](const std::string& why) { return CheckpointError(name + ": " + why); };
    if (b.size() < kHeaderBytes || std::memcmp(b.data(), kMagic, sizeof kMagic) != 0) {
        if (b.size() >= sizeof kMagic && std::memcmp(b.data(), kMagic, sizeof kMagic) == 0)
            throw refuse("truncated: " + std::to_string(b.size()) + " bytes, shorter than the header");
        throw refuse("not a vibrogas checkpoint (no VGCKPT header)");
    }
    if (read_at<std::uint32_t>(b, 28) != crc32_of(b.data(), 28))
        throw refuse(
            "corrupt: the header's checksum does not match (a changed byte); the checkpoint "
            "cannot be used");
    if (const auto v = read_at<std::uint32_t>(b, 8); v != kCheckpointFormat)
        throw refuse("checkpoint format " + std::to_string(v) + ", this build reads format " +
                     std::to_string(kCheckpointFormat) + "; resume it with the vibrogas that wrote it");
    if (read_at<std::uint32_t>(b, 12) != kByteOrder)
        throw refuse(
            "written on a machine of another byte order; resume it on the kind of machine that wrote it");
    const auto payload = read_at<std::uint64_t>(b, 16);
    const std::uint64_t have = b.size() - kHeaderBytes;
    if (have < payload)
        throw refuse("truncated: " + std::to_string(b.size()) + " bytes of " +
                     std::to_string(payload + kHeaderBytes) +
                     " (the write was cut short or the file was cut); the checkpoint cannot be used");
    if (have > payload)
        throw refuse(std::to_string(have - payload) + " unexpected bytes after the end of the checkpoint");
    if (read_at<std::uint32_t>(b, 24) != crc32_of(b.data() + kHeaderBytes, payload))
        throw refuse(
            "corrupt: the checksum of its contents does not match (a changed byte); the "
            "checkpoint cannot be used");
    Checkpoint c;
    c.payload.assign(b.begin() + kHeaderBytes, b.end());
    try {
        ByteReader in(c.payload);
        c.meta = load_meta(in);
        c.state_offset = c.payload.size() - in.left();
    } catch (const StateError& e) {
        throw refuse(std::string("malformed contents (") + e.what() + ")");
    }
    return c;
}

Checkpoint read_checkpoint(const fs::path& path) {
    std::error_code ec;
    if (!fs::is_regular_file(path, ec))
        throw CheckpointError(path.string() +
                              ": no checkpoint there (a run writes one with --checkpoint-every, "
                              "and when stopped by SIGINT or SIGTERM)");
    std::ifstream in(path, std::ios::binary);
    std::vector<std::uint8_t> bytes;
    const auto size = fs::file_size(path, ec);
    if (!ec) bytes.resize(size);
    if (!in || ec ||
        !in.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(bytes.size())))
        throw CheckpointError(path.string() + ": cannot read the checkpoint");
    return decode_checkpoint(std::move(bytes), path.string());
}

void require_same_build(const Checkpoint& c, const std::string& name, bool allow_other_build,
                        std::ostream& warn) {
    if (c.meta.revision == kGitRevision) return;
    if (!allow_other_build) {
        throw CheckpointError(name + ": written by vibrogas " + c.meta.version + " (" + c.meta.revision +
                              "), this is " + kVersion + " (" + kGitRevision +
                              "); resume it with that build, or pass --allow-other-build to continue "
                              "here (the results may then differ in the last bits)");
    }
    warn << "vibrogas: warning: " << name << " was written by vibrogas " << c.meta.version << " ("
         << c.meta.revision << "), this is " << kVersion << " (" << kGitRevision
         << "): continuing as asked (--allow-other-build); the results may differ in the last bits "
            "from an uninterrupted run\n";
}

}  // namespace vg::app
