#include "input_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <new>

namespace tptd::io::detail {

InputFile::InputFile(const std::string& path, const std::string& label)
    : label_(label.empty() ? path : label) {
  if (path.find('\0') != std::string::npos)
    fail(label_, "cannot open: file name contains a NUL byte");
  struct stat st;
  if (::stat(path.c_str(), &st) != 0)
    fail(label_, std::string("cannot open: ") + std::strerror(errno));
  if (S_ISDIR(st.st_mode)) fail(label_, "cannot open: is a directory");
  do {
    fd_ = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  } while (fd_ < 0 && errno == EINTR);
  if (fd_ < 0) fail(label_, std::string("cannot open: ") + std::strerror(errno));
  if (::fstat(fd_, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd_);
    fail(label_, "cannot read (not a regular file?)");
  }
  size_ = static_cast<std::size_t>(st.st_size);
}

InputFile::~InputFile() {
  ::close(fd_);
}

std::size_t InputFile::read_at(std::size_t offset, char* out, std::size_t n) const {
  std::size_t done = 0;
  while (done < n) {
    const std::size_t want = std::min(n - done, std::size_t{1} << 30);
    const ssize_t got = ::pread(fd_, out + done, want, static_cast<off_t>(offset + done));
    if (got < 0) {
      if (errno == EINTR) continue;
      fail(label_, std::string("read error: ") + std::strerror(errno));
    }
    if (got == 0) break;
    done += static_cast<std::size_t>(got);
  }
  return done;
}

std::string InputFile::read_string(std::size_t offset, std::size_t n) const {
  std::string out;
  try {
    out.resize(n);
  } catch (const std::bad_alloc&) {
    fail(label_, "out of memory reading " + std::to_string(n) + " bytes");
  }
  out.resize(read_at(offset, out.data(), n));
  return out;
}

std::size_t FileSource::read(char* out, std::size_t n) {
  const std::size_t got = file_->read_at(offset_ + pos_, out, std::min(n, size_ - pos_));
  pos_ += got;
  return got;
}

bool LineReader::fill() {
  constexpr std::size_t kChunk = 1 << 16;
  buffer_.erase(0, begin_);
  begin_ = 0;
  const std::size_t old = buffer_.size();
  buffer_.resize(old + kChunk);
  const std::size_t got = file_.read_at(next_, buffer_.data() + old, kChunk);
  buffer_.resize(old + got);
  next_ += got;
  return got > 0;
}

bool LineReader::next(std::string_view& line) {
  std::size_t searched = begin_;
  while (true) {
    const std::size_t nl = buffer_.find('\n', searched);
    if (nl != std::string::npos) {
      line = std::string_view(buffer_).substr(begin_, nl - begin_);
      begin_ = nl + 1;
      terminated_ = true;
      return true;
    }
    searched = buffer_.size() - begin_;  // offsets shift by begin_ when fill() compacts
    if (!fill()) break;
  }
  if (begin_ == buffer_.size()) return false;
  line = std::string_view(buffer_).substr(begin_);
  begin_ = buffer_.size();
  terminated_ = false;
  return true;
}

bool LineReader::skip_line() {
  while (true) {
    const std::size_t nl = buffer_.find('\n', begin_);
    if (nl != std::string::npos) {
      begin_ = nl + 1;
      return true;
    }
    begin_ = buffer_.size();  // nothing of this chunk is kept
    if (!fill()) return false;
  }
}

}  // namespace tptd::io::detail
