// Writes a file atomically: the content goes to a temporary file beside the target, is flushed to disk,
// then renamed over the target. An interrupted or failed write leaves the previous file or none.
#pragma once

#include <string>
#include <string_view>

namespace agewalk {

// Throws std::runtime_error naming the file and the reason on failure.
void write_file_atomic(const std::string& path, std::string_view content);

}  // namespace agewalk
