// Output files are written whole or not at all: the content goes to a temporary file in
// the target's directory, which is renamed over the target only once it is complete.
#pragma once

#include <string>

namespace harmonid::reports {

/// Writes `content` to `path` atomically; "-" writes to standard output. Throws
/// InputError naming the path when it cannot be written; the old file is then intact.
void write_output(const std::string& path, const std::string& content);

}  // namespace harmonid::reports
