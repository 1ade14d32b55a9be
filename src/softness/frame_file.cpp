// Frame files through OpenCV's imgcodecs, its failures mapped to InputError at this boundary.
#include "bioaware/softness/frame_file.hpp"

#include <filesystem>
#include <opencv2/imgcodecs.hpp>

#include "bioaware/core/error.hpp"
#include "bioaware/core/text_file.hpp"

namespace bioaware::softness {

cv::Mat readFrame(const std::string& path, const std::string& field) {
  try {
    checkReadableFile(path);
  } catch (const InputError& e) {
    throw InputError(field, e.what());  // "<path>: is a directory, not a file"
  }
  cv::Mat img;
  try {
    img = cv::imread(path, cv::IMREAD_COLOR);
  } catch (const cv::Exception& e) {
    throw InputError(field, "cannot decode image " + showValue(path) + ": " + e.msg);
  }
  if (img.empty()) throw InputError(field, "cannot decode image " + showValue(path));
  return img;
}

void writeFrame(const std::string& path, const cv::Mat& frame, const std::string& field) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw InputError(field, showValue(path) + " is a directory, not a file");
  if (!cv::haveImageWriter(path)) {
    throw InputError(field, "no image format for " + showValue(fs::path(path).extension().string()) + " in " +
                                showValue(path) + " (use .png, .jpg, .bmp, .ppm, .tif)");
  }
  bool written = false;
  try {
    written = cv::imwrite(path, frame);
  } catch (const cv::Exception& e) {
    throw InputError(field, "cannot write " + showValue(path) + ": " + e.msg);
  }
  if (!written) throw InputError(field, "cannot write " + showValue(path) + " (does its folder exist?)");
}

}  // namespace bioaware::softness
