// What charcoal_viewer's mouse and keys do (tools/viewer/controls.h): no window, only the event -> view
// mapping the frame loop applies once per frame.
#include "cli_runner.h"
#include "command_line.h"
#include "controls.h"

#include <GLFW/glfw3.h>
#include <gtest/gtest.h>

namespace charcoal::viewer {
namespace {

using testing::TempDir;
using testing::writeFile;

constexpr float kAspect = 1.0f;

InputEvents keys(std::initializer_list<KeyPress> presses) {
    InputEvents events;
    events.keys.assign(presses.begin(), presses.end());
    return events;
}

ControlResult apply(const InputEvents& events, ViewSettings& view) {
    return applyEvents(events, kAspect, ViewSettings{}, view);
}

TEST(ViewerControls, DragOrbitsAndClampsPitch) {
    ViewSettings view;
    InputEvents drag;
    drag.dragX = 25; // 0.4 degree per pixel, right turns the model right: yaw decreases
    drag.dragY = 1000;
    ControlResult result = apply(drag, view);
    EXPECT_TRUE(result.cameraChanged);
    EXPECT_FALSE(result.paramsChanged);
    EXPECT_FLOAT_EQ(view.camera.yawDegrees, 20.0f);
    EXPECT_FLOAT_EQ(view.camera.pitchDegrees, 89.0f);
}

TEST(ViewerControls, ArrowsOrbitLikeADragAndShiftArrowsMoveTheLight) {
    ViewSettings view;
    apply(keys({{GLFW_KEY_RIGHT, false}, {GLFW_KEY_UP, false}}), view);
    EXPECT_FLOAT_EQ(view.camera.yawDegrees, 25.0f);
    EXPECT_FLOAT_EQ(view.camera.pitchDegrees, 10.0f);
    EXPECT_EQ(view.params.light, Params{}.light);

    ViewSettings lit;
    ControlResult result = apply(keys({{GLFW_KEY_RIGHT, true}}), lit);
    EXPECT_TRUE(result.paramsChanged);
    EXPECT_FALSE(result.cameraChanged);
    EXPECT_EQ(lit.camera.yawDegrees, ViewSettings{}.camera.yawDegrees);
    EXPECT_NE(lit.params.light, Params{}.light);
    EXPECT_TRUE(validateParams(lit.params).empty());
}

// [ and ] roll the camera 5 degrees a press, ] clockwise as --roll is, wrapping at 180.
TEST(ViewerControls, BracketsRollTheCamera) {
    ViewSettings view;
    ControlResult result =
        apply(keys({{GLFW_KEY_RIGHT_BRACKET, false}, {GLFW_KEY_RIGHT_BRACKET, false}}), view);
    EXPECT_TRUE(result.cameraChanged);
    EXPECT_FLOAT_EQ(view.camera.rollDegrees, 10.0f);
    apply(keys({{GLFW_KEY_LEFT_BRACKET, false}}), view);
    EXPECT_FLOAT_EQ(view.camera.rollDegrees, 5.0f);
    view.camera.rollDegrees = 178.0f;
    apply(keys({{GLFW_KEY_RIGHT_BRACKET, false}}), view);
    EXPECT_FLOAT_EQ(view.camera.rollDegrees, -177.0f);
    EXPECT_NE(renderCommand("charcoal", "m.obj", false, 4, 64, 48, view).find("--roll -177"),
              std::string::npos)
        << renderCommand("charcoal", "m.obj", false, 4, 64, 48, view);
}

TEST(ViewerControls, WheelZoomStartsFromTheFittedDistanceAndStaysOutsideTheModel) {
    ViewSettings view;
    InputEvents wheel;
    wheel.scroll = 1;
    apply(wheel, view);
    EXPECT_NEAR(view.camera.distance, raster::fitDistance(view.camera.fovYDegrees, kAspect) * 0.9f, 1e-3f);
    wheel.scroll = 100;
    apply(wheel, view);
    EXPECT_FLOAT_EQ(view.camera.distance, 1.05f);
    apply(keys({{GLFW_KEY_MINUS, false}}), view);
    EXPECT_GT(view.camera.distance, 1.05f);
}

TEST(ViewerControls, ParamKeysStepToShortDecimalsAndStopAtTheRange) {
    ViewSettings view;
    apply(keys({{GLFW_KEY_A, false}, {GLFW_KEY_F, false}}), view);
    EXPECT_EQ(view.params.alpha, 2.1f); // exactly the float `--alpha 2.1` parses to
    EXPECT_EQ(view.params.ratio, 0.55f);
    InputEvents many;
    for (int i = 0; i < 40; ++i)
        many.keys.push_back({GLFW_KEY_R, false});
    apply(many, view);
    EXPECT_EQ(view.params.ratio, 1.0f);
    EXPECT_TRUE(validateParams(view.params).empty());
}

TEST(ViewerControls, EveryKeyInTheHelpKeepsTheParamsValid) {
    ViewSettings view;
    InputEvents all;
    for (int key = GLFW_KEY_SPACE; key <= GLFW_KEY_LAST; ++key)
        if (key != GLFW_KEY_BACKSPACE)
            for (int repeat = 0; repeat < 60; ++repeat)
                all.keys.push_back({key, repeat % 2 == 1});
    apply(all, view);
    EXPECT_TRUE(validateParams(view.params).empty()) << validateParams(view.params);
    EXPECT_NE(helpText().find("paper-relief"), std::string::npos);
}

TEST(ViewerControls, SeedStepsBothWaysAndBackspaceResets) {
    ViewSettings initial;
    initial.params.alpha = 3;
    ViewSettings view = initial;
    applyEvents(keys({{GLFW_KEY_S, false}, {GLFW_KEY_S, false}}), kAspect, initial, view);
    EXPECT_EQ(view.params.seed, 3u);
    view.params.seed = 0;
    applyEvents(keys({{GLFW_KEY_S, true}}), kAspect, initial, view);
    EXPECT_EQ(view.params.seed, 0u);
    applyEvents(keys({{GLFW_KEY_Z, false}, {GLFW_KEY_LEFT, false}}), kAspect, initial, view);
    ControlResult result = applyEvents(keys({{GLFW_KEY_BACKSPACE, false}}), kAspect, initial, view);
    EXPECT_TRUE(result.paramsChanged && result.cameraChanged);
    EXPECT_EQ(view.params, initial.params);
    EXPECT_EQ(view.camera.yawDegrees, initial.camera.yawDegrees);
}

TEST(ViewerControls, QuitAndHelp) {
    ViewSettings view;
    EXPECT_TRUE(apply(keys({{GLFW_KEY_ESCAPE, false}}), view).quitRequested);
    EXPECT_TRUE(apply(keys({{GLFW_KEY_Q, false}}), view).quitRequested);
    EXPECT_TRUE(apply(keys({{GLFW_KEY_H, false}}), view).helpRequested);
}

TEST(ViewerControls, RenderCommandNamesTheViewAndOnlyChangedParams) {
    ViewSettings view;
    apply(keys({{GLFW_KEY_R, false}, {GLFW_KEY_S, false}}), view);
    std::string command = renderCommand("charcoal", "my model.obj", true, 4, 640, 480, view);
    EXPECT_EQ(command,
              "charcoal render 'my model.obj' -o charcoal.png --size 640x480 --up z --yaw 30 --pitch 15 "
              "--ratio 0.65 --seed 2");
    EXPECT_EQ(renderCommand("charcoal", "bunny.obj", false, 1, 640, 480, ViewSettings{}),
              "charcoal render bunny.obj -o charcoal.png --size 640x480 --samples 1 --yaw 30 --pitch 15");
    ViewSettings following;
    following.dynamicPaper = true;
    EXPECT_EQ(renderCommand("charcoal", "bunny.obj", false, 4, 640, 480, following),
              "charcoal render bunny.obj -o charcoal.png --size 640x480 --yaw 30 --pitch 15 --dynamic-paper");
}

// The copied command runs as pasted, and runs the viewer's own build: bare `charcoal` when PATH finds the
// charcoal beside the viewer, its path when PATH finds none or another.
TEST(ViewerControls, TheCopiedCommandNamesTheCharcoalBesideTheViewer) {
    TempDir dir;
    auto makeExecutable = [](const std::filesystem::path& file) {
        std::filesystem::create_directories(file.parent_path());
        writeFile(file, "#!/bin/sh\n");
        std::filesystem::permissions(file, std::filesystem::perms::owner_all);
    };
    const std::filesystem::path bin = dir / "build tree" / "bin";
    makeExecutable(bin / "charcoal");
    makeExecutable(bin / "charcoal_viewer");
    makeExecutable(dir / "other" / "charcoal");
    const std::string viewer = (bin / "charcoal_viewer").string();
    const std::string sibling =
        std::string("'").append((bin / "charcoal").string()).append("'"); // quoted: a space
    EXPECT_EQ(charcoalProgram("", viewer), sibling) << "not on PATH: a build tree";
    EXPECT_EQ(charcoalProgram(nullptr, viewer), sibling);
    EXPECT_EQ(charcoalProgram(("/nonexistent:" + bin.string()).c_str(), viewer), "charcoal");
    EXPECT_EQ(charcoalProgram(((dir / "other").string() + ":" + bin.string()).c_str(), viewer), sibling)
        << "another charcoal comes first on PATH";
    EXPECT_EQ(charcoalProgram((dir / "other").string().c_str(), (dir / "lone" / "charcoal_viewer").string()),
              "charcoal")
        << "no charcoal beside the viewer: the one on PATH";
    writeFile(dir / "plain" / "charcoal", "not executable");
    EXPECT_EQ(charcoalProgram((dir / "plain").string().c_str(), viewer), sibling) << "a file that cannot run";
}

TEST(ViewerControls, ParamsLineHasEveryFieldOfTheTables) {
    const std::string line = paramsLine(Params{});
    size_t at = 0;
    for (const ParamField& field : paramFields()) { // in the tables' order
        at = line.find(std::string(field.name) + " ", at);
        EXPECT_NE(at, std::string::npos) << field.name << " in: " << line;
    }
    for (const ParamChoice& choice : paramChoices())
        EXPECT_NE(line.find(std::string(choice.name) + " " + choice.values[0]), std::string::npos) << line;
    EXPECT_TRUE(line.find("ratio 0.6") != std::string::npos && line.find("light -1,0.6,0.6") == 0) << line;
    EXPECT_EQ(line.substr(line.size() - 6), "seed 1");
}

TEST(ViewerControls, CompositeCommandGivesTheLightOnlyWhenItIsNotTheFiles) {
    Params params;
    params.ratio = 0.35f;
    const Vec3 fileLight{0.2f, 0.9f, 0.1f};
    params.light = fileLight;
    EXPECT_EQ(compositeCommand("charcoal", "shot.exr", std::nullopt, params, fileLight),
              "charcoal composite shot.exr -o charcoal.png --ratio 0.35");
    // Moved back to Params{}'s light, which is not the file's: said, though it is the default.
    params.light = Params{}.light;
    EXPECT_EQ(
        compositeCommand("charcoal", "renders/shot.####.exr", 12, params, fileLight),
        "charcoal composite 'renders/shot.####.exr' --frames 12 -o 'charcoal.####.png' --light -1,0.6,0.6 "
        "--ratio 0.35");
}

} // namespace
} // namespace charcoal::viewer
