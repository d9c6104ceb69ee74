#pragma once
// Internal: the one fsync of the writers (AtomicFile, RegionFile), counted for fsync_calls().

namespace tptd::io::detail {

// fsync(fd); false (errno set) on a failure other than "not supported by this file" (EINVAL,
// EROFS).
bool fsync_file(int fd);

}  // namespace tptd::io::detail
