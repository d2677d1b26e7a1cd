#include "io/whole_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstring>

#include "cli/input_error.hpp"
#include "io/input_text.hpp"

namespace halftruck::host {

namespace {

// The temporaries open now, for the signal handler: each slot holds a name
// owned by its WholeFile (or null). Lock-free atomics, so the handler may
// read them; a tool keeps a few files open at a time, far fewer than the slots.
constexpr int kSlots = 256;
std::atomic<const char*> g_partial[kSlots];
static_assert(std::atomic<const char*>::is_always_lock_free, "the signal handler reads the slots");

int hold(const char* name) {
    for (int i = 0; i < kSlots; ++i) {
        const char* expected = nullptr;
        if (g_partial[i].compare_exchange_strong(expected, name)) return i;
    }
    return -1;  // not removed on a signal; still never under the final name
}

void release(int slot) {
    if (slot >= 0) g_partial[slot].store(nullptr);
}

// Scratch directories (a plot's), removed after the files in them.
constexpr int kDirSlots = 16;
std::atomic<const char*> g_scratch_dir[kDirSlots];

extern "C" void remove_partial_and_die(int signal_number) {
    for (auto& slot : g_partial)
        if (const char* name = slot.load()) ::unlink(name);  // async-signal-safe
    for (auto& slot : g_scratch_dir)
        if (const char* name = slot.load()) ::rmdir(name);
    std::signal(signal_number, SIG_DFL);
    std::raise(signal_number);
}

std::string directory_of(const std::string& path) {
    const std::size_t slash = path.find_last_of('/');
    if (slash == std::string::npos) return ".";
    return slash == 0 ? "/" : path.substr(0, slash);
}

// The path's own checks: what opening it for writing would have refused.
// True when it is a regular file or does not exist (then it is written under a
// temporary name); false when it is something else (written directly).
bool regular_or_absent(const std::string& path) {
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0) return true;  // absent (or unreadable: the temporary tells)
    if (S_ISDIR(st.st_mode))
        throw InputError("cannot create " + text::quote(path) + ": " + std::strerror(EISDIR));
    if (!S_ISREG(st.st_mode)) return false;
    if (::access(path.c_str(), W_OK) != 0)
        throw InputError("cannot create " + text::quote(path) + ": " + std::strerror(errno));
    return true;
}

// The file a path names, through its symbolic links (dangling ones too): the
// file written and renamed onto is the link's target, so the link stays a link,
// as fopen(path, "w") would leave it. Links are followed as the kernel does,
// at most 40 deep; a loop is left to open() to report (ELOOP).
std::string through_links(const std::string& path) {
    std::string p = path;
    for (int depth = 0; depth < 40; ++depth) {
        struct stat st {};
        if (::lstat(p.c_str(), &st) != 0 || !S_ISLNK(st.st_mode)) return p;
        char target[4096];
        const ssize_t n = ::readlink(p.c_str(), target, sizeof target - 1);
        if (n <= 0) return p;
        target[n] = '\0';
        const std::string t(target, static_cast<std::size_t>(n));
        const std::size_t slash = p.find_last_of('/');
        p = (t[0] == '/' || slash == std::string::npos) ? t : p.substr(0, slash + 1) + t;
    }
    return path;
}

std::string partial_name(const std::string& path) {
    static std::atomic<unsigned> counter{0};
    const std::size_t slash = path.find_last_of('/');
    std::string base = slash == std::string::npos ? path : path.substr(slash + 1);
    if (base.size() > 64) base.resize(64);  // the temporary's name must fit NAME_MAX too
    return (slash == std::string::npos ? std::string() : path.substr(0, slash + 1)) + "." + base +
           ".partial-" + std::to_string(::getpid()) + "-" + std::to_string(counter++);
}

}  // namespace

