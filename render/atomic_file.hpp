#pragma once
// Writing an output file so that a reader never sees it half written and a failure leaves the
// previous file intact: the bytes go to a temporary file beside it (unique to the process and
// call), which is renamed onto the path only when complete and closed without error.
// An existing path that is not a regular file (a directory, a symbolic link, a device) is
// never replaced: that is an error, so a figure name cannot redirect a write elsewhere.
#include <cstdio>
#include <filesystem>
#include <functional>

namespace gp::render {

// `write` gets the open temporary file and returns false on failure. Throws RenderError
// naming `what` (the calling function) and the path when the target is not a regular file,
// the temporary file cannot be made, `write` fails, or closing or renaming fails; the
// temporary file is removed then.
void write_file_atomically(const std::filesystem::path& path, const char* what,
                           const std::function<bool(std::FILE*)>& write);

}  // namespace gp::render
