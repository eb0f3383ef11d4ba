// Renderer: off-screen rendering of the table through OSMesa (no display, no
// GPU) with MuJoCo's own renderer, into RGB images. One OSMesa context per
// renderer, made current for each render() on the calling thread.
#pragma once

#include <memory>
#include <string>

#include "kicker/env/sim/image.h"

struct mjModel_;
struct mjData_;

namespace kicker {

class Renderer {
 public:
  // width × height must fit the model's offscreen buffer (visual/global);
  // samples: multisampling of the offscreen buffer (anti-aliasing), −1 = the
  // model's visual/quality offsamples. 0 renders about 2.5× faster.
  Renderer(const mjModel_* model, int width, int height, int samples = -1);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // renders the named camera ("below", "top") of the model's current state
  Image render(mjData_* data, const std::string& camera);

  int width() const;
  int height() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace kicker
