// Where the documentation's commands run (test_doc_commands.cpp): a scratch copy of the clone's root per page
// (its directories made afresh, its files links to the clone's, `build` a link to this build, no out/), in
// which a block runs as it does from a reader's clone after `export PATH=$PWD/build/bin:$PATH`: so
// `tests/data/...` and `build/bin/charcoal_viewer` resolve, a name that is not in the clone does not, and a
// file a block writes outside out/ and /tmp is seen (strays()) without touching the clone.
#pragma once

#include "cli_runner.h"

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace charcoal::testing {

class DocSandbox {
public:
    // Empties `scratch`, where the pages' copies go, and puts the build's bin/ first on PATH.
    explicit DocSandbox(std::filesystem::path scratch);

    // A fresh copy of the clone's root for `page`. Only for the pages that still name files the clone lacks
    // (kPagesOnFixtureNames in doc_sandbox.cpp), those names resolve too, to files made from the test data.
    std::filesystem::path directoryFor(const std::string& page);

    // What is in `directory` (a copy from directoryFor) that the clone's root does not have, outside out/:
    // files and directories a block wrote where a reader's clone would have kept them. Relative paths.
    std::vector<std::string> strays(const std::filesystem::path& directory) const;

    // Runs `script` with bash (-e -u -o pipefail) in `directory`, with the build's bin/ first on PATH.
    CliResult run(const std::string& script, const std::filesystem::path& directory) const;
    // A ```python block: the script run by the module's interpreter (CHARCOAL_PYTHON) in `directory`,
    // with the build tree's package on PYTHONPATH, as docs/python.md says a script can use it.
    CliResult runPython(const std::string& script, const std::filesystem::path& directory) const;

private:
    void makeFixtures();

    std::filesystem::path scratch_, fixtures_;
};

} // namespace charcoal::testing
