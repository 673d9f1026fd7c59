// Figure and ground from object IDs (offline/exr/figure_ground.h, offline/exr/cryptomatte.h): which
// objects the rule makes ground, how --ground-ids and --subject-ids name objects (numbers, Cryptomatte
// hashes, names in the file's manifest), and the composite drawing the named ground lighter.
#include "charcoal/error.h"
#include "composite_cli_fixture.h"
#include "offline/exr/cryptomatte.h"
#include "offline/exr/figure_ground.h"
#include "offline/io/png.h"

#include <ImfStringAttribute.h>
#include <gtest/gtest.h>

#include <bit>
#include <cmath>

namespace charcoal::testing {
namespace {

using exr::FigureGround;
using exr::GroundChoice;

// A frame `width` x `height` of IDs: a floor band along the bottom (touching three edges), a small object
// in the middle, nothing covered elsewhere.
struct TestFrame {
    uint32_t width = 40, height = 30;
    std::vector<float> ids;
    std::vector<uint8_t> covered;
    std::vector<float> normals; // 4 a pixel; empty until a fill gives one
    TestFrame() : ids(size_t(width) * height, 0.0f), covered(size_t(width) * height, 0) {}
    void fill(uint32_t x0, uint32_t y0, uint32_t x1, uint32_t y1, float id) {
        for (uint32_t y = y0; y < y1; ++y)
            for (uint32_t x = x0; x < x1; ++x) {
                ids[size_t(y) * width + x] = id;
                covered[size_t(y) * width + x] = 1;
            }
    }
    void fill(uint32_t x0, uint32_t y0, uint32_t x1, uint32_t y1, float id, float nx, float ny, float nz) {
        fill(x0, y0, x1, y1, id);
        if (normals.empty()) normals.assign(ids.size() * 4, 0.0f);
        for (uint32_t y = y0; y < y1; ++y)
            for (uint32_t x = x0; x < x1; ++x) {
                float* n = &normals[(size_t(y) * width + x) * 4];
                n[0] = nx, n[1] = ny, n[2] = nz;
            }
    }
    float groundAt(const FigureGround& fg, uint32_t x, uint32_t y) const {
        return fg.ground[size_t(y) * width + x];
    }
    FigureGround run(const GroundChoice& choice = {}) const {
        return exr::figureGround(ids, covered, width, height, choice, normals);
    }
};

TestFrame floorAndObject() {
    TestFrame f;
    f.fill(0, 24, 40, 30, 7.0f);                             // the floor: 15 % of the frame, three edges
    f.fill(16, 10, 24, 20, std::bit_cast<float>(kBallHash)); // the object: 6.7 %, no edge
    return f;
}

TEST(FigureGround, TheObjectFillingTheEdgesIsGroundAndTheOneStandingInTheFrameIsTheSubject) {
    const TestFrame f = floorAndObject();
    const FigureGround fg = f.run();
    EXPECT_EQ(fg.objects, 2u);
    EXPECT_EQ(fg.groundObjects, 1u);
    EXPECT_EQ(f.groundAt(fg, 5, 27), 1.0f);  // floor
    EXPECT_EQ(f.groundAt(fg, 20, 15), 0.0f); // object
    EXPECT_EQ(f.groundAt(fg, 5, 5), 0.0f);   // nothing
    // Renumbered in the order the rows meet them, whatever the original bits: the object first.
    EXPECT_EQ(fg.ids[size_t(15) * f.width + 20], 1.0f);
    EXPECT_EQ(fg.ids[size_t(27) * f.width + 5], 2.0f);
    EXPECT_EQ(fg.ids[size_t(5) * f.width + 5], 0.0f);
    EXPECT_TRUE(fg.unmatched.empty());
}

TEST(FigureGround, AFrameFilledByOneObjectHasNoGround) {
    TestFrame f;
    f.fill(0, 0, 40, 30, 3.0f); // a close-up: the object touches every edge
    const FigureGround fg = f.run();
    EXPECT_EQ(fg.groundObjects, 0u);
    EXPECT_EQ(f.groundAt(fg, 20, 15), 0.0f);
}

TEST(FigureGround, NamedObjectsWinOverTheRule) {
    const TestFrame f = floorAndObject();
    GroundChoice choice;
    choice.subjectIds = {"7"};                      // the floor, by its IndexOB number
    choice.groundIds = {exr::hashName("6a2fb16e")}; // the object, by its hash
    const FigureGround fg = f.run(choice);
    EXPECT_EQ(f.groundAt(fg, 5, 27), 0.0f);
    EXPECT_EQ(f.groundAt(fg, 20, 15), 1.0f);
    EXPECT_TRUE(fg.unmatched.empty());
}

// The rule of planes (exr::kPlanarShare): an object that is one plane and runs out of the frame is ground
// whatever its size - a ceiling's strip, the pieces of a wall round a window (the interior's, which the
// edges rule left white beside the toned wall: blind panel 29, docs/drawing.md) - where a flat object
// standing whole in the frame (a chair's back) and one that turns (a box showing two faces) stay subject.
TEST(FigureGround, AFlatObjectRunningOutOfTheFrameIsGroundAFlatOneStandingInItOrOneThatTurnsIsNot) {
    TestFrame f;
    f.fill(0, 24, 40, 30, 7.0f, 0.0f, 1.0f, 0.0f);  // the floor: ground by the edges rule
    f.fill(0, 0, 30, 1, 4.0f, 0.0f, -1.0f, 0.0f);   // a ceiling's strip: 2.5 % of the frame, two edges
    f.fill(5, 10, 10, 15, 5.0f, 0.0f, 0.0f, 1.0f);  // flat, standing in the frame: 2 %
    f.fill(30, 10, 35, 20, 6.0f, 0.0f, 0.0f, 1.0f); // a box touching the right edge, two faces
    f.fill(35, 10, 40, 20, 6.0f, 1.0f, 0.0f, 0.0f);
    const FigureGround fg = f.run();
    EXPECT_EQ(f.groundAt(fg, 15, 0), 1.0f) << "the ceiling's strip is one plane running out of the frame";
    EXPECT_EQ(f.groundAt(fg, 7, 12), 0.0f) << "a flat object standing in the frame is subject";
    EXPECT_EQ(f.groundAt(fg, 32, 15), 0.0f) << "an object that turns is subject";
    EXPECT_EQ(f.groundAt(fg, 5, 27), 1.0f);
    EXPECT_EQ(fg.groundObjects, 2u);
    // Without normals only the edges rule holds: the strip is too small for it.
    TestFrame bare = f;
    bare.normals.clear();
    EXPECT_EQ(bare.groundAt(bare.run(), 15, 0), 0.0f);
}

TEST(FigureGround, NamesNoObjectHasAreReported) {
    const TestFrame f = floorAndObject();
    GroundChoice choice;
    choice.groundIds = {"8", "Lamp"};
    const FigureGround fg = f.run(choice);
    EXPECT_EQ(fg.unmatched, (std::vector<std::string>{"8", "Lamp"}));
    EXPECT_EQ(fg.groundObjects, 1u); // the rule still holds for the rest
}

TEST(ObjectIdNames, NumbersHashesAndNamesAreToldApart) {
    EXPECT_EQ(exr::parseObjectIdName("007"), "7");
    EXPECT_EQ(exr::parseObjectIdName("16777215"), "16777215");
    EXPECT_EQ(exr::parseObjectIdName("6A2FB16E"), "6a2fb16e");
    // Eight digits beyond a float's whole numbers can only be a hash.
    EXPECT_EQ(exr::parseObjectIdName("99999999"), exr::idName(std::bit_cast<float>(0x99999999u)));
    EXPECT_EQ(exr::parseObjectIdName("Floor"), "Floor");
    EXPECT_TRUE(exr::isObjectName(exr::parseObjectIdName("Floor")));
    EXPECT_FALSE(exr::isObjectName(exr::parseObjectIdName("6a2fb16e")));
    EXPECT_FALSE(exr::isObjectName(exr::parseObjectIdName("12")));
    EXPECT_THROW(exr::parseObjectIdName(""), Error);
    // A hash whose float is a small whole number is named as that number, as idName names it.
    EXPECT_EQ(exr::hashName("41200000"), "10");
}

TEST(CryptomatteManifest, NamesTheObjectsOfTheChannelsLayer) {
    TempDir dir;
    writeObjectsExr(dir / "g.exr");
    io::ExrFile file(dir / "g.exr", 1);
    const auto& channels = file.channels();
    auto id = std::find_if(channels.begin(), channels.end(),
                           [](const io::ExrChannel& c) { return c.name == "crypto_object00.r"; });
    ASSERT_NE(id, channels.end());
    const auto manifest = exr::cryptomatteManifest(file, *id);
    EXPECT_EQ(manifest, (std::map<std::string, std::string>{
                            {"Ball", "6a2fb16e"}, {"Floor", "5e1d3b2a"}, {"Wall", "7c388f97"}}));
    auto normal = std::find_if(channels.begin(), channels.end(),
                               [](const io::ExrChannel& c) { return c.name == "N.X"; });
    EXPECT_TRUE(exr::cryptomatteManifest(file, *normal).empty()); // no Cryptomatte layer's
}

TEST(CryptomatteManifest, AMalformedManifestIsRefusedNamingTheFileAndAttribute) {
    TempDir dir;
    for (const std::string& bad : {std::string("{\"Ball\": "), std::string("{\"Ball\": 12}"),
                                   std::string("[\"Ball\"]"), std::string("{\"Ball\": \"xyz\"}")}) {
        writeObjectsExr(dir / "g.exr", bad);
        io::ExrFile file(dir / "g.exr", 1);
        auto id = std::find_if(file.channels().begin(), file.channels().end(),
                               [](const io::ExrChannel& c) { return c.name == "crypto_object00.r"; });
        try {
            exr::cryptomatteManifest(file, *id);
            ADD_FAILURE() << "accepted " << bad;
        } catch (const Error& e) {
            EXPECT_TRUE(contains(e.what(), "g.exr")) << e.what();
            EXPECT_TRUE(contains(e.what(), "cryptomatte/0123456/manifest")) << e.what();
        }
    }
}

// The mean grey of the drawing's pixels where `where` holds, 0 black to 1 white.
double meanGrey(const std::filesystem::path& png, const std::function<bool(const ScenePixel&)>& where) {
    const io::ImageRgba8 image = io::readPng(png);
    double sum = 0;
    size_t count = 0;
    for (uint32_t y = 0; y < image.height; ++y)
        for (uint32_t x = 0; x < image.width; ++x)
            if (where(scenePixel(int(x), int(y)))) {
                sum += image.pixels[(size_t(y) * image.width + x) * 4] / 255.0;
                ++count;
            }
    return count ? sum / double(count) : 0;
}

TEST_F(CompositeCli, GroundIdsByNameDrawTheNamedObjectAsGround) {
    writeObjectsExr(dir / "g.exr");
    const auto wall = [](const ScenePixel& p) { return p.coverage < 0.5f && p.y < kExrHeight / 2; };
    const auto ball = [](const ScenePixel& p) { return p.coverage > 0.99f; };
    const auto draw = [&](const std::string& name, std::vector<std::string> flags) {
        std::vector<std::string> args = {(dir / "g.exr").string(), "-o", (dir / name).string(), "-q"};
        args.insert(args.end(), flags.begin(), flags.end());
        CliResult r = composite(args);
        EXPECT_EQ(r.exitCode, 0) << r.err;
        EXPECT_TRUE(r.err.empty()) << r.err;
    };
    // By the rule nothing is ground here: the ball fills over 30 % of the frame, so every object would be,
    // leaving no subject (a close-up).
    draw("plain.png", {});
    draw("wall.png", {"--ground-ids", "Wall"});
    draw("ball.png", {"--ground-ids", "Ball", "--subject-ids", "Wall,Floor"});
    EXPECT_GT(meanGrey(dir / "wall.png", wall), meanGrey(dir / "plain.png", wall) + 0.02);
    EXPECT_GT(meanGrey(dir / "ball.png", ball), meanGrey(dir / "plain.png", ball) + 0.02);
    // What is not named ground is drawn as it was.
    EXPECT_NEAR(meanGrey(dir / "ball.png", wall), meanGrey(dir / "plain.png", wall), 0.02);
}

TEST_F(CompositeCli, GroundIdsNoObjectHasAreWarnedAboutOnce) {
    writeObjectsExr(dir / "g.exr");
    CliResult r = composite({(dir / "g.exr").string(), "-o", (dir / "out.png").string(), "-q", "--ground-ids",
                             "Lamp,Lamp,6a2fb16e"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_TRUE(contains(r.err, "no object in the frame has the ID 'Lamp'")) << r.err;
    EXPECT_EQ(r.err.find("'Lamp'"), r.err.rfind("'Lamp'")) << r.err;
    EXPECT_FALSE(contains(r.err, "6a2fb16e")) << r.err; // the ball's hash matches
}

TEST_F(CompositeCli, GroundIdsOnAFileWithoutAnObjectPassAreWarnedAbout) {
    writeNukeFrame(dir / "n.exr", 1);
    CliResult r =
        composite({(dir / "n.exr").string(), "-o", (dir / "out.png").string(), "-q", "--subject-ids", "3"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_TRUE(contains(r.err, "has no object ID pass")) << r.err;
}

TEST_F(CompositeCli, AnObjectBothGroundAndSubjectIsAUsageError) {
    writeObjectsExr(dir / "g.exr");
    writeFile(dir / "out.png", "sentinel");
    CliResult r = composite({(dir / "g.exr").string(), "-o", (dir / "out.png").string(), "--ground-ids",
                             "Ball", "--subject-ids", "wall,Ball"});
    EXPECT_EQ(r.exitCode, 64) << r.err;
    EXPECT_TRUE(contains(r.err, "'Ball' is given to both --ground-ids and --subject-ids")) << r.err;
    EXPECT_EQ(readFile(dir / "out.png"), "sentinel");
    r = composite({(dir / "g.exr").string(), "-o", (dir / "out.png").string(), "--ground-ids", ""});
    EXPECT_EQ(r.exitCode, 64) << r.err;
    EXPECT_TRUE(contains(r.err, "empty object ID")) << r.err;
}

} // namespace
} // namespace charcoal::testing
