// Runs the built `charcoal` executable as a user would, capturing its exit code and output.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace charcoal::testing {

struct CliResult {
    int exitCode = -1;
    std::string out; // standard output
    std::string err; // standard error
};

// Runs `charcoal args...` (CHARCOAL_CLI_PATH, set by CMake) with an empty standard input.
CliResult runCli(const std::vector<std::string>& args);
// Runs any program so (the viewer, the benchmarks).
CliResult runProgram(const std::string& program, const std::vector<std::string>& args);

// A fresh empty directory under the system temp directory, removed by the destructor.
class TempDir {
public:
    TempDir();
    ~TempDir();
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;
    const std::filesystem::path& path() const { return path_; }
    std::filesystem::path operator/(const std::string& name) const { return path_ / name; }
    // Every file in the directory, recursively, as paths relative to it.
    std::vector<std::string> files() const;

private:
    std::filesystem::path path_;
};

std::string readFile(const std::filesystem::path& path);
void writeFile(const std::filesystem::path& path, const std::string& bytes);

} // namespace charcoal::testing
