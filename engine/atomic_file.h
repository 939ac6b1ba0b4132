// Writes a file atomically: the content goes to a temporary file beside the target, is flushed to disk,
// then renamed over the target. An interrupted or failed write leaves the previous file or none.
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace agewalk {

// A file could not be written: the message names it and says why (no such folder, no space, ...).
class WriteError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
  ~WriteError() override;  // out of line: one type identity across libraries and sanitizer builds
};

// Where a write to `path` goes: through a symbolic link to the file it names (the link stays a link), and
// refused (WriteError, nothing written) where the file is a device, a pipe, a socket or a folder, which a
// temporary file renamed over it would replace.
std::string write_target(const std::string& path);

// Throws WriteError naming the file and the reason on failure.
void write_file_atomic(const std::string& path, std::string_view content);
// A set of files (path, content; at most 8) written together: a name given twice or a folder in a file's
// place is refused before anything is written; every file goes to its temporary file first, and only when
// all are written are they renamed into place, so that a failed write (no space) leaves every target as it
// was. Throws WriteError naming the file that failed.
void write_files_atomic(const std::vector<std::pair<std::string, std::string>>& files);

// A temporary file being written or waiting to be renamed (the first, when a set is), or nullptr.
// Async-signal-safe.
const char* atomic_write_in_progress();
// Removes every temporary file being written or waiting to be renamed (async-signal-safe), for an interrupt
// handler.
void remove_temporary_files();

// For writers that fill a temporary file themselves (video): marks it as the write in progress for its
// lifetime, so that the same handler removes it.
class TemporaryFileMark {
 public:
  explicit TemporaryFileMark(const std::string& tmp);
  ~TemporaryFileMark();
  TemporaryFileMark(const TemporaryFileMark&) = delete;
  TemporaryFileMark& operator=(const TemporaryFileMark&) = delete;

 private:
  int slot_ = -1;
};

}  // namespace agewalk
