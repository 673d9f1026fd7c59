#include "doc_sandbox.h"

#include "exr_test_files.h"

#include <ImfStandardAttributes.h>
#include <assimp/Exporter.hpp>
#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <stdexcept>

namespace charcoal::testing {

namespace {

namespace fs = std::filesystem;

constexpr const char* kBunny = "/usr/share/glmark2/models/bunny.obj";
constexpr int kRenderedFrames = 240; // the pages' sequences run to frame 240

void mustRun(const std::vector<std::string>& args) {
    CliResult r = runCli(args);
    if (r.exitCode != 0) throw std::runtime_error("making a fixture failed: " + r.err);
}

// A glTF binary of the bunny, written by assimp: the pages' `model.glb`.
void writeGlb(const fs::path& path) {
    Assimp::Importer importer;
    const aiScene* scene = importer.ReadFile(kBunny, aiProcess_Triangulate);
    if (!scene)
        throw std::runtime_error(std::string("assimp cannot read the bunny: ") + importer.GetErrorString());
    Assimp::Exporter exporter;
    if (exporter.Export(scene, "glb2", path.string()) != AI_SUCCESS)
        throw std::runtime_error(std::string("assimp cannot write glTF: ") + exporter.GetErrorString());
}

// Nuke's naming with camera-space normals and the camera matrix: the pages' `beauty_and_aovs.exr`.
void writeBeautyAndAovs(const fs::path& path) {
    TestPart aovs{"",
                  {normalChannel("N.X", 0), normalChannel("N.Y", 1), normalChannel("N.Z", 2),
                   uvChannel("uv.U", 0), uvChannel("uv.V", 1), beautyChannel("R", 0), beautyChannel("G", 1),
                   beautyChannel("B", 2), beautyChannel("A", 3)}};
    aovs.attributes = [](Imf::Header& header) { Imf::addWorldToCamera(header, Imath::M44f()); };
    writeTestExr(path, {aovs});
}

void link(const fs::path& target, const fs::path& name) {
    fs::create_directories(name.parent_path());
    fs::create_symlink(target, name);
}

} // namespace

DocSandbox::DocSandbox(fs::path scratch) : scratch_(std::move(scratch)), fixtures_(scratch_ / "fixtures") {
    fs::remove_all(scratch_);
    fs::create_directories(fixtures_);
    // Renders for diff's examples, whose images must be the same picture (their diff passes).
    mustRun({"render", kBunny, "--size", "64x48", "-q", "-o", (fixtures_ / "bunny.png").string()});
    mustRun({"render", kBunny, "--size", "64x48", "-q", "-o", (fixtures_ / "bunny.exr").string()});
    writeGlb(fixtures_ / "model.glb");
    writeBeautyAndAovs(fixtures_ / "beauty_and_aovs.exr");
    // Objects named in a Cryptomatte manifest, a floor and a wall among them: the pages' `still_life.exr`.
    writeObjectsExr(fixtures_ / "still_life.exr");
    // A render farm's output: the Blender fixture as every frame of a shot.
    const fs::path blender = fs::path(CHARCOAL_TEST_DATA_DIR) / "blender" / "cycles_multilayer.exr";
    for (int frame = 1; frame <= kRenderedFrames; ++frame) {
        char name[32];
        std::snprintf(name, sizeof name, "shot.%04d.exr", frame);
        link(blender, fixtures_ / "renders" / name);
    }
    link(blender, fixtures_ / "cycles_multilayer.exr");
    // The pages' OpenColorIO config: the colour tests' (ACEScg and linear Rec. 709).
    link(fs::path(CHARCOAL_TEST_DATA_DIR) / "ocio" / "config.ocio", fixtures_ / "config.ocio");
    // `charcoal` and the benchmarks resolve through PATH, `build/bin/...` through the link below.
    const fs::path bin = fs::path(CHARCOAL_CLI_PATH).parent_path();
    std::string path = bin.string() + ":" + std::getenv("PATH");
#ifdef CHARCOAL_PYTHON_PATH
    // `python3` is the interpreter the module was built for (docs/python.md), whatever PATH puts first.
    const fs::path python = scratch_ / "python-bin";
    fs::create_directories(python);
    link(CHARCOAL_PYTHON_PATH, python / "python3");
    path = python.string() + ":" + path;
#endif
    setenv("PATH", path.c_str(), 1);
}

fs::path DocSandbox::directoryFor(const std::string& page) {
    std::string folder = page;
    for (char& c : folder)
        if (c == '/' || c == '.') c = '_';
    const fs::path directory = scratch_ / "pages" / folder;
    fs::create_directories(directory);
    link(kBunny, directory / "bunny.obj");
    link(CHARCOAL_BUILD_DIR, directory / "build");
    for (const char* name : {"actual.png", "golden.png", "out.png"})
        link(fixtures_ / "bunny.png", directory / name);
    for (const char* name : {"out.exr", "golden.exr"})
        link(fixtures_ / "bunny.exr", directory / name);
    for (const char* name : {"model.glb", "beauty_and_aovs.exr", "still_life.exr", "renders",
                             "cycles_multilayer.exr", "config.ocio"})
        link(fixtures_ / name, directory / name);
    return directory;
}

CliResult DocSandbox::runPython(const std::string& script, const fs::path& directory) const {
    const fs::path file = directory / ".block.py";
    std::ofstream(file) << script;
    return run("PYTHONPATH='" + (fs::path(CHARCOAL_BUILD_DIR) / "python").string() + "' python3 .block.py\n",
               directory);
}

CliResult DocSandbox::run(const std::string& script, const fs::path& directory) const {
    const fs::path file = directory / ".block.sh";
    std::ofstream(file) << "set -euo pipefail\ncd '" << directory.string() << "'\n" << script;
    // A command that waits for a person (a window left open) fails by the timeout instead of hanging ctest.
    return runProgram("/usr/bin/timeout", {"300", "bash", file.string()});
}

} // namespace charcoal::testing
