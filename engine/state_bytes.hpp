#pragma once
// Plain byte encoding of engine state, for bit-exact checkpoints (the file, its header and checksum
// are app/checkpoint/'s; the engine only turns its values into bytes and back).
//
// Design note. Values are written field by field in the machine's own byte order (a checkpoint
// resumes on the same kind of machine: the app's header records the byte order and refuses another),
// doubles as their 8 bytes, so a restored value is the same bits. A reader never trusts a length:
// every count is checked against the bytes left before anything is allocated, and a reader that
// runs out or finds a value out of its range throws StateError naming what it was reading. A
// corrupt input is refused, never half used.

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace vg {

// Bytes that cannot be the state they claim to be (truncated, out of range, inconsistent).
class StateError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

class ByteWriter {
  public:
    template <class T>
    void put(const T& v) {
        static_assert(std::is_arithmetic_v<T> || std::is_enum_v<T>, "one plain value");
        const std::size_t at = out_.size();
        out_.resize(at + sizeof(T));
        std::memcpy(out_.data() + at, &v, sizeof(T));
    }
    // A count, then the values (any contiguous container of plain values).
    template <class C>
    void put_values(const C& values) {
        using T = typename C::value_type;
        static_assert(std::is_arithmetic_v<T>, "plain values");
        put<std::uint64_t>(values.size());
        const std::size_t at = out_.size(), bytes = values.size() * sizeof(T);
        out_.resize(at + bytes);
        if (bytes) std::memcpy(out_.data() + at, values.data(), bytes);
    }
    void put_string(const std::string& s) {
        put<std::uint64_t>(s.size());
        out_.insert(out_.end(), s.begin(), s.end());
    }
    // A section's tag: four letters, so a reader out of step says where.
    void tag(const char (&name)[5]) { out_.insert(out_.end(), name, name + 4); }
    void reserve(std::size_t bytes) { out_.reserve(out_.size() + bytes); }

    std::vector<std::uint8_t>& bytes() { return out_; }
    const std::vector<std::uint8_t>& bytes() const { return out_; }

  private:
    std::vector<std::uint8_t> out_;
};

class ByteReader {
  public:
    ByteReader(const std::uint8_t* data, std::size_t size) : p_(data), left_(size) {}
    explicit ByteReader(const std::vector<std::uint8_t>& v) : ByteReader(v.data(), v.size()) {}

    template <class T>
    T get(const char* what) {
        static_assert(std::is_arithmetic_v<T>, "one plain value");
        need(sizeof(T), what);
        T v;
        std::memcpy(&v, p_, sizeof(T));
        p_ += sizeof(T);
        left_ -= sizeof(T);
        return v;
    }
    // A bool written as put(bool): 0 or 1, nothing else.
    bool get_bool(const char* what) {
        const auto b = get<std::uint8_t>(what);
        if (b > 1) throw StateError(std::string(what) + ": not a truth value");
        return b == 1;
    }
    // An enum of `count` values 0..count-1 (its underlying type as written).
    template <class E>
    E get_enum(const char* what, unsigned count) {
        using U = std::underlying_type_t<E>;
        const U u = get<U>(what);
        if (static_cast<std::uint64_t>(u) >= count) throw StateError(std::string(what) + ": unknown value");
        return static_cast<E>(u);
    }
    // Values written by put_values into `out` (resized). `expected` (if not npos) is the count the
    // reader's own layout demands: another one is an error, not a resize.
    template <class C>
    void get_values(C& out, const char* what, std::size_t expected = kAny) {
        using T = typename C::value_type;
        const std::uint64_t n = count(sizeof(T), what);
        if (expected != kAny && n != expected)
            throw StateError(std::string(what) + ": " + std::to_string(n) + " values where " +
                             std::to_string(expected) + " belong");
        out.resize(n);
        if (n) std::memcpy(out.data(), p_, n * sizeof(T));
        p_ += n * sizeof(T);
        left_ -= n * sizeof(T);
    }
    std::string get_string(const char* what) {
        const std::uint64_t n = count(1, what);
        std::string s(reinterpret_cast<const char*>(p_), n);
        p_ += n;
        left_ -= n;
        return s;
    }
    // A count of items of at least `item_bytes` each, checked against the bytes left.
    std::uint64_t count(std::size_t item_bytes, const char* what) {
        const auto n = get<std::uint64_t>(what);
        if (item_bytes > 0 && n > left_ / item_bytes)
            throw StateError(std::string(what) + ": a count of " + std::to_string(n) +
                             " runs past the end of the data");
        return n;
    }
    void expect_tag(const char (&name)[5]) {
        need(4, name);
        if (std::memcmp(p_, name, 4) != 0)
            throw StateError(std::string("expected the section '") + name + "', found other bytes");
        p_ += 4;
        left_ -= 4;
    }
    std::size_t left() const { return left_; }
    void expect_end(const char* what) const {
        if (left_ != 0)
            throw StateError(std::string(what) + ": " + std::to_string(left_) +
                             " bytes left over at the end");
    }

    static constexpr std::size_t kAny = static_cast<std::size_t>(-1);

  private:
    void need(std::size_t n, const char* what) const {
        if (left_ < n) throw StateError(std::string(what) + ": the data ends early");
    }
    const std::uint8_t* p_;
    std::size_t left_;
};

}  // namespace vg
