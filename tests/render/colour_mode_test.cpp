// Colour modes and colourmaps: names, ranges, the local-mean temperature colouring; embedded shaders.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "render/draw/colour_modes.hpp"
#include "render/gl/embedded_files.hpp"
#include "tests/support/scratch_dir.hpp"

namespace vg::render {
namespace {

TEST(ColourMode, NamesRoundTripAndUnknownIsRefused) {
    for (const char* n : {"species", "temperature", "speed", "vx", "spin"}) {
        auto m = parse_colour_mode(n);
        ASSERT_TRUE(m.has_value()) << n;
        EXPECT_EQ(colour_mode_name(*m), n);
    }
    EXPECT_EQ(parse_colour_mode("ke"), ColourMode::Temperature);
    EXPECT_FALSE(parse_colour_mode("rainbow").has_value());
}

TEST(Colourmap, TablesHaveTheirKnownEnds) {
    // viridis runs from dark purple (68, 1, 84) to yellow (253, 231, 37).
    EXPECT_EQ(colourmap(ColourmapId::Viridis).at(0.0), (Rgba8{68, 1, 84, 255}));
    EXPECT_EQ(colourmap(ColourmapId::Viridis).at(1.0), (Rgba8{253, 231, 37, 255}));
    EXPECT_EQ(colourmap(ColourmapId::Viridis).size(), 256u);
    EXPECT_EQ(colourmap(ColourmapId::Magma).at(0.0), (Rgba8{0, 0, 4, 255}));
    EXPECT_EQ(colourmap(ColourmapId::Tab10).size(), 10u);
    // The diverging map is symmetric in lightness about its middle: both ends are saturated.
    const Rgba8 lo = colourmap(ColourmapId::Coolwarm).at(0.0), hi = colourmap(ColourmapId::Coolwarm).at(1.0);
    EXPECT_GT(lo.b, lo.r);
    EXPECT_GT(hi.r, hi.b);
}

Snapshot two_slabs() {
    // 80 particles: 40 in the bottom half at speed 2, 40 in the top half at speed 1, plus one
    // particle in each half at twice its slab's mean energy.
    Snapshot s;
    s.lx = 10;
    s.ly = 10;
    s.species = {SpeciesInfo{}};
    for (int i = 0; i < 80; ++i) {
        const bool low = i < 40;
        s.position.push_back({0.1 * i, low ? 1.0 : 9.0});
        s.velocity.push_back({low ? 2.0 : 1.0, 0.0});
        s.omega.push_back(0.0);
        s.species_of.push_back(0);
    }
    return s;
}

TEST(ColourMode, TemperatureIsRelativeToTheLocalMean) {
    const Snapshot s = two_slabs();
    ASSERT_EQ(temperature_slabs(s.size()), 2);
    std::vector<Rgba8> colours;
    const ColourScale scale = colour_particles(s, ColourMode::Temperature, {}, colours);
    EXPECT_EQ(scale.map, ColourmapId::Magma);
    // Every particle has exactly its slab's mean energy, whatever the slab: all the same colour.
    const Rgba8 one = colourmap(ColourmapId::Magma).at((1.0 - scale.lo) / (scale.hi - scale.lo));
    for (const Rgba8& c : colours) EXPECT_EQ(c, one);
}

TEST(ColourMode, SpeedAndVelocityRangesAreNiceAndSymmetric) {
    Snapshot s = two_slabs();
    s.velocity[0] = {-2.2, 0};
    std::vector<Rgba8> colours;
    const ColourScale speed = colour_particles(s, ColourMode::Speed, {}, colours);
    EXPECT_EQ(speed.lo, 0.0);
    EXPECT_EQ(speed.hi, 2.0);  // 99th percentile of |v| is 2
    const ColourScale vx = colour_particles(s, ColourMode::Vx, {}, colours);
    EXPECT_EQ(vx.lo, -vx.hi);
    const ColourScale fixed = colour_particles(s, ColourMode::Speed, ColourRange{0.0, 5.0}, colours);
    EXPECT_EQ(fixed.hi, 5.0);
    EXPECT_EQ(nice_ceiling(0.31), 0.5);
    EXPECT_EQ(nice_ceiling(2.2), 2.5);
    EXPECT_EQ(nice_ceiling(7.0), 10.0);
}

TEST(ColourMode, SpeciesUsesThePaletteAndNamesCategories) {
    Snapshot s = two_slabs();
    s.species = {SpeciesInfo{"small"}, SpeciesInfo{"big"}};
    s.species_of[3] = 1;
    std::vector<Rgba8> colours;
    const ColourScale scale = colour_particles(s, ColourMode::Species, {}, colours);
    EXPECT_TRUE(scale.categorical());
    EXPECT_EQ(scale.categories, (std::vector<std::string>{"small", "big"}));
    EXPECT_EQ(colours[3], colourmap(ColourmapId::Tab10).category(1));
    EXPECT_EQ(colours[0], colourmap(ColourmapId::Tab10).category(0));
}

// Species 11 had the colour of species 1 (the palette wrapped around): every category now has a
// colour of its own, clearly apart from the others for the first 30.
TEST(Colourmap, CategoriesBeyondTenHaveColoursOfTheirOwn) {
    const Colourmap& tab10 = colourmap(ColourmapId::Tab10);
    EXPECT_EQ(tab10.category(0), (Rgba8{31, 119, 180, 255}));  // the first ten are tab10's
    auto distance = [](Rgba8 a, Rgba8 b) {
        return std::abs(a.r - b.r) + std::abs(a.g - b.g) + std::abs(a.b - b.b);
    };
    for (std::size_t i = 0; i < 64; ++i) {
        for (std::size_t j = 0; j < i; ++j) {
            EXPECT_GE(distance(tab10.category(i), tab10.category(j)), i < 20   ? 60
                                                                      : i < 30 ? 40
                                                                               : 1)
                << i << " vs " << j;
        }
    }
    Snapshot s = two_slabs();
    s.species.assign(12, SpeciesInfo{"s"});
    for (std::size_t k = 0; k < s.species.size(); ++k) s.species[k].name = std::to_string(k + 1);
    s.species_of[0] = 0;
    s.species_of[1] = 10;
    std::vector<Rgba8> colours;
    colour_particles(s, ColourMode::Species, {}, colours);
    EXPECT_NE(colours[1], colours[0]) << "species 11 and species 1";
}

// Shaders are embedded at build time; VIBROGAS_SHADER_DIR swaps in a live copy for development.
TEST(EmbeddedShaders, EmbeddedByDefaultAndLiveCopyOnRequest) {
    ::unsetenv("VIBROGAS_SHADER_DIR");
    const std::string embedded = shader_source("disk.frag");
    EXPECT_NE(embedded.find("#version 330 core"), std::string::npos);
    EXPECT_THROW(shader_source("no-such.frag"), std::runtime_error);

    const std::string dir = vg::testing::scratch_dir();
    std::ofstream(dir + "/disk.frag") << "#version 330 core\n// live copy\n";
    ::setenv("VIBROGAS_SHADER_DIR", dir.c_str(), 1);
    EXPECT_EQ(shader_source("disk.frag"), "#version 330 core\n// live copy\n");
    EXPECT_THROW(shader_source("line.frag"), std::runtime_error);  // set but missing: said, not silent
    ::unsetenv("VIBROGAS_SHADER_DIR");
    std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace vg::render