WholeFile::WholeFile(const std::string& path, Probe probe) : path_(path) {
    if (path.empty()) throw InputError("cannot create '': an empty file name");
    if (!regular_or_absent(path)) {
        // A FIFO or a device is written directly. Opened only to check it, a
        // FIFO would wait for its reader and then hand it an end of file before
        // the run's output: a check is the permission's alone.
        if (probe == Probe::check_only) {
            if (::access(path.c_str(), W_OK) != 0)
                throw InputError("cannot create " + text::quote(path) + ": " + std::strerror(errno));
            return;
        }
        file_ = std::fopen(path.c_str(), "w");
        if (!file_) throw InputError("cannot create " + text::quote(path) + ": " + std::strerror(errno));
        return;
    }
    target_ = through_links(path);
    partial_ = partial_name(target_);
    // As fopen(path, "w") would: 0666 less the umask; O_EXCL, since the name is ours alone.
    const int fd = ::open(partial_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd < 0) {
        const int error = errno;
        throw InputError("cannot create " + text::quote(path) + ": " + std::strerror(error) +
                         (error == ENOENT ? "" : " (in " + text::quote(directory_of(path)) + ")"));
    }
    slot_ = hold(partial_.c_str());
    file_ = ::fdopen(fd, "w");
    if (!file_) {
        const int error = errno;
        ::close(fd);
        discard();
        throw InputError("cannot create " + text::quote(path) + ": " + std::strerror(error));
    }
}

WholeFile::~WholeFile() {
    if (file_) std::fclose(file_);
    file_ = nullptr;
    discard();
}

void WholeFile::discard() {
    if (partial_.empty()) return;
    ::unlink(partial_.c_str());
    release(slot_);
    slot_ = -1;
    partial_.clear();
}

void WholeFile::commit(bool failed, int failed_errno) {
    if (!file_) return;
    errno = 0;
    const bool write_failed = failed || std::ferror(file_) != 0;
    const bool flush_failed = std::fflush(file_) != 0;
    int error = failed_errno ? failed_errno : errno;
    const bool close_failed = std::fclose(file_) != 0;
    if (error == 0) error = errno;
    file_ = nullptr;
    if (write_failed || flush_failed || close_failed) {
        discard();
        throw InputError("writing " + text::quote(path_) + " failed" +
                         (error ? std::string(": ") + std::strerror(error) : std::string()));
    }
    if (partial_.empty()) return;
    if (std::rename(partial_.c_str(), target_.c_str()) != 0) {
        error = errno;
        discard();
        throw InputError("cannot create " + text::quote(path_) + ": " + std::strerror(error));
    }
    release(slot_);
    slot_ = -1;
    partial_.clear();
}

void write_whole_file(const std::string& path, const std::string& bytes) {
    WholeFile file(path);
    errno = 0;
    const bool written =
        bytes.empty() || std::fwrite(bytes.data(), 1, bytes.size(), file.stream()) == bytes.size();
    file.commit(!written, written ? 0 : errno);
}

void check_writable(const std::string& path) {
    WholeFile probe(path, WholeFile::Probe::check_only);  // created and, never committed, removed
}

RemovedOnSignal::RemovedOnSignal(const std::string& path, Kind kind) {
    if (kind == Kind::file) {
        slot_ = hold(path.c_str());
        return;
    }
    for (int i = 0; i < kDirSlots; ++i) {
        const char* expected = nullptr;
        if (g_scratch_dir[i].compare_exchange_strong(expected, path.c_str())) {
            slot_ = kSlots + i;
            return;
        }
    }
}

RemovedOnSignal::~RemovedOnSignal() {
    if (slot_ >= kSlots)
        g_scratch_dir[slot_ - kSlots].store(nullptr);
    else
        release(slot_);
}

void remove_partial_files_on_signals() {
    struct sigaction action {};
    action.sa_handler = remove_partial_and_die;
    sigemptyset(&action.sa_mask);
    for (const int s : {SIGINT, SIGTERM, SIGHUP}) {
        struct sigaction old {};
        // A signal ignored when the tool started (nohup, a background job) stays ignored.
        if (::sigaction(s, nullptr, &old) == 0 && old.sa_handler == SIG_IGN) continue;
        ::sigaction(s, &action, nullptr);
    }
}

}  // namespace halftruck::host
