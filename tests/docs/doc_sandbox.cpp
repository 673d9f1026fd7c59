#include "doc_sandbox.h"

#include "exr_test_files.h"

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <set>

namespace charcoal::testing {

namespace {

namespace fs = std::filesystem;

// The pages that still name a file a clone does not have: docs/drawing.md's `still_life.exr`, the drawing
// benchmark's Blender scene (bench/drawing.sh renders it in 4 minutes). Their copies also hold that name,
// made from the test data. Every other page's blocks must name what a reader's clone and system have; all
// write under out/ or /tmp.
const std::set<std::string> kPagesOnFixtureNames{"docs/drawing.md"};

void link(const fs::path& target, const fs::path& name) {
    fs::create_directories(name.parent_path());
    fs::create_symlink(target, name);
}

// A build tree or the outputs, which a fresh clone lacks (.gitignore's /build*/ and /out/), or the repository:
// the copy leaves them out, so a block finds only this build (`build`) and makes out/ itself.
bool leftOut(const std::string& topLevelName) {
    return topLevelName == ".git" || topLevelName == "out" || topLevelName.rfind("build", 0) == 0;
}

// `source`'s tree under `copy`, directories made and files linked: a block reads the clone's files, and what
// it writes lands in the copy, never in the clone.
void copyTree(const fs::path& source, const fs::path& copy, bool topLevel) {
    fs::create_directories(copy);
    for (const fs::directory_entry& entry : fs::directory_iterator(source)) {
        const std::string name = entry.path().filename().string();
        if (topLevel && leftOut(name)) continue;
        if (entry.is_directory() && !entry.is_symlink())
            copyTree(entry.path(), copy / name, false);
        else
            fs::create_symlink(entry.path(), copy / name);
    }
}

} // namespace

DocSandbox::DocSandbox(fs::path scratch) : scratch_(std::move(scratch)), fixtures_(scratch_ / "fixtures") {
    fs::remove_all(scratch_);
    fs::create_directories(scratch_ / "pages");
    // `charcoal` and the benchmarks resolve through PATH, as after the pages' `export PATH=$PWD/build/bin:$PATH`;
    // `build/bin/...` through each copy's `build`.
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

// The files kPagesOnFixtureNames's pages name, made once, when the first of those pages is run.
void DocSandbox::makeFixtures() {
    fs::create_directories(fixtures_);
    // Objects named in a Cryptomatte manifest, a floor and a wall among them: the page's `still_life.exr`.
    writeObjectsExr(fixtures_ / "still_life.exr");
}

fs::path DocSandbox::directoryFor(const std::string& page) {
    std::string folder = page;
    for (char& c : folder)
        if (c == '/' || c == '.') c = '_';
    const fs::path directory = scratch_ / "pages" / folder;
    fs::remove_all(directory);
    copyTree(CHARCOAL_SOURCE_DIR, directory, true);
    link(CHARCOAL_BUILD_DIR, directory / "build");
    if (kPagesOnFixtureNames.count(page) == 0) return directory;
    if (!fs::exists(fixtures_)) makeFixtures();
    link(fixtures_ / "still_life.exr", directory / "still_life.exr");
    return directory;
}

std::vector<std::string> DocSandbox::strays(const fs::path& directory) const {
    const fs::path source = CHARCOAL_SOURCE_DIR;
    std::vector<std::string> found;
    for (auto at = fs::recursive_directory_iterator(directory); at != fs::recursive_directory_iterator();
         ++at) {
        const fs::path relative = at->path().lexically_relative(directory);
        if (relative == "out") { // where outputs belong
            at.disable_recursion_pending();
            continue;
        }
        // The clone's files and `build` are links; a directory of the clone's is one copyTree made.
        const bool clones = at->is_symlink() || (at->is_directory() && fs::is_directory(source / relative) &&
                                                 !leftOut(relative.begin()->string()));
        if (!clones) {
            found.push_back(relative.string());
            at.disable_recursion_pending();
        }
    }
    std::sort(found.begin(), found.end());
    return found;
}

CliResult DocSandbox::runPython(const std::string& script, const fs::path& directory) const {
    const fs::path file = directory.string() + ".block.py"; // beside the copy, as run()'s script
    std::ofstream(file) << script;
    return run("PYTHONPATH='" + (fs::path(CHARCOAL_BUILD_DIR) / "python").string() + "' python3 '" +
                   file.string() + "'\n",
               directory);
}

CliResult DocSandbox::run(const std::string& script, const fs::path& directory) const {
    // Beside the copy, not in it, so that what is new in the copy is what the block wrote (strays()).
    const fs::path file = directory.string() + ".block.sh";
    std::ofstream(file) << "set -euo pipefail\ncd '" << directory.string() << "'\n" << script;
    // A command that waits for a person (a window left open) fails by the timeout instead of hanging ctest.
    return runProgram("/usr/bin/timeout", {"300", "bash", file.string()});
}

} // namespace charcoal::testing
