#include "offline/raster/isolated_import.h"

#include "charcoal/error.h"
#include "offline/raster/mesh_stream.h"

#include <cerrno>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <new>
#include <system_error>

#include <fcntl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

// AddressSanitizer reserves terabytes of address space for its shadow memory, so an address-space limit
// would make every allocation in the child fail; under it the deadline alone bounds the import.
#if defined(__SANITIZE_ADDRESS__)
#define CHARCOAL_ADDRESS_SANITIZER 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define CHARCOAL_ADDRESS_SANITIZER 1
#endif
#endif

namespace charcoal::raster {
namespace {

[[noreturn]] void fail(const std::filesystem::path& path, const std::string& what) {
    throw Error("cannot read model '" + path.string() + "': " + what);
}

std::string signalName(int signal) {
    const char* abbreviation = ::sigabbrev_np(signal);
    return abbreviation ? "SIG" + std::string(abbreviation) : "signal " + std::to_string(signal);
}

std::string secondsText(std::chrono::milliseconds duration) {
    char text[32];
    std::snprintf(text, sizeof text, "%g s", double(duration.count()) / 1000.0);
    return text;
}

std::string mebibytesText(uint64_t bytes) {
    return std::to_string(bytes >> 20) + " MiB";
}

// The address space the process has mapped now: the child's limit is this plus the import's budget.
uint64_t mappedBytes() {
    std::ifstream statm("/proc/self/statm");
    uint64_t pages = 0;
    statm >> pages;
    return pages * uint64_t(::sysconf(_SC_PAGESIZE));
}

// In the child: die by the signal itself, so the parent can name it. (Sanitizers install handlers that
// would turn a crash inside assimp into a report and exit code 1.)
void restoreDefaultCrashHandlers() {
    for (int signal : {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT, SIGXCPU, SIGPIPE})
        std::signal(signal, SIG_DFL);
}

void applyLimits(const ImportLimits& limits, uint64_t addressSpace) {
    // CPU time backs the parent's wall-clock deadline: a child left alone still stops.
    const rlim_t seconds = rlim_t(std::ceil(double(limits.timeout.count()) / 1000.0)) + 1;
    rlimit cpu{seconds, seconds + 1};
    ::setrlimit(RLIMIT_CPU, &cpu);
    if (!importMemoryLimited()) return;
    rlimit memory{rlim_t(addressSpace), rlim_t(addressSpace)};
    ::setrlimit(RLIMIT_AS, &memory);
}

[[noreturn]] void runChild(int fd, const std::function<Mesh()>& import, const ImportLimits& limits,
                           uint64_t addressSpace) {
    restoreDefaultCrashHandlers();
    applyLimits(limits, addressSpace);
    try {
        const Mesh mesh = import();
        writeMeshResult(fd, mesh);
    } catch (const std::bad_alloc&) {
        writeOutOfMemoryResult(fd);
    } catch (const std::length_error&) {
        writeOutOfMemoryResult(fd); // a vector asked for more than it can ever hold
    } catch (const std::exception& e) {
        writeErrorResult(fd, e.what());
    } catch (...) {
        writeErrorResult(fd, "the importer failed with an unknown exception");
    }
    ::_exit(0);
}

// Owns the child until it has been reaped: any way out of importIsolated kills and waits for it.
class Child {
public:
    explicit Child(pid_t pid) : pid_(pid) {}
    ~Child() {
        if (pid_ > 0) {
            ::kill(pid_, SIGKILL);
            waitFor();
        }
    }
    Child(const Child&) = delete;
    Child& operator=(const Child&) = delete;

    void kill() {
        ::kill(pid_, SIGKILL);
        waitFor();
    }
    int wait() { return waitFor(); }

private:
    pid_t pid_;
    int waitFor() {
        int status = 0;
        while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
        }
        pid_ = -1;
        return status;
    }
};

class Pipe {
public:
    Pipe() {
        if (::pipe2(fds_, O_CLOEXEC) != 0)
            throw Error(std::string("cannot start the model importer: pipe: ") + std::strerror(errno));
    }
    ~Pipe() {
        closeRead();
        closeWrite();
    }
    Pipe(const Pipe&) = delete;
    Pipe& operator=(const Pipe&) = delete;
    int read() const { return fds_[0]; }
    int write() const { return fds_[1]; }
    void closeRead() { close(0); }
    void closeWrite() { close(1); }

private:
    int fds_[2] = {-1, -1};
    void close(int end) {
        if (fds_[end] >= 0) ::close(fds_[end]);
        fds_[end] = -1;
    }
};

} // namespace

bool importMemoryLimited() {
#if defined(CHARCOAL_ADDRESS_SANITIZER)
    return false;
#else
    return true;
#endif
}

uint64_t defaultImportMemory(const std::filesystem::path& path) {
    std::error_code error;
    const uint64_t size = std::filesystem::file_size(path, error);
    return (uint64_t(2) << 30) + (error ? 0 : size * 16);
}

Mesh importIsolated(const std::filesystem::path& path, const std::function<Mesh()>& import,
                    const ImportLimits& limits) {
    const uint64_t budget = limits.memoryBytes ? limits.memoryBytes : defaultImportMemory(path);
    const uint64_t addressSpace = mappedBytes() + budget;
    Pipe pipe;
    // Anything buffered now would be written twice, by the child too, if the child flushed it.
    std::fflush(nullptr);
    const auto deadline = std::chrono::steady_clock::now() + limits.timeout;
    const pid_t pid = ::fork();
    if (pid < 0) throw Error(std::string("cannot start the model importer: fork: ") + std::strerror(errno));
    if (pid == 0) {
        pipe.closeRead();
        runChild(pipe.write(), import, limits, addressSpace);
    }
    Child child(pid);
    pipe.closeWrite();
    StreamResult result = readMeshResult(pipe.read(), deadline);
    pipe.closeRead();
    if (result.kind == StreamResult::Kind::Timeout) {
        child.kill();
        fail(path, "gave up after " + secondsText(limits.timeout) +
                       ": the importer did not finish (a damaged file, or a model too big for the limit)");
    }
    const int status = child.wait();
    switch (result.kind) {
    case StreamResult::Kind::Mesh:
        return std::move(result.mesh);
    case StreamResult::Kind::Error:
        throw Error(result.message);
    case StreamResult::Kind::OutOfMemory:
        fail(path, "the importer ran out of memory (its limit is " + mebibytesText(budget) +
                       "): the file's counts claim more than that, or the model is too big for it");
    default:
        break;
    }
    if (WIFSIGNALED(status) && WTERMSIG(status) == SIGXCPU)
        fail(path,
             "gave up after " + secondsText(limits.timeout) + " of CPU time: the importer did not finish");
    if (WIFSIGNALED(status)) fail(path, "the importer crashed (" + signalName(WTERMSIG(status)) + ")");
    if (result.kind == StreamResult::Kind::Malformed)
        fail(path, "the importer sent a malformed result (" + result.message + ")");
    fail(path,
         "the importer stopped without a result (exit status " + std::to_string(WEXITSTATUS(status)) + ")");
}

} // namespace charcoal::raster
