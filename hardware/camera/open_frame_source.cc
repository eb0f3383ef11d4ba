#include "kicker/hardware/camera/open_frame_source.h"

#include <stdexcept>

#include "kicker/hardware/camera/image_sequence_source.h"
#include "kicker/hardware/camera/v4l2_source.h"
#include "kicker/hardware/camera/video_file_source.h"

namespace kicker {

std::unique_ptr<FrameSource> open_frame_source(const FrameSourceConfig& config) {
  switch (config.kind) {
    case SourceKind::Device: return std::make_unique<V4L2Source>(config);
    case SourceKind::Video: return std::make_unique<VideoFileSource>(config.path, config.fps);
    case SourceKind::Images: return std::make_unique<ImageSequenceSource>(config.path, config.fps);
    case SourceKind::Sim: break;
  }
  throw std::invalid_argument("open_frame_source: simulator frames come from SimFrameSource (sim_frame_source.h)");
}

}  // namespace kicker
