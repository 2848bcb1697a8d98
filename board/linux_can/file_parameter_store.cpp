#include "board/linux_can/file_parameter_store.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>  // rename
#include <limits>

namespace cpt::board {
namespace {

// A read or write that a signal interrupts is retried, at most this many times per call:
// every other pass of the loops below moves at least one byte, so they are bounded.
constexpr int kMaxInterruptions = 16;

// Writes all of `bytes` to `fd`; 0 or the errno that stopped it.
int write_all(int fd, std::span<const std::byte> bytes) {
  std::size_t done = 0;
  int interruptions = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n > 0) {
      done += static_cast<std::size_t>(n);
    } else if (n < 0 && errno == EINTR && interruptions < kMaxInterruptions) {
      ++interruptions;
    } else {
      return n < 0 ? errno : EIO;  // a write of nothing would loop forever
    }
  }
  return 0;
}

// Reads from `fd` into `out` until it is full or the file ends; 0 or the errno.
int read_all(int fd, std::span<std::byte> out, std::size_t& length) {
  std::size_t done = 0;
  int interruptions = 0;
  while (done < out.size()) {
    const ssize_t n = ::read(fd, out.data() + done, out.size() - done);
    if (n > 0) {
      done += static_cast<std::size_t>(n);
    } else if (n == 0) {
      break;
    } else if (errno == EINTR && interruptions < kMaxInterruptions) {
      ++interruptions;
    } else {
      return errno;
    }
  }
  length = done;
  return 0;
}

// Whether the file `before` describes was changed while it was read: its size or its
// modification time differ now. A writer in the same clock tick as the last write is not
// seen (the kernel stamps files with a coarse clock); the blob's CRC still refuses a mix.
bool changed_since(const struct stat& before, const struct stat& now) {
  return now.st_size != before.st_size || now.st_mtim.tv_sec != before.st_mtim.tv_sec ||
         now.st_mtim.tv_nsec != before.st_mtim.tv_nsec;
}

template <std::size_t N>
bool copy_into(std::array<char, N>& to, std::string_view from) {
  if (from.size() >= N) return false;
  for (std::size_t i = 0; i < from.size(); ++i) to[i] = from[i];
  to[from.size()] = '\0';
  return true;
}

}  // namespace

FileParameterStore::FileParameterStore(std::string_view path) {
  if (path.empty() || path.size() > kMaxPathLength || path.back() == '/' ||
      path.find('\0') != std::string_view::npos) {
    return;
  }
  // Not substr: its out-of-range throw would stay in an unoptimised build of this library.
  const std::size_t slash = path.rfind('/');
  const std::string_view directory = slash == std::string_view::npos ? std::string_view(".")
                                     : slash == 0 ? std::string_view("/")
                                                  : std::string_view(path.data(), slash);
  char* const end_of_path = temporary_path_.data() + path.size();
  configured_ = copy_into(path_, path) && copy_into(temporary_path_, path) &&
                copy_into(directory_, directory);
  if (configured_) {
    const std::string_view suffix = ".tmp";
    for (std::size_t i = 0; i < suffix.size(); ++i) end_of_path[i] = suffix[i];
    end_of_path[suffix.size()] = '\0';
  }
}

hal::Status FileParameterStore::fail(int error) {
  if (io_errors_ < std::numeric_limits<std::uint32_t>::max()) ++io_errors_;  // saturates
  last_errno_ = error;
  return hal::Status::kIoError;
}

hal::Status FileParameterStore::load(std::span<std::byte> out, std::size_t& length) {
  if (!configured_) return hal::Status::kInvalidArgument;
  // O_NONBLOCK: a FIFO or a device put where the blob should be must not block the open; it
  // has no effect on reading a regular file.
  const int fd = ::open(path_.data(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
  if (fd < 0) return errno == ENOENT ? hal::Status::kNoData : fail(errno);

  hal::Status result = hal::Status::kOk;
  struct stat info {};
  struct stat after {};
  std::size_t read_length = 0;
  if (::fstat(fd, &info) != 0) {
    result = fail(errno);
  } else if (!S_ISREG(info.st_mode)) {
    result = fail(S_ISDIR(info.st_mode) ? EISDIR : EINVAL);
  } else if (static_cast<unsigned long long>(info.st_size) > out.size()) {
    result = hal::Status::kCapacity;  // checked before anything is read: nothing is copied
  } else if (const int error = read_all(fd, out, read_length); error != 0) {
    result = fail(error);
  } else if (::fstat(fd, &after) != 0) {
    result = fail(errno);
  } else if (read_length != static_cast<std::size_t>(info.st_size) || changed_since(info, after)) {
    // Written in place by another program while it was read (it grew, shrank or changed),
    // or a file whose size says nothing of its content: not one blob.
    result = hal::Status::kCorrupt;
  }
  if (::close(fd) != 0 && hal::ok(result)) result = fail(errno);
  if (hal::ok(result)) length = read_length;
  return result;
}

hal::Status FileParameterStore::store(std::span<const std::byte> blob) {
  if (!configured_) return hal::Status::kInvalidArgument;
  hal::Status result = write_temporary(blob);
  if (hal::ok(result) && ::rename(temporary_path_.data(), path_.data()) != 0) {
    result = fail(errno);
  }
  if (!hal::ok(result)) {
    // The old blob is untouched; do not leave a half-written file next to it.
    if (::unlink(temporary_path_.data()) != 0 && errno != ENOENT &&
        temporaries_left_ < std::numeric_limits<std::uint32_t>::max()) {
      ++temporaries_left_;  // saturates, like every counter of the core
    }
    return result;
  }
  return sync_directory();
}

hal::Status FileParameterStore::write_temporary(std::span<const std::byte> blob) {
  // A file (or a symbolic link) left at the temporary name is removed first, and the new one
  // created exclusively without following links: the blob is only ever written into a fresh
  // regular file of this directory.
  if (::unlink(temporary_path_.data()) != 0 && errno != ENOENT) return fail(errno);
  const int fd = ::open(temporary_path_.data(),
                        O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0644);
  if (fd < 0) return fail(errno);
  hal::Status result = hal::Status::kOk;
  if (const int error = write_all(fd, blob); error != 0) {
    result = fail(error);
  } else if (::fsync(fd) != 0) {
    result = fail(errno);  // the blob may not be on the disk: do not rename it into place
  }
  if (::close(fd) != 0 && hal::ok(result)) result = fail(errno);
  return result;
}

// The rename is only durable once the directory that holds the name is on the disk too.
hal::Status FileParameterStore::sync_directory() {
  const int fd = ::open(directory_.data(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return fail(errno);
  hal::Status result = hal::Status::kOk;
  if (::fsync(fd) != 0) result = fail(errno);
  if (::close(fd) != 0 && hal::ok(result)) result = fail(errno);
  return result;
}

}  // namespace cpt::board
