#include "offline/device/pipeline_cache_file.h"

#include "charcoal/version.h"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>
#include <system_error>

namespace charcoal::offline {
namespace {

std::string hex(uint32_t value) {
    char text[16];
    std::snprintf(text, sizeof text, "%x", value);
    return text;
}

std::optional<std::filesystem::path> cacheDirectory() {
    if (const char* dir = std::getenv("CHARCOAL_PIPELINE_CACHE"); dir && *dir) {
        if (std::strcmp(dir, "off") == 0) return std::nullopt;
        return std::filesystem::path(dir);
    }
    if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg)
        return std::filesystem::path(xdg) / "charcoal";
    if (const char* home = std::getenv("HOME"); home && *home)
        return std::filesystem::path(home) / ".cache" / "charcoal";
    return std::nullopt;
}

} // namespace

std::optional<std::filesystem::path> pipelineCachePath(const VkPhysicalDeviceProperties& p) {
    std::optional<std::filesystem::path> dir = cacheDirectory();
    if (!dir) return std::nullopt;
    std::string uuid;
    for (uint8_t byte : p.pipelineCacheUUID) {
        char two[3];
        std::snprintf(two, sizeof two, "%02x", byte);
        uuid += two;
    }
    return *dir / ("pipelines-" + hex(p.vendorID) + "-" + hex(p.deviceID) + "-" + hex(p.driverVersion) + "-" +
                   uuid + "-charcoal" + CHARCOAL_VERSION_STRING + ".bin");
}

std::vector<char> readPipelineCache(const std::filesystem::path& path, const VkPhysicalDeviceProperties& p) {
    std::error_code error;
    const uintmax_t size = std::filesystem::file_size(path, error);
    if (error || size < sizeof(VkPipelineCacheHeaderVersionOne) || size > kMaxPipelineCacheBytes) return {};
    std::vector<char> data(size);
    std::ifstream in(path, std::ios::binary);
    if (!in.read(data.data(), std::streamsize(size))) return {};
    VkPipelineCacheHeaderVersionOne header;
    std::memcpy(&header, data.data(), sizeof header);
    // The driver checks this too; checking it here keeps a file of another driver (or garbage) away from it.
    if (header.headerSize < sizeof header || header.headerSize > size ||
        header.headerVersion != VK_PIPELINE_CACHE_HEADER_VERSION_ONE || header.vendorID != p.vendorID ||
        header.deviceID != p.deviceID ||
        std::memcmp(header.pipelineCacheUUID, p.pipelineCacheUUID, VK_UUID_SIZE) != 0)
        return {};
    return data;
}

bool writePipelineCache(const std::filesystem::path& path, const std::vector<char>& data) {
    std::error_code error;
    std::filesystem::create_directories(path.parent_path(), error);
    if (error) return false;
    std::filesystem::path temp = path;
    temp += ".tmp-" + std::to_string(::getpid());
    {
        std::ofstream out(temp, std::ios::binary | std::ios::trunc);
        if (!out.write(data.data(), std::streamsize(data.size())) || !out.flush()) {
            out.close();
            std::filesystem::remove(temp, error);
            return false;
        }
    }
    std::filesystem::rename(temp, path, error);
    if (error) std::filesystem::remove(temp, error);
    return !error;
}

uint64_t pipelineCacheDigest(const std::vector<char>& data) {
    uint64_t hash = 0xcbf29ce484222325ull;
    for (char c : data)
        hash = (hash ^ uint8_t(c)) * 0x100000001b3ull;
    return hash;
}

} // namespace charcoal::offline
