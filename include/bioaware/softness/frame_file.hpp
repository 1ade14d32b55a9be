// Camera frames as image files (PNG, JPEG, PPM, ... through OpenCV's codecs), with the errors a
// user can act on: no such file, a directory, an undecodable file, a format with no writer.
#pragma once

#include <opencv2/core.hpp>
#include <string>

namespace bioaware::softness {

/// The 8-bit BGR frame in the image file `path`. Throws InputError(field, ...) when it is no
/// readable file (core/text_file.hpp's words) or OpenCV cannot decode it.
cv::Mat readFrame(const std::string& path, const std::string& field);

/// Writes `frame` to `path` in the format its extension names. Throws InputError(field, ...)
/// for an extension OpenCV has no writer for (".txt"), a path it cannot write (a directory, a
/// missing folder), or an encoder failure; never an OpenCV exception.
void writeFrame(const std::string& path, const cv::Mat& frame, const std::string& field);

}  // namespace bioaware::softness
