#pragma once
// Atomic file replacement: write to a temporary name beside the target, then rename, so an
// interrupted write never leaves a truncated file under the real name.

#include <functional>
#include <string>

namespace ISPH
{

/// Calls write(tmpPath) and renames tmpPath to path. If write throws, the temporary file is
/// removed and the exception propagates; the old file at `path` (if any) stays intact.
void writeAtomically(const std::string& path, const std::function<void(const std::string&)>& write);

/// Writes text to path atomically.
void writeTextAtomically(const std::string& path, const std::string& text);

} // namespace ISPH
