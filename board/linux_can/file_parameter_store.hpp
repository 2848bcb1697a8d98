#pragma once
// The Linux payload board's hal::ParameterStore: the parameter blob is one file (for example
// /var/lib/cpt/params.blob, written there by `cpt-sim params-blob --out`). A store writes the
// new blob to a sibling temporary file (PATH.tmp), flushes it to the disk, renames it over
// PATH and flushes the directory: rename is atomic, so a power cut at any moment leaves the
// old blob or the new one, never a mix. A temporary file that a cut left behind is never read
// and the next store removes it. PATH itself should be a regular file: a symbolic link there
// is replaced by the new file, not followed.
//
// No heap: the paths live in fixed arrays. Every OS error is returned as kIoError, counted,
// and its errno kept for the log (last_errno()).
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>

#include "hal/parameter_store.hpp"
#include "hal/status.hpp"

namespace cpt::board {

class FileParameterStore final : public hal::ParameterStore {
 public:
  static constexpr std::size_t kMaxPathLength = 255;

  // `path` is copied. An empty path, one longer than kMaxPathLength, one holding a NUL or
  // ending in '/' is not usable: configured() is false and every call returns
  // kInvalidArgument.
  explicit FileParameterStore(std::string_view path);

  bool configured() const { return configured_; }

  // kNoData when the file does not exist; kCapacity when it is larger than `out` (nothing
  // is copied then); kIoError when it cannot be read or is not a regular file; kCorrupt
  // when the bytes read are not the size the file had when it was opened, or its size or
  // modification time changed while it was read (another program writing it in place: `out`
  // then holds part of it and must not be used).
  hal::Status load(std::span<std::byte> out, std::size_t& length) override;
  // All or nothing, as described above. A kIoError before the rename leaves the old blob in
  // place; one from flushing the directory after it means the new blob is in place (it
  // loads) but may not survive a power cut: store it again.
  hal::Status store(std::span<const std::byte> blob) override;

  std::uint32_t io_errors() const { return io_errors_; }
  // Failed stores whose temporary file could not be removed either (the next store tries
  // again); not in io_errors(), which counts each failed call once.
  std::uint32_t temporaries_left() const { return temporaries_left_; }
  // The errno of the last kIoError (0 if none yet), for the board's log.
  int last_errno() const { return last_errno_; }

 private:
  hal::Status fail(int error);
  hal::Status write_temporary(std::span<const std::byte> blob);
  hal::Status sync_directory();

  std::array<char, kMaxPathLength + 1> path_{};
  std::array<char, kMaxPathLength + 5> temporary_path_{};  // path_ + ".tmp"
  std::array<char, kMaxPathLength + 1> directory_{};       // where path_'s name is
  bool configured_ = false;
  std::uint32_t io_errors_ = 0;
  std::uint32_t temporaries_left_ = 0;
  int last_errno_ = 0;
};

}  // namespace cpt::board
