#pragma once
// Internal: a temporary file without a name, for the sections of a streamed mesh file
// (write_mesh_stream.cpp). It is created in the destination's directory and unlinked at once, so
// that nothing is left behind whatever happens to the process (the space is freed when it is
// closed); appends are buffered; Out::spool copies it, through a bounded buffer, into the final
// file.
#include <cstddef>
#include <cstdint>
#include <string>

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
  // Calls sink(data, n) for every chunk of the content, in order (at most 1 MiB at a time).
  template <typename Sink>
  void read_all(Sink&& sink);
  // Frees the space (the content is lost).
  void close();

 private:
  void flush();
  void write_through(const char* data, std::size_t size);
  bool read_chunk(std::uint64_t at, std::string& chunk);
  [[noreturn]] void fail(const std::string& what) const;
  std::string destination_;
  int fd_ = -1;
  std::uint64_t size_ = 0;
  std::string buffer_;
};

template <typename Sink>
void SpoolFile::read_all(Sink&& sink) {
  flush();
  std::string chunk;
  for (std::uint64_t at = 0; read_chunk(at, chunk); at += chunk.size()) sink(chunk);
}

}  // namespace tptd::io::detail
