// SPDX-License-Identifier: MIT
/// @file Temporary file, fsync, rename, fsync of the folder (the POSIX recipe for durable replace).
#include "exporters/atomic_file.hpp"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <string_view>

#include <fmt/format.h>

#include "packer/errors.hpp"

namespace packforge::exporters {
namespace {

/// Between the final name and the writer's process id in a temporary name.
constexpr std::string_view partial_marker = ".partial-";

/// Whether process @p pid exists. kill(pid, 0) sends nothing; EPERM means it exists under
/// another user.
bool process_exists(long pid) { return ::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM; }

void sync_path(const std::filesystem::path& p, bool directory) {
  const int fd = ::open(p.c_str(), directory ? O_RDONLY | O_DIRECTORY : O_RDONLY);
  if (fd < 0) throw IoError(fmt::format("cannot open {} to sync it: {}", p.string(), std::strerror(errno)));
  const int rc = ::fsync(fd);
  const int err = errno;
  ::close(fd);
  if (rc != 0) throw IoError(fmt::format("cannot sync {}: {}", p.string(), std::strerror(err)));
}

}  // namespace

void write_atomically(const std::filesystem::path& path,
                      const std::function<void(const std::filesystem::path&)>& write) {
  const std::filesystem::path folder = path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");
  std::error_code ec;
  std::filesystem::create_directories(folder, ec);
  if (ec) throw IoError(fmt::format("cannot create folder {}: {}", folder.string(), ec.message()));
  // A hidden name in the same folder, so that rename(2) is atomic (same file system). The
  // process id lets a later run tell a dead writer's leftovers from a live writer's file.
  const std::filesystem::path temporary =
      folder / fmt::format(".{}{}{}", path.filename().string(), partial_marker, ::getpid());
  try {
    write(temporary);
    sync_path(temporary, false);
    std::error_code rename_error;
    std::filesystem::rename(temporary, path, rename_error);
    if (rename_error) {
      throw IoError(fmt::format("cannot move {} into place: {}", path.string(), rename_error.message()));
    }
  } catch (...) {
    std::filesystem::remove(temporary, ec);
    throw;
  }
  sync_path(folder, true);
}

void write_text_atomically(const std::filesystem::path& path, const std::string& content) {
  write_atomically(path, [&](const std::filesystem::path& tmp) {
    std::ofstream out(tmp, std::ios::binary);
    out << content;
    out.flush();
    if (!out) throw IoError(fmt::format("cannot write {}", path.string()));
  });
}

long partial_file_owner(const std::string& file_name) {
  if (!file_name.starts_with('.')) return 0;
  const auto at = file_name.rfind(partial_marker);
  if (at == std::string::npos || at == 0) return 0;
  const std::string digits = file_name.substr(at + partial_marker.size());
  if (digits.empty() || digits.size() > 9) return 0;
  for (const char c : digits) {
    if (!std::isdigit(static_cast<unsigned char>(c))) return 0;
  }
  return std::stol(digits);
}

std::vector<std::filesystem::path> remove_abandoned_partial_files(const std::filesystem::path& folder) {
  std::vector<std::filesystem::path> removed;
  std::error_code ec;
  if (!std::filesystem::is_directory(folder, ec)) return removed;
  for (auto it = std::filesystem::recursive_directory_iterator(folder, ec);
       !ec && it != std::filesystem::recursive_directory_iterator(); it.increment(ec)) {
    if (!it->is_regular_file(ec)) continue;
    const long owner = partial_file_owner(it->path().filename().string());
    if (owner <= 0 || owner == ::getpid() || process_exists(owner)) continue;
    std::error_code remove_error;
    if (std::filesystem::remove(it->path(), remove_error)) removed.push_back(it->path());
  }
  std::sort(removed.begin(), removed.end());
  return removed;
}

}  // namespace packforge::exporters
