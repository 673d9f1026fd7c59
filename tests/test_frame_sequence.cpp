// Frame patterns and frame lists: what farms and compositors write must parse, anything else must be refused.
#include "offline/frames/frame_sequence.h"

#include "charcoal/error.h"
#include "cli_runner.h"
#include "error_message.h"

#include <gtest/gtest.h>

namespace charcoal::frames {
namespace {

// Found by fuzz_frame_sequence (fuzz/regressions/fuzz_frame_sequence): "shot.##007#xr" wrote frame 1 as
// "shot.01007..." and read it back as no frame at all, so a resume would redo it for ever.
TEST(FrameSequence, PlaceholderFollowedByADigitOrPlaceholderIsRefused) {
    for (const char* pattern : {"shot.##007#xr", "a.%04d1.exr", "b.####@.exr", "c.%02d%02d.exr"}) {
        const std::string message = errorOf([&] { FramePattern{pattern}; });
        EXPECT_NE(message.find("ambiguous"), std::string::npos) << pattern << ": " << message;
    }
    const FramePattern fine("shot.##_007.exr");
    EXPECT_EQ(fine.match(fine.path(12).string()), 12);
}

TEST(FrameSequence, HashesPadOneDigitEach) {
    FramePattern p("renders/shot.####.exr");
    EXPECT_TRUE(p.hasPlaceholder());
    EXPECT_EQ(p.path(7), "renders/shot.0007.exr");
    EXPECT_EQ(p.path(12345), "renders/shot.12345.exr");
    EXPECT_EQ(p.path(-7), "renders/shot.-0007.exr");
    EXPECT_EQ(FramePattern("f.#.exr").path(42), "f.42.exr");
}

TEST(FrameSequence, PrintfAndAtSignsPad) {
    EXPECT_EQ(FramePattern("shot.%04d.exr").path(7), "shot.0007.exr");
    EXPECT_EQ(FramePattern("shot.%d.exr").path(7), "shot.7.exr");
    EXPECT_EQ(FramePattern("shot.@.exr").path(7), "shot.7.exr");
    EXPECT_EQ(FramePattern("shot.@@@.exr").path(7), "shot.007.exr");
    EXPECT_EQ(FramePattern("100%%.%03d.png").path(5), "100%.005.png");
    // Every placeholder takes the same frame, the directory's too.
    EXPECT_EQ(FramePattern("v####/shot.####.exr").path(3), "v0003/shot.0003.exr");
}

TEST(FrameSequence, NoPlaceholderIsOneFile) {
    FramePattern p("beauty.exr");
    EXPECT_FALSE(p.hasPlaceholder());
    EXPECT_EQ(p.path(5), "beauty.exr");
}

TEST(FrameSequence, BadPrintfConversionsAreRefused) {
    EXPECT_NE(errorOf([] { FramePattern("shot.%s.exr"); }).find("'%s' is not a frame placeholder"),
              std::string::npos);
    EXPECT_NE(errorOf([] { FramePattern("shot.%4d.exr"); }).find("pads with spaces"), std::string::npos);
    EXPECT_NE(errorOf([] { FramePattern("shot.##########.exr"); }).find("padding of 10 digits"),
              std::string::npos);
}

TEST(FrameSequence, MatchInvertsPath) {
    FramePattern p("shot.####.exr");
    EXPECT_EQ(p.match("shot.0007.exr"), 7);
    EXPECT_EQ(p.match("shot.12345.exr"), 12345);
    EXPECT_EQ(p.match("shot.-0003.exr"), -3);
    EXPECT_FALSE(p.match("shot.007.exr"));   // too few digits for ####
    EXPECT_FALSE(p.match("shot.00007.exr")); // a leading zero beyond the padding
    EXPECT_FALSE(p.match("shot.0007.exr.tmp"));
    EXPECT_FALSE(p.match(".shot.0007.exr.tmp-1-0"));
    EXPECT_EQ(FramePattern("a.%d.b").match("a.0.b"), 0);
    EXPECT_FALSE(FramePattern("a.%d.b").match("a.07.b"));
}

TEST(FrameSequence, ListsRangesAndSteps) {
    EXPECT_EQ(parseFrameList("7"), (std::vector<int>{7}));
    EXPECT_EQ(parseFrameList("1-5"), (std::vector<int>{1, 2, 3, 4, 5}));
    EXPECT_EQ(parseFrameList("1-10x4"), (std::vector<int>{1, 5, 9}));
    EXPECT_EQ(parseFrameList("1,5,10-12"), (std::vector<int>{1, 5, 10, 11, 12}));
    EXPECT_EQ(parseFrameList("-2-1"), (std::vector<int>{-2, -1, 0, 1}));
    EXPECT_EQ(parseFrameList("-5--3"), (std::vector<int>{-5, -4, -3}));
    EXPECT_EQ(parseFrameList("5,1-3,2"), (std::vector<int>{5, 1, 2, 3})); // order kept, duplicates once
    EXPECT_EQ(parseFrameList("1-100x4").size(), 25u);
}

TEST(FrameSequence, BlendersDottedRangesAreRanges) {
    // `blender -f 1..24` and Blender's own frame_start..frame_end: the same frames as 1-24.
    EXPECT_EQ(parseFrameList("1..24"), parseFrameList("1-24"));
    EXPECT_EQ(parseFrameList("-3..-1"), (std::vector<int>{-3, -2, -1}));
    EXPECT_EQ(parseFrameList("1..9x4,20"), (std::vector<int>{1, 5, 9, 20}));
    EXPECT_NE(errorOf([] { parseFrameList("5..1"); }).find("'5..1' runs backwards"), std::string::npos);
    EXPECT_NE(errorOf([] { parseFrameList("1...3"); }).find("'1...3'"), std::string::npos);
}

TEST(FrameSequence, BadListsNameTheItem) {
    EXPECT_NE(errorOf([] { parseFrameList("10-1"); }).find("'10-1' runs backwards"), std::string::npos);
    EXPECT_NE(errorOf([] { parseFrameList("1-10x0"); }).find("step that is not a positive"),
              std::string::npos);
    EXPECT_NE(errorOf([] { parseFrameList("1,,2"); }).find("empty item"), std::string::npos);
    EXPECT_NE(errorOf([] { parseFrameList("a-b"); }).find("'a-b'"), std::string::npos);
    EXPECT_NE(errorOf([] { parseFrameList("5x2"); }).find("has a step but is not a range"),
              std::string::npos);
    EXPECT_NE(errorOf([] { parseFrameList("99999999999"); }).find("not a whole number"), std::string::npos);
    EXPECT_NE(errorOf([] { parseFrameList("0-2000000000"); }).find("more than 1000000 frames"),
              std::string::npos);
}

TEST(FrameSequence, FindFramesListsTheDirectory) {
    charcoal::testing::TempDir dir;
    for (const char* name : {"s.0003.exr", "s.0001.exr", "s.0010.exr", "s.0002.exr.tmp", "other.0004.exr"})
        charcoal::testing::writeFile(dir / name, "x");
    EXPECT_EQ(findFrames(FramePattern((dir / "s.####.exr").string())), (std::vector<int>{1, 3, 10}));
    EXPECT_TRUE(findFrames(FramePattern((dir / "none.####.exr").string())).empty());
    EXPECT_NE(errorOf([&] {
                  findFrames(FramePattern((dir / "missing/s.####.exr").string()));
              }).find("cannot list directory"),
              std::string::npos);
}

// A pattern whose padding is not the files' finds nothing; the message then names the padding that would.
TEST(FrameSequence, ANoMatchNamesThePaddingThatWouldMatch) {
    charcoal::testing::TempDir dir;
    for (const char* name : {"s.0003.exr", "s.0001.exr", "s.0010.exr", "t.7.exr"})
        charcoal::testing::writeFile(dir / name, "x");
    const std::string base = (dir / "").string();
    EXPECT_EQ(FramePattern(base + "s.%03d.exr").withPadding(4), base + "s.####.exr");
    EXPECT_EQ(otherPaddingHint(FramePattern(base + "s.###.exr")),
              "; '" + base + "s.####.exr' matches 3 files, frames 1 to 10");
    EXPECT_EQ(otherPaddingHint(FramePattern(base + "t.####.exr")),
              "; '" + base + "t.#.exr' matches 1 file, frame 7");
    EXPECT_EQ(otherPaddingHint(FramePattern(base + "u.####.exr")), "");
    EXPECT_EQ(otherPaddingHint(FramePattern(base + "s.0001.exr")), "") << "no placeholder, no hint";
}

} // namespace
} // namespace charcoal::frames
