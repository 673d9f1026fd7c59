// offline/io/exr_memory.h — OpenEXR files held in memory: how arrays handed to the Python module
// (python/, docs/python.md) reach the very decoder EXR files go through (exr::decodeGBuffer), so an array's
// G-buffer and the same G-buffer in a file are one picture, checked and converted by one piece of code.
#pragma once

#include <ImfIO.h>

#include <cstdint>
#include <string>
#include <vector>

namespace charcoal::io {

// Reads an EXR from bytes it owns. OpenEXR asks for the bytes in chunks (read) or, since the stream says it
// is memory-mapped, points into them (readMemoryMapped): no copy of the pixel data beyond the decode's.
class MemoryIStream final : public Imf::IStream {
public:
    MemoryIStream(std::string name, std::vector<char> bytes);
    bool isMemoryMapped() const override { return true; }
    bool read(char c[], int n) override;
    char* readMemoryMapped(int n) override;
    uint64_t tellg() override { return position_; }
    void seekg(uint64_t position) override;

private:
    std::vector<char> bytes_;
    uint64_t position_ = 0;
    void require(int n) const; // throws as a short file would
};

// Collects an EXR's bytes as OpenEXR writes them (it seeks back to fill in the chunk table).
class MemoryOStream final : public Imf::OStream {
public:
    explicit MemoryOStream(std::string name);
    void write(const char c[], int n) override;
    uint64_t tellp() override { return position_; }
    void seekp(uint64_t position) override { position_ = position; }
    std::vector<char> take() { return std::move(bytes_); }

private:
    std::vector<char> bytes_;
    uint64_t position_ = 0;
};

} // namespace charcoal::io
