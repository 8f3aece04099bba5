// What differs between operating systems, behind one plain interface: POSIX
// (io/platform_posix.cpp) and Windows (io/platform_windows.cpp). Nothing else in shrt
// includes an operating-system header.
//
// Files are C-runtime descriptors on both (an `int`, as POSIX has them; on Windows the
// CRT's, opened in binary mode, so that no byte is translated). Paths are UTF-8 strings;
// Windows is given them as UTF-16. Errors come back as a reason in the words of
// strerror(), so that messages are the same on every system ("No such file or directory").
//
// SHRT_PORTABLE_IO (CMake option) makes the POSIX side use only what POSIX has, without
// the Linux calls that make large files cheaper (copy_file_range, sync_file_range,
// madvise, mallopt), so that the path macOS and the BSDs take is tested on Linux too.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace shrt::platform {

constexpr int kStandardInput = 0, kStandardOutput = 1, kStandardError = 2;

// --- Process start -----------------------------------------------------------------------

// The command line as UTF-8 (Windows gives programs the ANSI code page, which has no room
// for most names: the wide command line is converted instead).
std::vector<std::string> utf8_arguments(int argc, char** argv);
// Standard input, output and error carry bytes as they are (Windows would turn "\n" into
// "\r\n" and stop at a byte 1A, which breaks a GLB piped through -o -).
void use_binary_standard_streams();

// --- Files ------------------------------------------------------------------------------

// When a file was last written to, as the system tells it: size, modification time and,
// where there is one, the change time (set by every write, and which cannot be set back).
struct FileStamp {
    uint64_t size = 0;
    int64_t modified_s = 0, modified_ns = 0, changed_s = 0, changed_ns = 0;
    bool operator==(const FileStamp&) const = default;
};

struct FileStatus {
    bool exists = false, regular = false, directory = false;
    uint64_t size = 0;
    unsigned permissions = 0;  // POSIX mode bits (07777); 0 where there are none
    FileStamp stamp;
};

// The file a path names (after links); `exists` false when there is none or it cannot be
// reached.
FileStatus status_of(const std::string& path);
// The same of an open file; false, with `error` set ("cannot stat: ..."), on failure.
bool status_of(int fd, FileStatus& status, std::string& error);

// Opens for reading; -1 with `error` set ("cannot open: No such file or directory").
// On Windows, the file may be renamed over or deleted while open (as on POSIX), so that
// --in-place can replace an input shrt still has open.
int open_for_reading(const std::string& path, std::string& error);
// Opens an existing file (a device, a FIFO) for writing, without truncating it.
int open_for_writing(const std::string& path, std::string& error);
void close_file(int fd);
// Closes a file written to: false, with `error` set, when the system reports a failed write.
bool close_written(int fd, std::string& error);

// Up to `capacity` bytes at the current position (or at `offset`); `got` 0 at the end.
// False with `error` set ("read failed: ...") on failure. Interrupted calls are retried.
bool read_some(int fd, char* buffer, size_t capacity, size_t& got, std::string& error);
bool read_at(int fd, uint64_t offset, char* buffer, size_t capacity, size_t& got, std::string& error);
// All of the bytes, or false with `error` set ("write failed: ...").
bool write_all(int fd, const char* bytes, size_t length, std::string& error);

// Copies up to `length` bytes of `from` at `offset` to the end of `to` inside the system,
// without them passing through memory: how many were copied; 0 when the system cannot
// (no such call, a pipe, a file system that cannot, or the end of `from`), and the caller
// copies through memory.
size_t copy_in_system(int from, uint64_t offset, int to, size_t length);

// Creates a new file for writing at `path` + a unique ending, no one else's: `path` is
// given the name made. -1 with errno's reason in `error` when it cannot be made.
int create_unique(std::string& path, std::string& error);
// Sets the permission bits a new file gets: those of `like` when it is a regular file
// (the output replaces it), else the usual 0666 less the umask. Nothing on Windows.
void set_new_file_permissions(int fd, const FileStatus& like);
// Renames `from` to `to`, replacing any file there, as one step.
bool replace_file(const std::string& from, const std::string& to, std::string& error);
// Removes a file: for a signal handler too (async-signal-safe on POSIX).
void remove_file_now(const char* path);

// Hands the bytes just written to the disk without waiting (a hint; nothing where the
// system has no such call).
void start_write_back(int fd, uint64_t offset, uint64_t length);
// Waits until the file's bytes are on the disk; the folder's entry likewise (POSIX; the
// rename on Windows is made durable by the file system's journal, and there is nothing
// to sync on a folder).
bool sync_file(int fd, std::string& error);
bool sync_folder(const std::string& folder, std::string& error);

// --- Mapped files -------------------------------------------------------------------------

// The first `size` bytes of an open file, read-only, or null when it cannot be mapped.
// `path` names the file in the message of a mapped page the file lost (POSIX: another
// process truncated it, and a touch raises SIGBUS; shrt then runs the cleanup given to
// on_interruption (the temporary files go), prints "shrt: error: PATH: the file shrank
// while it was being read" and exits with `shrank_status`. Windows refuses to truncate a
// mapped file).
const char* map_file(int fd, uint64_t size, const std::string& path, int shrank_status);
void unmap_file(const char* data, uint64_t size);
// The whole pages in [offset, offset + length) of a mapping are dropped from the process's
// memory, to be read again from the page cache if touched (nothing where the system has
// no such call).
void drop_mapped_pages(const char* data, uint64_t size, uint64_t offset, uint64_t length);

// --- Interruption -----------------------------------------------------------------------

// Runs `cleanup` when the user interrupts or the system ends the process (POSIX: SIGINT,
// SIGTERM, SIGHUP, unless ignored; Windows: Ctrl-C, Ctrl-Break, the console closing), then
// lets the process end as it would have. `cleanup` must be async-signal-safe.
// Installed once; later calls do nothing.
void on_interruption(void (*cleanup)());
// While one lives, the calling thread is not interrupted (POSIX: the signals are blocked):
// for filling and emptying what `cleanup` reads.
class InterruptionsHeld {
public:
    InterruptionsHeld();
    ~InterruptionsHeld();
    InterruptionsHeld(const InterruptionsHeld&) = delete;
    InterruptionsHeld& operator=(const InterruptionsHeld&) = delete;
};

// --- Memory -----------------------------------------------------------------------------

// The limit on the process's address space (ulimit -v), when one is set.
std::optional<uint64_t> address_space_limit();
// Memory that counts as the process's but is not touched (POSIX: mapped without reserving
// swap; Windows: committed), and gives it back, in whole pages of what one call gave.
void* take_untouched_memory(size_t bytes);
void give_back_memory(void* start, size_t bytes);
// For a short process that allocates and frees large arrays one after another: keeps
// freed memory in the heap instead of returning it to the system (glibc's mallopt;
// nothing elsewhere).
void keep_freed_heap_memory();

}  // namespace shrt::platform
