#include "kicker/hardware/camera/image_sequence_source.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <stdexcept>
#include <string>

#include <opencv2/imgcodecs.hpp>

namespace kicker {

namespace {

std::vector<std::filesystem::path> list_folder(const std::filesystem::path& folder) {
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(folder)) {
    std::string ext = e.path().extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
    if (e.is_regular_file() && ext == ".png") files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

std::vector<std::filesystem::path> expand_pattern(const std::filesystem::path& pattern) {
  const std::string p = pattern.string();
  std::vector<std::filesystem::path> files;
  auto name = [&](int i) {
    std::vector<char> buf(p.size() + 32);
    std::snprintf(buf.data(), buf.size(), p.c_str(), i);
    return std::filesystem::path(buf.data());
  };
  int first = std::filesystem::exists(name(0)) ? 0 : 1;
  for (int i = first; std::filesystem::exists(name(i)); ++i) files.push_back(name(i));
  return files;
}

}  // namespace

ImageSequenceSource::ImageSequenceSource(const std::filesystem::path& folder_or_pattern, double fps)
    : fps_(fps) {
  if (!(fps > 0)) throw std::invalid_argument("ImageSequenceSource: fps must be positive");
  const std::string s = folder_or_pattern.string();
  if (std::filesystem::is_directory(folder_or_pattern)) {
    files_ = list_folder(folder_or_pattern);
  } else if (s.find('%') != std::string::npos) {
    // exactly one integer conversion, so that snprintf reads what we pass
    auto pct = s.find('%');
    auto conv = pct + 1;
    while (conv < s.size() && std::isdigit(static_cast<unsigned char>(s[conv]))) ++conv;
    if (s.find('%', pct + 1) != std::string::npos || conv >= s.size() || s[conv] != 'd')
      throw std::runtime_error(s + ": an image pattern needs exactly one %d conversion (e.g. %04d)");
    files_ = expand_pattern(folder_or_pattern);
  } else {
    throw std::runtime_error(s + ": neither a folder nor a printf pattern of images");
  }
  if (files_.empty()) throw std::runtime_error(s + ": no PNG images found");
}

std::optional<Frame> ImageSequenceSource::next() {
  if (ended()) return std::nullopt;
  const std::filesystem::path& file = files_[next_];
  cv::Mat img = cv::imread(file.string(), cv::IMREAD_COLOR);
  if (img.empty()) throw std::runtime_error(file.string() + ": cannot read image");
  Frame f;
  f.image = img;
  f.index = static_cast<std::int64_t>(next_);
  f.time = static_cast<double>(next_) / fps_;
  ++next_;
  return f;
}

}  // namespace kicker
