#include "engine/atomic_file.h"

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <atomic>
#include <fcntl.h>
#include <filesystem>
#include <memory>
#include <sys/stat.h>
#include <unistd.h>

namespace agewalk {

namespace {
// The temporary files being written or waiting to be renamed into place (a set of files is renamed only
// once all of them are written), for the interrupt handler.
constexpr int kSlots = 8;
char g_tmp[kSlots][4096];
volatile std::sig_atomic_t g_active[kSlots] = {};

}  // namespace

const char* atomic_write_in_progress() {
  for (int i = 0; i < kSlots; ++i)
    if (g_active[i]) return g_tmp[i];
  return nullptr;
}

void remove_temporary_files() {
  for (int i = 0; i < kSlots; ++i)
    if (g_active[i]) ::unlink(g_tmp[i]);
}

// A name too long for a slot, or a ninth mark at once, is not marked (rather than a shortened name unlinked):
// that file is then left behind by an interrupt, never one under its final name.
TemporaryFileMark::TemporaryFileMark(const std::string& tmp) {
  if (tmp.size() >= sizeof g_tmp[0]) return;
  for (int i = 0; i < kSlots; ++i)
    if (!g_active[i]) {
      std::memcpy(g_tmp[i], tmp.data(), tmp.size());
      g_tmp[i][tmp.size()] = '\0';
      std::atomic_signal_fence(std::memory_order_seq_cst);  // the name is in place before the flag is seen
      g_active[i] = 1;
      slot_ = i;
      return;
    }
}
TemporaryFileMark::~TemporaryFileMark() {
  if (slot_ >= 0) g_active[slot_] = 0;
}

WriteError::~WriteError() = default;

namespace {

// Writes content to tmp and flushes it to disk; throws WriteError naming `path` (the file it stands for),
// the temporary file removed.
void write_temporary(const std::string& tmp, const std::string& path, std::string_view content) {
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
}

std::string temporary_name(const std::string& path) { return path + ".tmp." + std::to_string(::getpid()); }

}  // namespace

std::string write_target(const std::string& path) {
  namespace fs = std::filesystem;
  // What the name finally stands for, followed by the kernel (a device's name under /proc included).
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0 && errno == ELOOP)
    throw WriteError(path + ": cannot write the file: its symbolic links go round in a loop (nothing was written)");
  if (::stat(path.c_str(), &st) == 0) {
    if (S_ISDIR(st.st_mode))
      throw WriteError(path + ": cannot write the file: a folder of that name is in the way (nothing was written)");
    if (!S_ISREG(st.st_mode))
      throw WriteError(path + ": cannot write the file: it is not a regular file but a device, pipe or socket "
                       "(nothing was written)");
  }
  // A chain of links (at most 40, as the kernel follows) to the file they name, which may not exist yet.
  fs::path p(path);
  std::error_code ec;
  for (int hops = 0;; ++hops) {
    if (!fs::is_symlink(fs::symlink_status(p, ec)) || ec) break;
    if (hops == 40)
      throw WriteError(path + ": cannot write the file: its symbolic links go round in a loop (nothing was written)");
    const fs::path to = fs::read_symlink(p, ec);
    if (ec) break;
    p = to.is_absolute() ? to : p.parent_path() / to;
  }
  return p.string();
}

void write_file_atomic(const std::string& given, std::string_view content) {
  const std::string& path = given;  // named in messages as the user gave it
  const std::string target = write_target(given);
  const std::string tmp = temporary_name(target);
  const TemporaryFileMark marker(tmp);
  write_temporary(tmp, path, content);
  if (::rename(tmp.c_str(), target.c_str()) != 0) {
    const int e = errno;
    ::unlink(tmp.c_str());
    throw WriteError(path + ": cannot rename the temporary file into place: " + std::strerror(e));
  }
}

void write_files_atomic(const std::vector<std::pair<std::string, std::string>>& files) {
  if (files.size() > static_cast<std::size_t>(kSlots)) throw WriteError("at most 8 files are written as one set");
  // Said before anything is written: a name given twice, and a folder where a file is to go (which only the
  // rename, after the others' renames, would find).
  std::vector<std::string> targets;  // through links (write_target), which also refuses folders and devices
  for (std::size_t k = 0; k < files.size(); ++k) {
    targets.push_back(write_target(files[k].first));
    for (std::size_t j = 0; j < k; ++j)
      if (std::filesystem::path(targets[k]).lexically_normal() == std::filesystem::path(targets[j]).lexically_normal())
        throw WriteError(files[k].first + ": named twice in one set of files");
  }
  std::vector<std::string> tmps;  // written and not yet renamed into place
  std::vector<std::unique_ptr<TemporaryFileMark>> marks;
  std::size_t renamed = 0;
  try {
    for (std::size_t k = 0; k < files.size(); ++k) {
      tmps.push_back(temporary_name(targets[k]));
      marks.push_back(std::make_unique<TemporaryFileMark>(tmps.back()));
      write_temporary(tmps.back(), files[k].first, files[k].second);
    }
    for (; renamed < files.size(); ++renamed)
      if (::rename(tmps[renamed].c_str(), targets[renamed].c_str()) != 0) {
        const int e = errno;
        throw WriteError(files[renamed].first + ": cannot rename the temporary file into place: " + std::strerror(e) +
                         (renamed > 0 ? " (the set's files before it were written)" : ""));
      }
  } catch (...) {
    for (std::size_t k = renamed; k < tmps.size(); ++k) ::unlink(tmps[k].c_str());  // (a removed one: no harm)
    throw;
  }
}

}  // namespace agewalk
