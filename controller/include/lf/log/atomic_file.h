#pragma once
// Files written so that their final name always holds a whole file: the text goes to a temporary
// name in the same folder, is flushed to the disk and renamed over the final name (a rename within
// one file system is atomic on POSIX). A failure (a full disk, a missing folder) removes the
// temporary file and leaves the final name as it was: absent, or the previous complete file.
#include <filesystem>
#include <functional>
#include <string>
#include <string_view>

namespace lf {

/// Writes `text` to `path` as above. `check`, when given, is called with the temporary file's path
/// once it is complete and before the rename (a scene that must load, say); what it throws
/// propagates and nothing is renamed. Throws std::runtime_error naming the path and the cause.
void write_file_atomically(const std::filesystem::path& path, std::string_view text,
                           const std::function<void(const std::filesystem::path&)>& check = {});

/// The temporary name write_file_atomically uses for `path` (".NAME.PID.tmp" beside it).
std::filesystem::path atomic_temp_path(const std::filesystem::path& path);

/// Whether a file name is one of those temporary names (left behind only by a killed process).
bool is_atomic_temp_name(const std::string& file_name);

}  // namespace lf
