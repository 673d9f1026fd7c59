// Runs the built `charcoal` executable as a user would, capturing its exit code and output.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace charcoal::testing {

struct CliResult {
    int exitCode = -1;  // 128 + the signal when it was killed
    std::string out;    // standard output
    std::string err;    // standard error
    long peakRssKb = 0; // the child's peak resident memory (getrusage ru_maxrss, KiB)
};

// Limits set in the child before it runs `charcoal`.
struct CliLimits {
    // RLIMIT_FSIZE with SIGXFSZ ignored: writes past it fail with EFBIG, as a full disk fails with ENOSPC.
    long long maxFileBytes = -1;
};

// Runs `charcoal args...` (CHARCOAL_CLI_PATH, set by CMake) with an empty standard input.
CliResult runCli(const std::vector<std::string>& args, const CliLimits& limits = {});
// Runs any program so (the viewer, the benchmarks).
CliResult runProgram(const std::string& program, const std::vector<std::string>& args,
                     const CliLimits& limits = {});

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
