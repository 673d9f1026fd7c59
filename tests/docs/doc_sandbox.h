// Where the documentation's commands run (test_doc_commands.cpp): a scratch directory per page holding, under
// the names the pages use, files made from the test data — so `charcoal render bunny.obj`, `charcoal
// composite 'renders/shot.####.exr'` and `build/bin/charcoal_viewer` mean what a reader's would.
#pragma once

#include "cli_runner.h"

#include <filesystem>
#include <memory>
#include <string>

namespace charcoal::testing {

class DocSandbox {
public:
    // Makes the shared fixtures once (under `scratch`): renders, EXRs and a glTF file.
    explicit DocSandbox(std::filesystem::path scratch);

    // A fresh directory for `page` in which every fixture name resolves (symlinks to the fixtures).
    std::filesystem::path directoryFor(const std::string& page);

    // Runs `script` with bash (-e -u -o pipefail) in `directory`, with the build's bin/ first on PATH.
    CliResult run(const std::string& script, const std::filesystem::path& directory) const;
    // A ```python block: the script run by the module's interpreter (CHARCOAL_PYTHON) in `directory`,
    // with the build tree's package on PYTHONPATH, as docs/python.md says a script can use it.
    CliResult runPython(const std::string& script, const std::filesystem::path& directory) const;

private:
    std::filesystem::path scratch_, fixtures_;
};

} // namespace charcoal::testing
