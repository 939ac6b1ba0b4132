// Writes a file atomically: the content goes to a temporary file beside the target, is flushed to disk,
// then renamed over the target. An interrupted or failed write leaves the previous file or none.
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>

namespace agewalk {

// A file could not be written: the message names it and says why (no such folder, no space, ...).
class WriteError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
  ~WriteError() override;  // out of line: one type identity across libraries and sanitizer builds
};

// Throws WriteError naming the file and the reason on failure.
void write_file_atomic(const std::string& path, std::string_view content);

// The temporary file of the write under way, or nullptr. Async-signal-safe, so that a SIGINT/SIGTERM
// handler can unlink it before the program exits.
const char* atomic_write_in_progress();

// For writers that fill a temporary file themselves (video): marks it as the write in progress for its
// lifetime, so that the same handler removes it.
class TemporaryFileMark {
 public:
  explicit TemporaryFileMark(const std::string& tmp);
  ~TemporaryFileMark();
  TemporaryFileMark(const TemporaryFileMark&) = delete;
  TemporaryFileMark& operator=(const TemporaryFileMark&) = delete;
};

}  // namespace agewalk
