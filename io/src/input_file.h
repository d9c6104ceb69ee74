#pragma once
// An input file read in place (not installed): positional reads of an open file, a byte source
// over a region of it, and header lines read a chunk at a time, so that a reader touches only
// the bytes it needs (a header, one slab of samples) and never the whole file at once.
#include <cstddef>
#include <memory>
#include <string>
#include <string_view>

#include "io_internal.h"

namespace tptd::io::detail {

// An open regular file. Errors name `label` (default: the path), as read_file's do.
class InputFile {
 public:
  // InputError "cannot open: ..." (missing, a directory, a NUL in the name) or "cannot read (not
  // a regular file?)".
  explicit InputFile(const std::string& path, const std::string& label = {});
  ~InputFile();
  InputFile(const InputFile&) = delete;
  InputFile& operator=(const InputFile&) = delete;

  std::size_t size() const { return size_; }  // at opening
  const std::string& label() const { return label_; }
  // Up to n bytes at `offset`; fewer only at the end of the file. InputError on a read error.
  std::size_t read_at(std::size_t offset, char* out, std::size_t n) const;
  // The bytes [offset, offset + n) (fewer at the end of the file), e.g. ascii samples.
  std::string read_string(std::size_t offset, std::size_t n) const;

 private:
  int fd_ = -1;
  std::size_t size_ = 0;
  std::string label_;
};

// The bytes [offset, offset + size) of a file, read in order.
class FileSource : public ByteSource {
 public:
  FileSource(std::shared_ptr<const InputFile> file, std::size_t offset, std::size_t size)
      : file_(std::move(file)), offset_(offset), size_(size) {}
  std::size_t read(char* out, std::size_t n) override;
  std::size_t max_remaining() const override { return size_ - pos_; }
  bool exact() const override { return true; }

 private:
  std::shared_ptr<const InputFile> file_;
  std::size_t offset_, size_, pos_ = 0;
};

// The lines of a file from `offset` on, a chunk at a time (for headers of text fields).
class LineReader {
 public:
  LineReader(const InputFile& file, std::size_t offset) : file_(file), next_(offset) {}
  // The next line without its '\n' (a '\r' before it is kept), valid until the next call; false
  // at the end of the file.
  bool next(std::string_view& line);
  // Whether the line last returned by next() ended with '\n' (else it ended the file).
  bool terminated() const { return terminated_; }
  // Skips past the next '\n' without keeping the line; false if the file ends first.
  bool skip_line();
  // The file offset just past the last line returned or skipped.
  std::size_t offset() const { return next_ - (buffer_.size() - begin_); }

 private:
  bool fill();  // appends the next chunk to buffer_; false at the end of the file

  const InputFile& file_;
  std::string buffer_;     // file bytes [next_ - buffer_.size(), next_)
  std::size_t begin_ = 0;  // the first byte of buffer_ not yet returned
  std::size_t next_;       // the file offset of the next chunk
  bool terminated_ = false;
};

}  // namespace tptd::io::detail
