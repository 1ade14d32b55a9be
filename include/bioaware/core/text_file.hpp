// Reading an input file whole, with the error a user can act on: no such file, a directory
// given where a file is meant, or a file that cannot be read.
#pragma once

#include <string>

namespace bioaware {

/// The bytes of the file at `path`. Throws InputError(path, ...): "cannot open the file: no
/// such file", "is a directory, not a file", or "cannot open the file" (permissions).
std::string readTextFile(const std::string& path);

/// The same checks without reading: throws as readTextFile would when `path` is no readable
/// regular file (for readers that open the file themselves, as OpenCV's image decoders do).
void checkReadableFile(const std::string& path);

}  // namespace bioaware
