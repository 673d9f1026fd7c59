#include "input_file.h"

#include <cstdio>
#include <cstdlib>
#include <fstream>

#include <sys/mman.h>
#include <unistd.h>

namespace charcoal::fuzz {

InputFile::InputFile(const uint8_t* data, size_t size) {
    fd_ = ::memfd_create("fuzz-input", MFD_CLOEXEC);
    if (fd_ < 0) {
        std::perror("memfd_create");
        std::abort(); // the harness cannot run: not a finding
    }
    for (size_t done = 0; done < size;) {
        const ssize_t written = ::write(fd_, data + done, size - done);
        if (written <= 0) std::abort();
        done += size_t(written);
    }
    path_ = "/proc/self/fd/" + std::to_string(fd_);
}

InputFile::~InputFile() {
    ::close(fd_);
}

std::filesystem::path writeNamedFile(const std::string& name, const uint8_t* data, size_t size) {
    const std::filesystem::path directory =
        std::filesystem::temp_directory_path() / ("charcoal-fuzz-" + std::to_string(::getpid()));
    std::filesystem::create_directories(directory);
    const std::filesystem::path path = directory / name;
    std::ofstream(path, std::ios::binary | std::ios::trunc)
        .write(reinterpret_cast<const char*>(data), std::streamsize(size));
    return path;
}

} // namespace charcoal::fuzz
