// fuzz/input_file.h — a fuzz input as a file the code under test can open by path, without touching the disk
// where possible: a memfd, reached as /proc/self/fd/N (the readers take paths, as the tools do).
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>

namespace charcoal::fuzz {

class InputFile {
public:
    InputFile(const uint8_t* data, size_t size);
    ~InputFile();
    InputFile(const InputFile&) = delete;
    InputFile& operator=(const InputFile&) = delete;
    const std::filesystem::path& path() const { return path_; }

private:
    int fd_ = -1;
    std::filesystem::path path_;
};

// A real file in a directory of this process, for readers that need a file name (assimp picks the format
// by extension): `name` inside /tmp/charcoal-fuzz-PID, rewritten on every call.
std::filesystem::path writeNamedFile(const std::string& name, const uint8_t* data, size_t size);

} // namespace charcoal::fuzz
