#pragma once
// A file that appears at its destination complete or not at all. The bytes go to a temporary file
// "<path>.tmp-<pid>-<n>" in the same directory; commit() flushes, fsyncs and renames it over the
// destination. Large writes go out on up to `threads` threads (pwrite at their offsets), and the
// write-back of written pages is started as the file grows, so the final fsync overlaps the
// writing. If commit() is never reached (an exception, an early return) the destructor
// removes the temporary file and an existing destination is left untouched.
//
// Start here: write_file_atomically for a whole string; AtomicFile for streamed writes.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <string_view>

#include "tptd/io/errors.h"

namespace tptd::io {

class AtomicFile {
 public:
  // @param[in] path     the destination; not empty, not a directory (OutputError otherwise)
  // @param[in] threads  threads for large writes (0 or 1: the calling thread only)
  // @param[in] fsync    false: commit() renames without fsync (faster; after a power loss the
  //                     file may be incomplete; a failing program still leaves none)
  // @throws OutputError  if the temporary file cannot be created
  explicit AtomicFile(std::string path, unsigned threads = 1, bool fsync = true);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  // @param[in] data, size  size bytes at data; after commit() or a failure: OutputError
  void write(const void* data, std::size_t size);  // buffered; throws OutputError
  void write(std::string_view text) { write(text.data(), text.size()); }
  // blocks[0, n) in order, as n write()s would; written on the file's threads when large.
  void write_all(const std::string* blocks, std::size_t n);
  // Appends bytes [0, size) of the open file `fd` (copy_file_range, else read and write through
  // a bounded buffer). A failure is an OutputError as for write().
  void append_file(int fd, std::uint64_t size);
  void commit();  // throws OutputError (and removes the temp file)

  const std::string& path() const { return path_; }
  const std::string& temp_path() const { return temp_path_; }  // "" after a failure

 private:
  struct Part {
    const char* data;
    std::size_t size;
    std::uint64_t offset;
  };
  void flush();
  void write_through(const char* data, std::size_t size);
  // Parts part_of(0..n-1), written on up to threads_ threads (throws OutputError on a failure).
  // offset_ is not moved.
  void write_parts(std::size_t n, const std::function<Part(std::size_t)>& part_of);
  // The file grew by `bytes` at its end; starts write-back every kWritebackBytes.
  void advance(std::uint64_t bytes);
  [[noreturn]] void fail(const std::string& what);
  std::string path_, temp_path_;
  int fd_ = -1;
  unsigned threads_ = 1;
  bool fsync_ = true;
  std::uint64_t offset_ = 0;        // the file's size so far (every write is a pwrite)
  std::uint64_t written_back_ = 0;  // write-back started for [0, written_back_)
  bool committed_ = false;
  std::string buffer_;
};

// Convenience: the whole file at once (e.g. JSON stats).
// @param[in] path      the destination
// @param[in] contents  the file's bytes
// @param[in] fsync     as AtomicFile's
// @throws OutputError  as AtomicFile
void write_file_atomically(const std::string& path, std::string_view contents, bool fsync = true);

// How many fsync calls the io writers have made in this process (a diagnostic: tests use it to
// see that WriteOptions::fsync is obeyed).
std::uint64_t fsync_calls();

// Fails fast, before a long computation: throws the OutputError that writing `path` would throw
// at the start (missing or unwritable directory, destination is a directory), by creating and
// removing a temporary file next to it. Leaves nothing behind and does not touch `path`.
// @param[in] path  the destination to be written later
void check_output_writable(const std::string& path);

}  // namespace tptd::io
