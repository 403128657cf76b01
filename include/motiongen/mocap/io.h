// File input and all-or-nothing file output.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace motiongen {

// Whole file as bytes; throws Error("FILE: cannot open ...") on failure.
std::string read_file(const std::string& path);

// Writes every (path, content) pair to a temporary file beside its target,
// flushes, then renames them all into place. If anything fails before the
// renames, no target is touched and the temporaries are removed.
void write_files_atomic(const std::vector<std::pair<std::string, std::string>>& files);
// Whether `path` is one of those temporaries (TARGET.tmp-motiongen-PID), left
// behind only by a killed process: folder scans skip them.
bool is_temporary_file(const std::string& path);
inline void write_file_atomic(const std::string& path, const std::string& content) {
  write_files_atomic({{path, content}});
}

// Lower-case extension without the dot ("amc"), or "" when none.
std::string extension_of(const std::string& path);
// Path with its extension replaced ("a/b.bvh", "asf" -> "a/b.asf").
std::string replace_extension(const std::string& path, std::string_view ext);

}  // namespace motiongen
