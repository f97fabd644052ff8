// SPDX-License-Identifier: MIT
/// @file Atomic file output: a crash never leaves a half-written file under the final name.
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace packforge::exporters {

/// Writes @p path atomically: @p write fills a temporary file in the same folder, which is then
/// flushed to disk (fsync) and renamed over @p path, and the folder is synced. If @p write throws,
/// the temporary file is removed and @p path is left as it was.
/// @param write receives the temporary path to write
/// @throws IoError when the folder is not writable or a system call fails
void write_atomically(const std::filesystem::path& path,
                      const std::function<void(const std::filesystem::path& temporary)>& write);

/// write_atomically for text content.
void write_text_atomically(const std::filesystem::path& path, const std::string& content);

/// The process id in a temporary name of write_atomically (".NAME.partial-PID"), or 0 when
/// @p file_name is not such a name.
long partial_file_owner(const std::string& file_name);

/// Removes, under @p folder and its subfolders, the temporary files that write_atomically left
/// behind in a process that no longer exists (killed with SIGKILL, or the machine died): they
/// hold half an output and can never be finished. Temporaries of running processes (a second
/// packforge writing in the same folder) are kept.
/// @return the files removed; an absent folder gives none
std::vector<std::filesystem::path> remove_abandoned_partial_files(const std::filesystem::path& folder);

}  // namespace packforge::exporters
