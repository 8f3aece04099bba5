// io/platform.hpp on Windows: the C runtime's descriptors over handles that the wide
// (UTF-16) API opened, so that any file name works and an open input can still be
// replaced, as on POSIX.
#include "io/platform.hpp"

#ifndef WIN32_LEAN_AND_MEAN
#define WIN32_LEAN_AND_MEAN
#endif
#include <windows.h>
#include <fcntl.h>
#include <io.h>
#include <shellapi.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <climits>
#include <cstring>

namespace shrt::platform {
namespace {

std::wstring widen(const std::string& utf8) {
    if (utf8.empty()) return {};
    const int n = ::MultiByteToWideChar(CP_UTF8, 0, utf8.data(), static_cast<int>(utf8.size()), nullptr, 0);
    std::wstring wide(static_cast<size_t>(n), L'\0');
    ::MultiByteToWideChar(CP_UTF8, 0, utf8.data(), static_cast<int>(utf8.size()), wide.data(), n);
    return wide;
}

std::string narrow(const wchar_t* wide) {
    const int n = ::WideCharToMultiByte(CP_UTF8, 0, wide, -1, nullptr, 0, nullptr, nullptr);
    if (n <= 1) return {};
    std::string utf8(static_cast<size_t>(n), '\0');
    ::WideCharToMultiByte(CP_UTF8, 0, wide, -1, utf8.data(), n, nullptr, nullptr);
    utf8.resize(static_cast<size_t>(n - 1));
    return utf8;
}

// The POSIX error a Windows error comes closest to, so that messages read as on Linux.
int errno_of(DWORD code) {
    switch (code) {
        case ERROR_FILE_NOT_FOUND:
        case ERROR_PATH_NOT_FOUND:
        case ERROR_INVALID_NAME:
        case ERROR_BAD_PATHNAME:
        case ERROR_INVALID_DRIVE:
            return ENOENT;
        case ERROR_ACCESS_DENIED:
        case ERROR_SHARING_VIOLATION:
        case ERROR_LOCK_VIOLATION:
            return EACCES;
        case ERROR_FILE_EXISTS:
        case ERROR_ALREADY_EXISTS:
            return EEXIST;
        case ERROR_DISK_FULL:
        case ERROR_HANDLE_DISK_FULL:
            return ENOSPC;
        case ERROR_NOT_ENOUGH_MEMORY:
        case ERROR_OUTOFMEMORY:
            return ENOMEM;
        case ERROR_TOO_MANY_OPEN_FILES:
            return EMFILE;
        case ERROR_DIRECTORY:
            return ENOTDIR;
        case ERROR_WRITE_PROTECT:
            return EROFS;
        case ERROR_BROKEN_PIPE:
        case ERROR_NO_DATA:
            return EPIPE;
        default:
            return EIO;
    }
}

std::string errno_text(const char* what, int code) { return std::string(what) + ": " + std::strerror(code); }
std::string last_error_text(const char* what) { return errno_text(what, errno_of(::GetLastError())); }

HANDLE handle_of(int fd) { return reinterpret_cast<HANDLE>(::_get_osfhandle(fd)); }

int64_t ticks(FILETIME t) { return static_cast<int64_t>((uint64_t{t.dwHighDateTime} << 32) | t.dwLowDateTime); }

// A descriptor for a handle opened by CreateFileW; -1 (the handle closed) when there is none.
int descriptor_for(HANDLE h, int flags, const char* what, std::string& error) {
    if (h == INVALID_HANDLE_VALUE) {
        error = last_error_text(what);
        return -1;
    }
    int fd = ::_open_osfhandle(reinterpret_cast<intptr_t>(h), flags | _O_BINARY);
    if (fd < 0) {
        ::CloseHandle(h);
        error = errno_text(what, EMFILE);
    }
    return fd;
}

}  // namespace

std::vector<std::string> utf8_arguments(int argc, char** argv) {
    int count = 0;
    wchar_t** wide = ::CommandLineToArgvW(::GetCommandLineW(), &count);
    if (!wide) return {argv, argv + argc};
    std::vector<std::string> args;
    for (int i = 0; i < count; ++i) args.push_back(narrow(wide[i]));
    ::LocalFree(wide);
    return args;
}

void use_binary_standard_streams() {
    for (int fd : {kStandardInput, kStandardOutput, kStandardError}) ::_setmode(fd, _O_BINARY);
}

namespace {

bool status_of_handle(HANDLE h, FileStatus& status, std::string& error) {
    BY_HANDLE_FILE_INFORMATION info{};
    status = {};
    if (::GetFileType(h) != FILE_TYPE_DISK) {  // a console, a pipe, NUL
        status.exists = true;
        return true;
    }
    if (!::GetFileInformationByHandle(h, &info)) {
        error = last_error_text("cannot stat");
        return false;
    }
    status.exists = true;
    status.directory = (info.dwFileAttributes & FILE_ATTRIBUTE_DIRECTORY) != 0;
    status.regular = !status.directory && (info.dwFileAttributes & FILE_ATTRIBUTE_DEVICE) == 0;
    status.size = (uint64_t{info.nFileSizeHigh} << 32) | info.nFileSizeLow;
    status.stamp.size = status.size;
    // One tick is 100 ns; Windows keeps no change time apart from the modification time.
    const int64_t written = ticks(info.ftLastWriteTime);
    status.stamp.modified_s = written / 10'000'000;
    status.stamp.modified_ns = written % 10'000'000 * 100;
    return true;
}

}  // namespace

FileStatus status_of(const std::string& path) {
    // Opened for no access, only to be asked what it is: a device (NUL, CON) is told
    // from a file by its handle, not by its name.
    HANDLE h = ::CreateFileW(widen(path).c_str(), 0, FILE_SHARE_READ | FILE_SHARE_WRITE | FILE_SHARE_DELETE, nullptr,
                             OPEN_EXISTING, FILE_FLAG_BACKUP_SEMANTICS, nullptr);
    if (h == INVALID_HANDLE_VALUE) return {};
    FileStatus status;
    std::string ignored;
    if (!status_of_handle(h, status, ignored)) status = {};
    ::CloseHandle(h);
    return status;
}

bool status_of(int fd, FileStatus& status, std::string& error) { return status_of_handle(handle_of(fd), status, error); }

int open_for_reading(const std::string& path, std::string& error) {
    // Shared for deleting too, so that a rename over the file (--in-place) is allowed
    // while it is open; backup semantics, so that a folder opens and is told as one.
    HANDLE h = ::CreateFileW(widen(path).c_str(), GENERIC_READ, FILE_SHARE_READ | FILE_SHARE_WRITE | FILE_SHARE_DELETE,
                             nullptr, OPEN_EXISTING, FILE_ATTRIBUTE_NORMAL | FILE_FLAG_BACKUP_SEMANTICS, nullptr);
    return descriptor_for(h, _O_RDONLY, "cannot open", error);
}

int open_for_writing(const std::string& path, std::string& error) {
    HANDLE h = ::CreateFileW(widen(path).c_str(), GENERIC_WRITE, FILE_SHARE_READ | FILE_SHARE_WRITE, nullptr,
                             OPEN_EXISTING, FILE_ATTRIBUTE_NORMAL, nullptr);
    return descriptor_for(h, _O_WRONLY, "cannot open", error);
}

void close_file(int fd) { ::_close(fd); }

bool close_written(int fd, std::string& error) {
    if (::_close(fd) == 0) return true;
    error = errno_text("close failed", errno);
    return false;
}

bool read_some(int fd, char* buffer, size_t capacity, size_t& got, std::string& error) {
    const int n = ::_read(fd, buffer, static_cast<unsigned>(std::min<size_t>(capacity, INT_MAX)));
    if (n < 0) {
        error = errno_text("read failed", errno);
        return false;
    }
    got = static_cast<size_t>(n);
    return true;
}

bool read_at(int fd, uint64_t offset, char* buffer, size_t capacity, size_t& got, std::string& error) {
    OVERLAPPED at{};
    at.Offset = static_cast<DWORD>(offset);
    at.OffsetHigh = static_cast<DWORD>(offset >> 32);
    DWORD n = 0;
    if (!::ReadFile(handle_of(fd), buffer, static_cast<DWORD>(std::min<size_t>(capacity, 1u << 30)), &n, &at)) {
        if (::GetLastError() == ERROR_HANDLE_EOF) {
            got = 0;
            return true;
        }
        error = last_error_text("read failed");
        return false;
    }
    got = n;
    return true;
}

bool write_all(int fd, const char* bytes, size_t length, std::string& error) {
    size_t done = 0;
    while (done < length) {
        const int n = ::_write(fd, bytes + done, static_cast<unsigned>(std::min<size_t>(length - done, 1u << 30)));
        if (n < 0) {
            error = errno_text("write failed", errno);
            return false;
        }
        done += static_cast<size_t>(n);
    }
    return true;
}

size_t copy_in_system(int, uint64_t, int, size_t) { return 0; }

int create_unique(std::string& path, std::string& error) {
    static std::atomic<uint64_t> counter{0};
    constexpr char kLetters[] = "abcdefghijklmnopqrstuvwxyz0123456789";
    for (int attempt = 0; attempt < 100; ++attempt) {
        uint64_t n = (uint64_t{::GetCurrentProcessId()} << 32) ^ ::GetTickCount64() ^ (counter++ * 0x9E3779B97F4A7C15ull);
        std::string name = path;
        for (int i = 0; i < 6; ++i, n /= 36) name += kLetters[n % 36];
        HANDLE h = ::CreateFileW(widen(name).c_str(), GENERIC_WRITE, FILE_SHARE_READ | FILE_SHARE_DELETE, nullptr,
                                 CREATE_NEW, FILE_ATTRIBUTE_NORMAL, nullptr);
        if (h == INVALID_HANDLE_VALUE && ::GetLastError() == ERROR_FILE_EXISTS) continue;
        int fd = descriptor_for(h, _O_WRONLY, "", error);
        if (fd < 0) {
            error = error.substr(2);  // the reason alone, as POSIX gives it
            return -1;
        }
        path = std::move(name);
        return fd;
    }
    error = std::strerror(EEXIST);
    return -1;
}

void set_new_file_permissions(int, const FileStatus&) {}

bool replace_file(const std::string& from, const std::string& to, std::string& error) {
    if (::MoveFileExW(widen(from).c_str(), widen(to).c_str(), MOVEFILE_REPLACE_EXISTING)) return true;
    error = last_error_text("cannot rename into place");
    return false;
}

void remove_file_now(const char* path) { ::DeleteFileW(widen(path).c_str()); }

void start_write_back(int, uint64_t, uint64_t) {}

bool sync_file(int fd, std::string& error) {
    if (::FlushFileBuffers(handle_of(fd))) return true;
    error = last_error_text("sync failed");
    return false;
}

bool sync_folder(const std::string&, std::string&) { return true; }

const char* map_file(int fd, uint64_t size, const std::string&, int) {
    if (size == 0 || size > SIZE_MAX) return nullptr;
    HANDLE mapping = ::CreateFileMappingW(handle_of(fd), nullptr, PAGE_READONLY, 0, 0, nullptr);
    if (!mapping) return nullptr;
    void* view = ::MapViewOfFile(mapping, FILE_MAP_READ, 0, 0, static_cast<SIZE_T>(size));
    ::CloseHandle(mapping);  // the view keeps the mapping
    return static_cast<const char*>(view);
}

void unmap_file(const char* data, uint64_t) { ::UnmapViewOfFile(data); }

void drop_mapped_pages(const char*, uint64_t, uint64_t, uint64_t) {}

namespace {

std::atomic<void (*)()> interruption_cleanup{nullptr};

// Runs on a thread of its own; returning FALSE hands the event on to the default
// handler, which ends the process.
BOOL WINAPI on_console_event(DWORD) {
    if (void (*cleanup)() = interruption_cleanup.load()) cleanup();
    return FALSE;
}

}  // namespace

void on_interruption(void (*cleanup)()) {
    if (!interruption_cleanup.exchange(cleanup)) ::SetConsoleCtrlHandler(on_console_event, TRUE);
}

// The console handler runs on a thread of its own and cannot be held off: what it reads
// is filled in an order that leaves nothing behind but a file made in the instant before
// its name is recorded.
InterruptionsHeld::InterruptionsHeld() {}
InterruptionsHeld::~InterruptionsHeld() {}

std::optional<uint64_t> address_space_limit() { return std::nullopt; }

void* take_untouched_memory(size_t bytes) {
    return ::VirtualAlloc(nullptr, bytes, MEM_RESERVE | MEM_COMMIT, PAGE_READWRITE);
}

void give_back_memory(void* start, size_t bytes) { ::VirtualFree(start, bytes, MEM_DECOMMIT); }

void keep_freed_heap_memory() {}

}  // namespace shrt::platform
