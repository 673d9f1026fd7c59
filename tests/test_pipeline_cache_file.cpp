// The command line's VkPipelineCache on disk (offline/device/pipeline_cache_file.h): where it lives, that
// only this driver's file is handed to the driver, that writes are atomic, and that a run which added
// nothing leaves the file alone. The environment each test sets is put back when it ends (ScopedEnv).
#include "offline/device/pipeline_cache_file.h"

#include "cli_runner.h"

#include <gtest/gtest.h>

#include <sys/stat.h>

#include <cstdlib>
#include <cstring>
#include <fstream>
#include <optional>
#include <string>

namespace charcoal::testing {
namespace {

VkPhysicalDeviceProperties someDriver() {
    VkPhysicalDeviceProperties p{};
    p.vendorID = 0x10005;
    p.deviceID = 0x2a;
    p.driverVersion = 0x1234;
    for (uint8_t i = 0; i < VK_UUID_SIZE; ++i)
        p.pipelineCacheUUID[i] = uint8_t(i * 17);
    return p;
}

// Sets (or with nullptr unsets) an environment variable for its lifetime and puts back what was there, so
// running the binary's tests in one process leaves the others the environment they started with.
class ScopedEnv {
public:
    ScopedEnv(const char* name, const char* value) : name_(name) {
        if (const char* old = std::getenv(name)) saved_ = old;
        value ? setenv(name, value, 1) : unsetenv(name);
    }
    ~ScopedEnv() { saved_ ? setenv(name_, saved_->c_str(), 1) : unsetenv(name_); }
    ScopedEnv(const ScopedEnv&) = delete;
    ScopedEnv& operator=(const ScopedEnv&) = delete;

private:
    const char* name_;
    std::optional<std::string> saved_;
};

// A cache as a driver would return it: its header, then `payload` bytes.
std::vector<char> cacheFor(const VkPhysicalDeviceProperties& p, size_t payload) {
    VkPipelineCacheHeaderVersionOne header{};
    header.headerSize = sizeof header;
    header.headerVersion = VK_PIPELINE_CACHE_HEADER_VERSION_ONE;
    header.vendorID = p.vendorID;
    header.deviceID = p.deviceID;
    std::memcpy(header.pipelineCacheUUID, p.pipelineCacheUUID, VK_UUID_SIZE);
    std::vector<char> data(sizeof header + payload, 'x');
    std::memcpy(data.data(), &header, sizeof header);
    return data;
}

void writeBytes(const std::filesystem::path& path, const std::vector<char>& data) {
    std::ofstream(path, std::ios::binary).write(data.data(), std::streamsize(data.size()));
}

TEST(PipelineCacheFile, LivesWhereTheEnvironmentSays) {
    const VkPhysicalDeviceProperties p = someDriver();
    ScopedEnv xdg("XDG_CACHE_HOME", nullptr), home("HOME", nullptr);
    std::optional<ScopedEnv> ours(std::in_place, "CHARCOAL_PIPELINE_CACHE", "/tmp/ours");
    std::optional<std::filesystem::path> path = offline::pipelineCachePath(p);
    ASSERT_TRUE(path);
    EXPECT_EQ(path->parent_path(), "/tmp/ours");
    const std::string name = path->filename().string();
    EXPECT_EQ(name.rfind("pipelines-10005-2a-1234-00112233", 0), 0u) << name; // vendor, device, driver, UUID
    EXPECT_NE(name.find("-charcoal"), std::string::npos) << name;             // and our version

    ours.reset();
    {
        ScopedEnv off("CHARCOAL_PIPELINE_CACHE", "off");
        EXPECT_FALSE(offline::pipelineCachePath(p));
    }
    ScopedEnv unset("CHARCOAL_PIPELINE_CACHE", nullptr);
    {
        ScopedEnv inXdg("XDG_CACHE_HOME", "/tmp/xdg"), alsoHome("HOME", "/tmp/home");
        EXPECT_EQ(offline::pipelineCachePath(p)->parent_path(), "/tmp/xdg/charcoal");
    }
    {
        ScopedEnv inHome("HOME", "/tmp/home");
        EXPECT_EQ(offline::pipelineCachePath(p)->parent_path(), "/tmp/home/.cache/charcoal");
    }
    EXPECT_FALSE(offline::pipelineCachePath(p)) << "no directory to keep it in: no cache";
}

TEST(PipelineCacheFile, HandsTheDriverOnlyItsOwnCompleteFile) {
    TempDir dir;
    const VkPhysicalDeviceProperties p = someDriver();
    const std::vector<char> ours = cacheFor(p, 100);
    writeBytes(dir / "ours.bin", ours);
    EXPECT_EQ(offline::readPipelineCache(dir / "ours.bin", p), ours);

    EXPECT_TRUE(offline::readPipelineCache(dir / "missing.bin", p).empty());
    VkPhysicalDeviceProperties other = p;
    other.vendorID = 0x10de;
    EXPECT_TRUE(offline::readPipelineCache(dir / "ours.bin", other).empty()) << "another vendor's";
    other = p;
    other.pipelineCacheUUID[3] ^= 1;
    EXPECT_TRUE(offline::readPipelineCache(dir / "ours.bin", other).empty()) << "another build's";
    writeBytes(dir / "short.bin", std::vector<char>(ours.begin(), ours.begin() + 10));
    EXPECT_TRUE(offline::readPipelineCache(dir / "short.bin", p).empty()) << "shorter than a header";
    std::vector<char> lying = ours;
    const uint32_t huge = 1u << 30;
    std::memcpy(lying.data(), &huge, sizeof huge); // headerSize beyond the file
    writeBytes(dir / "lying.bin", lying);
    EXPECT_TRUE(offline::readPipelineCache(dir / "lying.bin", p).empty());
}

TEST(PipelineCacheFile, WritesAtomicallyIntoANewDirectory) {
    TempDir dir;
    const std::vector<char> data = cacheFor(someDriver(), 5000);
    const std::filesystem::path path = dir / "a" / "b" / "cache.bin";
    ASSERT_TRUE(offline::writePipelineCache(path, data));
    EXPECT_EQ(offline::readPipelineCache(path, someDriver()), data);
    EXPECT_EQ(dir.files().size(), 1u) << "no temporary file left";
    EXPECT_FALSE(offline::writePipelineCache("/proc/not-a-directory/cache.bin", data));
}

// The command line keeps one file per driver, and a second run whose pipelines were all found leaves it as
// it is (same inode, same time): nothing rewritten.
TEST(PipelineCacheFile, ASecondRunThatAddsNothingLeavesTheFile) {
    TempDir dir;
    ScopedEnv inDir("CHARCOAL_PIPELINE_CACHE", dir.path().c_str());
    const std::string cube = "/usr/share/glmark2/models/cube.3ds";
    auto render = [&] {
        return runCli({"render", cube, "-o", (dir / "out.png").string(), "--size", "32x24", "-q"});
    };
    ASSERT_EQ(render().exitCode, 0);
    std::filesystem::path cache;
    for (const std::string& name : dir.files())
        if (name.rfind("pipelines-", 0) == 0) cache = dir / name;
    ASSERT_FALSE(cache.empty()) << "the first run saved the cache";
    struct stat before {};
    ASSERT_EQ(::stat(cache.c_str(), &before), 0);
    ASSERT_EQ(render().exitCode, 0);
    struct stat after {};
    ASSERT_EQ(::stat(cache.c_str(), &after), 0);
    EXPECT_EQ(after.st_ino, before.st_ino) << "the file was replaced";
    EXPECT_EQ(after.st_mtim.tv_sec, before.st_mtim.tv_sec);
    EXPECT_EQ(after.st_mtim.tv_nsec, before.st_mtim.tv_nsec);
}

} // namespace
} // namespace charcoal::testing
