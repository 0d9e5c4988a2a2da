#pragma once
/// @file An advisory lock on an output folder (run folder, sweep, dataset): an exclusive `flock`
/// on the file `.lock` in it, held while the FolderLock lives (the kernel releases it when the
/// process ends, even on SIGKILL). The holder writes its pid into the file so that a second
/// writer can name it.

#include <string>

namespace evoball::io {

/// The lock file's name inside a locked folder.
inline constexpr const char* kLockFile = ".lock";

/// An exclusive advisory lock on a folder; move-only, released on destruction.
class FolderLock {
 public:
  /// Locks path/.lock (creating it; path must exist). When another process (or another
  /// FolderLock of this one) holds it: InputError naming the folder, the key (e.g. "--out") and
  /// the holder's pid, and nothing is changed.
  static FolderLock Acquire(const std::string& path, const std::string& key);
  /// True when path/.lock is held by someone (this process included); does not create it.
  static bool IsHeld(const std::string& path);

  FolderLock(FolderLock&& other) noexcept;
  FolderLock& operator=(FolderLock&& other) noexcept;
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;
  ~FolderLock();

 private:
  explicit FolderLock(int fd) : fd_(fd) {}

  int fd_ = -1;
};

}  // namespace evoball::io
