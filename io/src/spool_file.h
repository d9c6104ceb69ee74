#pragma once
// Internal: a temporary file without a name, for the sections of a streamed mesh file
// (write_mesh_stream.cpp). It is created in the destination's directory and unlinked at once, so
// that nothing is left behind whatever happens to the process (the space is freed when it is
// closed); appends are buffered; Out::spool copies it into the final file (copy_file_range, or
// through a bounded buffer).
#include <cstddef>
#include <cstdint>
#include <string>

namespace tptd::io {
class AtomicFile;
}

namespace tptd::io::detail {

class SpoolFile {
 public:
  // @param[in] destination  the file this spool is a section of: its directory holds the spool,
  //                         and it names the file in OutputError messages
  explicit SpoolFile(const std::string& destination);  // throws OutputError
  ~SpoolFile();
  SpoolFile(const SpoolFile&) = delete;
  SpoolFile& operator=(const SpoolFile&) = delete;

  void append(const std::string& bytes);  // throws OutputError
  std::uint64_t size() const { return size_; }
  // Appends the whole content to `file` (AtomicFile::append_file).
  void copy_into(AtomicFile& file);
  // Writes the whole content at `offset` of the open file `fd` (copy_file_range, else read and
  // write through a bounded buffer).
  void copy_to(int fd, std::uint64_t offset);
  // Frees the space (the content is lost).
  void close();

 private:
  void flush();
  void write_through(const char* data, std::size_t size);
  [[noreturn]] void fail(const std::string& what) const;
  std::string destination_;
  int fd_ = -1;
  std::uint64_t size_ = 0;
  std::string buffer_;
};

}  // namespace tptd::io::detail
