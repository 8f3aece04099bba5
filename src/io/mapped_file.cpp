#include "io/mapped_file.hpp"

#include "io/atomic_file.hpp"
#include "io/platform.hpp"

namespace shrt {

std::unique_ptr<MappedFile> MappedFile::map(int fd, uint64_t size, const std::string& path) {
    // A page the file lost ends the process after the temporary files are gone.
    platform::on_interruption(remove_temporary_files_now);
    const char* data = platform::map_file(fd, size, path, kMappedFileShrankStatus);
    if (!data) return nullptr;
    return std::unique_ptr<MappedFile>(new MappedFile(data, size));
}

void MappedFile::release(uint64_t offset, uint64_t length) const {
    platform::drop_mapped_pages(data_, size_, offset, length);
}

MappedFile::~MappedFile() { platform::unmap_file(data_, size_); }

}  // namespace shrt
