#include "engine/atomic_file.h"

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <fcntl.h>
#include <unistd.h>

namespace agewalk {

namespace {
char g_tmp[4096];
volatile std::sig_atomic_t g_active = 0;

}  // namespace

const char* atomic_write_in_progress() { return g_active ? g_tmp : nullptr; }

TemporaryFileMark::TemporaryFileMark(const std::string& tmp) {
  const std::size_t n = std::min(tmp.size(), sizeof g_tmp - 1);
  std::memcpy(g_tmp, tmp.data(), n);
  g_tmp[n] = '\0';
  g_active = 1;
}
TemporaryFileMark::~TemporaryFileMark() { g_active = 0; }

WriteError::~WriteError() = default;

void write_file_atomic(const std::string& path, std::string_view content) {
  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  const TemporaryFileMark marker(tmp);
  auto fail = [&](const char* what) {
    const int e = errno;
    ::unlink(tmp.c_str());
    throw WriteError(path + ": cannot " + what + ": " + std::strerror(e));
  };
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) {
    const int e = errno;
    throw WriteError(path + ": cannot create the file: " + std::strerror(e));
  }
  const char* p = content.data();
  std::size_t left = content.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      ::close(fd);
      fail("write");
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0) {
    ::close(fd);
    fail("flush to disk");
  }
  if (::close(fd) != 0) fail("close");
  if (::rename(tmp.c_str(), path.c_str()) != 0) fail("rename the temporary file into place");
}

}  // namespace agewalk
