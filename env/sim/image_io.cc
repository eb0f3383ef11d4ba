// PNG and video output through OpenCV.
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include <stdexcept>
#include <string>

#include "kicker/env/sim/image.h"
#include "kicker/env/sim/video_writer.h"

namespace kicker {

namespace {
cv::Mat to_bgr(const Image& image) {
  if (image.width <= 0 || image.height <= 0 ||
      image.rgb.size() != static_cast<std::size_t>(image.width) * image.height * 3)
    throw std::invalid_argument("image: size does not match its pixels");
  cv::Mat rgb(image.height, image.width, CV_8UC3, const_cast<std::uint8_t*>(image.rgb.data()));
  cv::Mat bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  return bgr;
}

std::filesystem::path temporary_for(const std::filesystem::path& file) {
  // keep the extension: OpenCV picks the format from it
  std::filesystem::path tmp = file;
  tmp.replace_filename(file.stem().string() + ".tmp" + file.extension().string());
  return tmp;
}
}  // namespace

void write_png(const Image& image, const std::filesystem::path& file) {
  cv::Mat bgr = to_bgr(image);
  std::filesystem::path tmp = temporary_for(file);
  if (!cv::imwrite(tmp.string(), bgr)) throw std::runtime_error(file.string() + ": cannot write PNG");
  std::filesystem::rename(tmp, file);
}

struct VideoWriter::Impl {
  std::filesystem::path file, tmp;
  cv::VideoWriter writer;
  int width = 0, height = 0, frames = 0;
  bool open = false;
};

VideoWriter::VideoWriter(const std::filesystem::path& file, double fps, int width, int height)
    : impl_(std::make_unique<Impl>()) {
  Impl& v = *impl_;
  v.file = file;
  v.tmp = temporary_for(file);
  v.width = width;
  v.height = height;
  std::string ext = file.extension().string();
  int fourcc;
  if (ext == ".mp4")
    fourcc = cv::VideoWriter::fourcc('m', 'p', '4', 'v');
  else if (ext == ".avi")
    fourcc = cv::VideoWriter::fourcc('M', 'J', 'P', 'G');
  else
    throw std::invalid_argument(file.string() + ": video must be .mp4 or .avi");
  if (!v.writer.open(v.tmp.string(), fourcc, fps, cv::Size(width, height)))
    throw std::runtime_error(file.string() + ": cannot open video writer");
  v.open = true;
}

VideoWriter::~VideoWriter() {
  try {
    close();
  } catch (...) {
  }
}

void VideoWriter::write(const Image& frame) {
  Impl& v = *impl_;
  if (!v.open) throw std::logic_error("VideoWriter: closed");
  if (frame.width != v.width || frame.height != v.height)
    throw std::invalid_argument("VideoWriter: frame size differs from the video's");
  v.writer.write(to_bgr(frame));
  ++v.frames;
}

void VideoWriter::close() {
  Impl& v = *impl_;
  if (!v.open) return;
  v.open = false;
  v.writer.release();
  std::filesystem::rename(v.tmp, v.file);
}

int VideoWriter::frames() const { return impl_->frames; }

}  // namespace kicker
