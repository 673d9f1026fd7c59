// A VkPipelineCache kept on disk between runs of the tools, so a second run skips what the driver can
// reuse of pipeline compilation. One file per driver and charcoal version, in the XDG cache directory:
//   $CHARCOAL_PIPELINE_CACHE (a directory; "off" disables it), else $XDG_CACHE_HOME/charcoal, else
//   $HOME/.cache/charcoal; file pipelines-<vendor>-<device>-<driver version>-<cache UUID>-<charcoal>.bin.
// A missing, unreadable, truncated or foreign file is an empty cache, never an error: the cache can only
// save time. Writes are atomic (a temporary file, then rename), so concurrent runs never see half a file.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <filesystem>
#include <optional>
#include <vector>

namespace charcoal::offline {

// Where this driver's cache lives, or nothing when caching is off or there is no cache directory.
std::optional<std::filesystem::path> pipelineCachePath(const VkPhysicalDeviceProperties& properties);

// The file's contents when its header is this device's (VkPipelineCacheHeaderVersionOne: vendor, device,
// UUID) and it is at most kMaxPipelineCacheBytes; else empty.
inline constexpr uint64_t kMaxPipelineCacheBytes = 64ull << 20;
std::vector<char> readPipelineCache(const std::filesystem::path& path,
                                    const VkPhysicalDeviceProperties& properties);

// Best effort: creates the directory and replaces the file atomically; returns false on any failure.
bool writePipelineCache(const std::filesystem::path& path, const std::vector<char>& data);

// A 64-bit FNV-1a digest of the cache's bytes: a run whose driver added nothing to what it read (every
// pipeline found) leaves the file as it is instead of rewriting it, which on a GPU driver can be megabytes
// per run, from every job of a CI that shares the directory.
uint64_t pipelineCacheDigest(const std::vector<char>& data);

} // namespace charcoal::offline
