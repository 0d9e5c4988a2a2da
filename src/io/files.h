#pragma once
/// @file Whole-file reading and crash-safe writing. Every file evoball produces is written with
/// WriteFileAtomic (temporary file in the same directory, fsync, rename), so a reader or a crash
/// sees either the old content or the new one, never a torn file.

#include <cstdint>
#include <string>
#include <string_view>

#include "core/error.h"

namespace evoball::io {

/// The largest file ReadFile reads, bytes (4 GiB).
inline constexpr std::uintmax_t kMaxInputBytes = std::uintmax_t{4} << 30;

/// Reads a whole file into a string; InputError(path, 0, "", reason) when it cannot be read, is
/// not a regular file (a device such as /dev/zero, a pipe: they could be read forever) or is
/// larger than kMaxInputBytes.
std::string ReadFile(const std::string& path);

/// Runs read (which loads a file a config key names) and gives an InputError about the whole
/// file (no line, no key: it is missing, unreadable or too large) that key, e.g.
/// "data/x.txt: key 'tables.ir_wall': cannot read file: No such file or directory".
template <class F>
auto ReadForKey(const std::string& key, F read) {
  try {
    return read();
  } catch (const InputError& e) {
    if (e.line() == 0 && e.key().empty()) throw InputError(e.file(), 0, key, e.message());
    throw;
  }
}

/// How hard WriteFileAtomic works to survive a power cut (a killed process is always safe).
enum class Durability {
  kFsync,   ///< fsync the file before and the directory after the rename
  kRename,  ///< rename only: atomic against crashes of the process, not against power loss
};

/// Writes content to path atomically: writes "<dir>/.<name>.tmp-<pid>", (fsyncs it), renames it
/// over path (and fsyncs the directory). On any failure the temporary file is removed, the old
/// content of path is untouched, and InputError(path, 0, "", reason) is thrown.
void WriteFileAtomic(const std::string& path, std::string_view content,
                     Durability durability = Durability::kFsync);

/// Creates the directory and its parents when missing; InputError when it cannot be created or
/// a non-directory is in the way.
void EnsureDirectory(const std::string& path);

/// True when path names an existing regular file.
bool FileExists(const std::string& path);

/// What is at a prospective run-folder path (advisory: the answer may change right after).
enum class PathState {
  kAbsent,             ///< nothing there
  kEmptyDirectory,     ///< an empty directory, or one holding only the lock file (.lock)
  kNonEmptyDirectory,  ///< a directory with at least one entry
  kNotADirectory,      ///< a file or something else
};

/// Looks at path without changing anything.
PathState InspectPath(const std::string& path);

/// True for the name of WriteFileAtomic's temporary file (".NAME.tmp-PID").
bool IsTemporaryName(std::string_view name);
/// Removes the temporary files of WriteFileAtomic that a killed writer left in dir (not its
/// subfolders); call it only while holding dir's io::FolderLock, when no other writer is there.
void RemoveTemporaryFiles(const std::string& dir);

/// Removes a regular file if present (no error when absent); InputError when it exists but cannot
/// be removed.
void RemoveFileIfExists(const std::string& path);

}  // namespace evoball::io
