#include "app/trajectory/xyz_export.hpp"

#include <cctype>
#include <cstdio>
#include <ostream>
#include <string>

namespace vg::app {

namespace {
// Species names as one XYZ token (no blanks).
std::string token(std::string name) {
    for (char& c : name) {
        if (std::isspace(static_cast<unsigned char>(c))) c = '_';
    }
    return name.empty() ? std::string("X") : name;
}
}  // namespace

void write_xyz_frame(const Snapshot& s, std::ostream& out, int digits) {
    constexpr int d = kXyzDigits;
    const int p = digits;
    char buf[512];
    const bool periodic_y = s.bottom == WallKind::Periodic;
    std::snprintf(buf, sizeof buf,
                  "%zu\nLattice=\"%.*g 0.0 0.0 0.0 %.*g 0.0 0.0 0.0 1.0\" "
                  "Properties=species:S:1:pos:R:3:velo:R:3:spin:R:1:radius:R:1 Time=%.*g pbc=\"T %s F\"\n",
                  s.size(), d, s.lx, d, s.ly, d, s.time, periodic_y ? "T" : "F");
    out << buf;
    std::vector<std::string> names;
    for (const SpeciesInfo& sp : s.species) names.push_back(token(sp.name));
    for (std::size_t i = 0; i < s.size(); ++i) {
        const std::uint32_t k = s.species_of[i];
        std::snprintf(buf, sizeof buf, "%s %.*g %.*g 0 %.*g %.*g 0 %.*g %.*g\n", names[k].c_str(), p,
                      s.position[i].x, p, s.position[i].y, p, s.velocity[i].x, p, s.velocity[i].y, p,
                      s.omega[i], d, 0.5 * s.species[k].diameter);
        out << buf;
    }
}

std::uint64_t write_xyz(const TrajectoryReader& reader, const XyzSelection& sel, std::ostream& out) {
    const std::vector<double>& t = reader.times();
    std::uint64_t k = sel.from ? reader.first_at_or_after(*sel.from) : 0;
    std::uint64_t written = 0;
    Snapshot s;
    for (; k < reader.frames(); k += sel.every) {
        if (sel.to && t[k] > *sel.to) break;
        reader.read_frame(k, s);
        write_xyz_frame(s, out, xyz_digits(reader.precision()));
        ++written;
    }
    return written;
}

}  // namespace vg::app
