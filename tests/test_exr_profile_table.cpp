// Profiles are data: a convention charcoal does not know is one row of a table. Here a fictitious renderer
// ("Lumen": P.nx/ny/nz normals, tex.s/t UVs, mask coverage, a lumen.version attribute) is added to a table of
// this test's own — nothing else changes — and its files are detected, mapped and documented like the
// built-in ones.
#include "offline/exr/channel_profiles.h"
#include "offline/exr/gbuffer_from_exr.h"

#include "charcoal/error.h"
#include "exr_test_files.h"

#include <ImfStringAttribute.h>
#include <gtest/gtest.h>

#include <vector>

namespace charcoal::testing {
namespace {

using exr::Role;

// The whole of the new profile: one row.
exr::ProfileSpec lumenProfile() {
    exr::ProfileSpec lumen;
    lumen.name = "lumen";
    lumen.description = "the fictitious Lumen renderer: P.nx/ny/nz, tex.s/t, mask";
    lumen.claims = [](const exr::ChannelIndex& index) {
        const Imf::Header& header = index.file().header(0);
        return header.find("lumen.version") != header.end();
    };
    lumen.roles[size_t(Role::Normal)].channels = {{"P.nx", "P.ny", "P.nz"}};
    lumen.roles[size_t(Role::Uv)].channels = {{"tex.s", "tex.t"}};
    lumen.roles[size_t(Role::Coverage)].channels = {{"mask"}};
    lumen.fallback = "nuke"; // beauty, depth...: the generic names
    return lumen;
}

std::vector<exr::ProfileSpec> tableWithLumen() {
    std::vector<exr::ProfileSpec> table{lumenProfile()};
    for (const exr::ProfileSpec& spec : exr::builtinProfiles())
        table.push_back(spec);
    return table;
}

std::filesystem::path writeLumenFile(const std::filesystem::path& dir, bool withAttribute) {
    TestPart part;
    part.channels = {normalChannel("P.nx", 0), normalChannel("P.ny", 1), normalChannel("P.nz", 2),
                     uvChannel("tex.s", 0),    uvChannel("tex.t", 1),    coverageChannel("mask"),
                     beautyChannel("R", 0),    beautyChannel("G", 1),    beautyChannel("B", 2)};
    if (withAttribute)
        part.attributes = [](Imf::Header& h) { h.insert("lumen.version", Imf::StringAttribute("7.1")); };
    std::filesystem::path path = dir / (withAttribute ? "lumen.exr" : "unmarked.exr");
    writeTestExr(path, {part});
    return path;
}

class ProfileTable : public ::testing::Test {
protected:
    std::filesystem::path dir =
        std::filesystem::temp_directory_path() / ("charcoal-profile-table-" + std::to_string(::getpid()));
    void SetUp() override { std::filesystem::create_directories(dir); }
    void TearDown() override { std::filesystem::remove_all(dir); }
};

TEST_F(ProfileTable, ANewRowIsDetectedAndMapsEveryRoleItNames) {
    const std::vector<exr::ProfileSpec> table = tableWithLumen();
    io::ExrFile file(writeLumenFile(dir, true), 1);
    exr::ChannelMapping mapping = exr::mapChannels(file, {}, table);
    ASSERT_EQ(mapping.profile->name, "lumen");
    EXPECT_EQ(mapping[Role::Normal][0]->name, "P.nx");
    EXPECT_EQ(mapping[Role::Normal][2]->name, "P.nz");
    EXPECT_EQ(mapping[Role::Uv][1]->name, "tex.t");
    EXPECT_EQ(mapping[Role::Coverage][0]->name, "mask");
    // Roles the row lists none for come from its fallback's names.
    ASSERT_TRUE(mapping.has(Role::Beauty));
    EXPECT_EQ(mapping[Role::Beauty][0]->name, "R");

    // And the file decodes to the scene the channels were written from.
    exr::DecodedExr decoded = exr::decodeGBuffer(file, mapping, {});
    const render::HostGBuffer expected = sceneGBuffer();
    EXPECT_EQ(decoded.gbuffer.normalCoverage, expected.normalCoverage);
}

TEST_F(ProfileTable, ARowClaimsOnlyTheFilesItRecognises) {
    const std::vector<exr::ProfileSpec> table = tableWithLumen();
    io::ExrFile unmarked(writeLumenFile(dir, false), 1);
    exr::ChannelMapping mapping = exr::mapChannels(unmarked, {}, table);
    EXPECT_EQ(mapping.profile->name, "nuke"); // the catch-all, which finds no normal under these names
    EXPECT_FALSE(mapping.has(Role::Normal));
    // Named explicitly, the row applies to any file.
    exr::ProfileRequest request;
    request.profile = "lumen";
    EXPECT_TRUE(exr::mapChannels(unmarked, request, table).has(Role::Normal));
}

TEST_F(ProfileTable, TheRowDocumentsItselfAndNamesWhatIsMissing) {
    const std::vector<exr::ProfileSpec> table = tableWithLumen();
    EXPECT_EQ(exr::profileChoices(table), "auto, lumen, charcoal, blender or nuke");
    EXPECT_NE(exr::profileHelp(table).find("  lumen     the fictitious Lumen renderer: P.nx/ny/nz"),
              std::string::npos)
        << exr::profileHelp(table);
    // The built-in table does not know it: --profile lumen is refused with the names there are.
    try {
        exr::findProfile(exr::builtinProfiles(), "lumen");
        ADD_FAILURE() << "the built-in table has no lumen row";
    } catch (const Error& e) {
        EXPECT_STREQ(e.what(), "--profile 'lumen': expected auto, charcoal, blender or nuke");
    }
    // A missing role is reported with the row's own names.
    TestPart part;
    part.channels = {uvChannel("tex.s", 0), uvChannel("tex.t", 1), coverageChannel("mask")};
    part.attributes = [](Imf::Header& h) { h.insert("lumen.version", Imf::StringAttribute("7.1")); };
    writeTestExr(dir / "no_normal.exr", {part});
    io::ExrFile file(dir / "no_normal.exr", 1);
    exr::ChannelMapping mapping = exr::mapChannels(file, {}, table);
    const Role normal[] = {Role::Normal};
    try {
        exr::requireRoles(file, mapping, normal, "what the pass needs");
        ADD_FAILURE() << "the normal is missing";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("missing normal (P.nx/ny/nz)"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("with the lumen profile"), std::string::npos) << e.what();
    }
}

} // namespace
} // namespace charcoal::testing
