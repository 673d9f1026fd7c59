#include "offline/io/exr_memory.h"

#include <Iex.h>

#include <algorithm>
#include <cstring>

namespace charcoal::io {

MemoryIStream::MemoryIStream(std::string name, std::vector<char> bytes)
    : Imf::IStream(name.c_str()), bytes_(std::move(bytes)) {
}

void MemoryIStream::require(int n) const {
    if (n < 0 || position_ + uint64_t(n) > bytes_.size())
        throw IEX_NAMESPACE::InputExc("unexpected end of file (" + std::to_string(bytes_.size()) + " bytes)");
}

bool MemoryIStream::read(char c[], int n) {
    require(n);
    std::memcpy(c, bytes_.data() + position_, size_t(n));
    position_ += uint64_t(n);
    return position_ < bytes_.size();
}

char* MemoryIStream::readMemoryMapped(int n) {
    require(n);
    char* at = bytes_.data() + position_;
    position_ += uint64_t(n);
    return at;
}

void MemoryIStream::seekg(uint64_t position) {
    position_ = std::min<uint64_t>(position, bytes_.size());
}

MemoryOStream::MemoryOStream(std::string name) : Imf::OStream(name.c_str()) {
}

void MemoryOStream::write(const char c[], int n) {
    const uint64_t end = position_ + uint64_t(n);
    if (end > bytes_.size()) bytes_.resize(size_t(end));
    std::memcpy(bytes_.data() + position_, c, size_t(n));
    position_ = end;
}

} // namespace charcoal::io
