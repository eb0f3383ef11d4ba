#include "kicker/env/sim/renderer.h"

#include <GL/osmesa.h>
#include <mujoco/mujoco.h>

#include <cstring>
#include <stdexcept>
#include <vector>

namespace kicker {

struct Renderer::Impl {
  const mjModel* model = nullptr;
  int width = 0, height = 0;
  OSMesaContext gl = nullptr;
  std::vector<unsigned char> gl_buffer;  // OSMesa's window buffer (unused: MuJoCo renders offscreen)
  mjvScene scene;
  mjvOption option;
  mjvCamera camera;
  mjrContext context;
  std::vector<unsigned char> pixels;

  void make_current() {
    if (!OSMesaMakeCurrent(gl, gl_buffer.data(), GL_UNSIGNED_BYTE, width, height))
      throw std::runtime_error("Renderer: OSMesaMakeCurrent failed");
  }
};

Renderer::Renderer(const mjModel* model, int width, int height, int samples) : impl_(std::make_unique<Impl>()) {
  Impl& r = *impl_;
  if (width > model->vis.global.offwidth || height > model->vis.global.offheight)
    throw std::invalid_argument("Renderer: " + std::to_string(width) + "x" + std::to_string(height) +
                                " exceeds the model's offscreen buffer " +
                                std::to_string(model->vis.global.offwidth) + "x" +
                                std::to_string(model->vis.global.offheight));
  r.model = model;
  r.width = width;
  r.height = height;
  r.gl = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
  if (!r.gl) throw std::runtime_error("Renderer: cannot create an OSMesa context");
  r.gl_buffer.resize(static_cast<std::size_t>(width) * height * 4);
  r.make_current();
  mjv_defaultScene(&r.scene);
  mjv_defaultOption(&r.option);
  mjv_defaultCamera(&r.camera);
  mjr_defaultContext(&r.context);
  mjv_makeScene(model, &r.scene, 2000);
  if (samples >= 0 && samples != model->vis.quality.offsamples) {
    // the context takes its multisampling from the model: a copy with ours
    mjModel* copy = mj_copyModel(nullptr, model);
    copy->vis.quality.offsamples = samples;
    mjr_makeContext(copy, &r.context, mjFONTSCALE_100);
    mj_deleteModel(copy);
  } else {
    mjr_makeContext(model, &r.context, mjFONTSCALE_100);
  }
  mjr_setBuffer(mjFB_OFFSCREEN, &r.context);
  if (r.context.currentBuffer != mjFB_OFFSCREEN) throw std::runtime_error("Renderer: no offscreen buffer");
  r.pixels.resize(static_cast<std::size_t>(width) * height * 3);
}

Renderer::~Renderer() {
  Impl& r = *impl_;
  if (r.gl) {
    OSMesaMakeCurrent(r.gl, r.gl_buffer.data(), GL_UNSIGNED_BYTE, r.width, r.height);
    mjr_freeContext(&r.context);
    mjv_freeScene(&r.scene);
    OSMesaDestroyContext(r.gl);
  }
}

int Renderer::width() const { return impl_->width; }
int Renderer::height() const { return impl_->height; }

Image Renderer::render(mjData* data, const std::string& camera) {
  Impl& r = *impl_;
  int cam = mj_name2id(r.model, mjOBJ_CAMERA, camera.c_str());
  if (cam < 0) throw std::invalid_argument("Renderer: the model has no camera '" + camera + "'");
  r.make_current();
  mjr_setBuffer(mjFB_OFFSCREEN, &r.context);
  r.camera.type = mjCAMERA_FIXED;
  r.camera.fixedcamid = cam;
  mjrRect viewport = {0, 0, r.width, r.height};
  mjv_updateScene(r.model, data, &r.option, nullptr, &r.camera, mjCAT_ALL, &r.scene);
  mjr_render(viewport, &r.scene, &r.context);
  mjr_readPixels(r.pixels.data(), nullptr, viewport, &r.context);
  // OpenGL rows start at the bottom
  Image img;
  img.width = r.width;
  img.height = r.height;
  img.rgb.resize(r.pixels.size());
  const std::size_t row = static_cast<std::size_t>(r.width) * 3;
  for (int y = 0; y < r.height; ++y)
    std::memcpy(&img.rgb[y * row], &r.pixels[(r.height - 1 - y) * row], row);
  return img;
}

}  // namespace kicker
