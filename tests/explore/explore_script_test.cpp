// Script files: a line that cannot be parsed or run stops the script naming FILE:LINE with exit 2,
// a failed expect exits 1; save-runfile writes a run file `vibrogas run` accepts and that rebuilds
// the explorer's world; a recording carries the change log in its sidecar.
#include <nlohmann/json.hpp>

#include <fstream>
#include <sstream>

#include "app/explore/script.hpp"
#include "app/make_world.hpp"
#include "app/run_file/run_file.hpp"
#include "tests/support/explore_fixture.hpp"

namespace vg::app::explore {
namespace {

using vg::testing::ExploreTest;

struct Outcome {
    int code = -1;
    std::string message;
};

class ScriptTest : public ExploreTest {
  protected:
    Outcome run_script_text(const std::string& text) {
        const std::string path = write("test.explore", text);
        std::ostringstream err;
        Outcome o;
        try {
            const auto lines = read_script(path);
            auto e = open();
            o.code = run_script(*e, path, lines, err);
        } catch (const UsageError& x) {
            o.code = kExitBadInput;
            err << x.what();
        }
        o.message = err.str();
        return o;
    }
};

TEST_F(ScriptTest, EachBadLineStopsTheScriptWithItsLineNumberAndExit2) {
    const std::pair<const char*, const char*> bad[] = {
        {"fly 3", "unknown verb 'fly'"},
        {"run", "'run' takes"},
        {"run -1", "must be > 0"},
        {"set restitution.alpha", "'set' takes"},
        {"set nosuch.key 1", "nosuch"},
        {"set restitution.alpha 1.5", "alpha"},
        {"color purple", "unknown colour mode 'purple'"},
        {"plot rho off", "unknown plot 'rho'"},
        {"plot T maybe", "on or off"},
        {"click 1e6 3", "outside the box"},
        {"click-pixel 5000 5", "outside the 960x540 frame"},
        {"key f13", "unknown key 'f13'"},
        {"select 100000", "no disk 100000"},
        {"size 10x10", "each side must be"},
        {"record stop", "no recording running"},
        {"record start movie.avi", ".mp4, .webm or .gif"},
        {"compare restitution.alpha", "'compare' takes"},
        {"compare restitution.alpha 1.7", "alpha"},
        {"compare off", "compare mode is not on"},
        {"compare observables.bins 10", "both worlds would be the same"},
        {"expect nosuch > 1", "unknown key 'nosuch'"},
        {"expect time ~ 1", "operator"},
        {"expect color > 3", "not a number"},
        {"screenshot a/b", "without '/'"},
    };
    for (const auto& [line, why] : bad) {
        // Two good lines first (a comment and a pause), so the bad one is line 3.
        const Outcome o = run_script_text(std::string("# a test\npause\n") + line + "\nrun 1\n");
        EXPECT_EQ(o.code, kExitBadInput) << line;
        EXPECT_NE(o.message.find("test.explore:3: "), std::string::npos) << line << " -> " << o.message;
        EXPECT_NE(o.message.find(why), std::string::npos) << line << " -> " << o.message;
    }
}

TEST_F(ScriptTest, AFailedExpectExits1NamingItsLine) {
    const Outcome o = run_script_text("run 2\nexpect time == 2\nexpect time > 100\n");
    EXPECT_EQ(o.code, kExitRunFailed);
    EXPECT_NE(o.message.find("test.explore:3: expected time > 100, but time is 2"), std::string::npos)
        << o.message;
    EXPECT_EQ(run_script_text("run 2\nexpect time == 2\nexpect restitution.alpha == 0.9\n").code, kExitOk);
}

TEST_F(ScriptTest, SaveRunfileWritesARunFileThatRebuildsTheExplorersWorld) {
    auto e = open();
    play(*e,
         "run 5\nset restitution.alpha 0.6\nset walls.bottom.kind thermal\nset walls.bottom.temperature 2\n"
         "set particles.n 300\nrestart\nrun 3\nsave-runfile saved.toml");
    const std::string path = (dir_ / "saved.toml").string();
    std::ifstream in(path);
    std::stringstream text;
    text << in.rdbuf();
    EXPECT_NE(text.str().find("#   t = 5: restitution.alpha = 0.6"), std::string::npos) << text.str();
    EXPECT_NE(text.str().find("restart"), std::string::npos);
    // `vibrogas run` reads it with the steady-state requirement on.
    LoadOptions strict;
    strict.require_steady_state = true;
    const RunFile saved = load_run_file(path, {}, strict);
    const WorldDef a = resolve(saved.world), b = e->state().frame.definition;
    EXPECT_EQ(a.alpha, b.alpha);
    EXPECT_EQ(a.bottom.kind, WallKind::Thermal);
    EXPECT_EQ(a.bottom.temperature, 2.0);
    EXPECT_EQ(a.species[0].count, 300u);
    EXPECT_EQ(b.species[0].count, 300u);
    // The same world, bit for bit, as the explorer's restart built.
    EXPECT_EQ(make_world(saved.world).state_hash(), make_world(e->state().run.world).state_hash());
}

TEST_F(ScriptTest, ARecordingCarriesTheChangeLogInItsSidecar) {
    auto e = open();
    play(*e, "record start m.gif\nrun 1\nset restitution.alpha 0.8\nrun 1\nrecord stop");
    ASSERT_TRUE(std::filesystem::exists(dir_ / "m.gif"));
    std::ifstream in(dir_ / "m.gif.json");
    const nlohmann::json j = nlohmann::json::parse(in);
    ASSERT_EQ(j["changes"].size(), 1u);
    EXPECT_EQ(j["changes"][0]["time"], 1.0);
    EXPECT_EQ(j["changes"][0]["change"], "restitution.alpha = 0.8");
}

}  // namespace
}  // namespace vg::app::explore
