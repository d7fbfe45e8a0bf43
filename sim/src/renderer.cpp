// SPDX-License-Identifier: Apache-2.0
#include "pawprint/sim/renderer.hpp"

#include <GL/osmesa.h>
#include <mujoco/mujoco.h>

#include <cstring>
#include <vector>

#include "pawprint/core/errors.hpp"

namespace pawprint::sim {

struct Renderer::Context {
  OSMesaContext gl = nullptr;
  std::vector<unsigned char> buffer;
  int width = 0, height = 0;
  mjvScene scene;
  mjrContext context;
  mjvOption option;

  Context(const mjModel* m, bool shadows, bool sky) {
    width = m->vis.global.offwidth;
    height = m->vis.global.offheight;
    gl = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
    if (gl == nullptr) throw BackendError("OSMesaCreateContextExt failed");
    buffer.resize(static_cast<std::size_t>(width) * height * 4);
    make_current();
    mjv_defaultOption(&option);
    mjv_defaultScene(&scene);
    mjr_defaultContext(&context);
    mjv_makeScene(m, &scene, 2000);
    mjr_makeContext(m, &context, mjFONTSCALE_100);
    scene.flags[mjRND_SHADOW] = shadows ? 1 : 0;
    scene.flags[mjRND_SKYBOX] = sky ? 1 : 0;
  }
  ~Context() {
    make_current();
    mjr_freeContext(&context);
    mjv_freeScene(&scene);
    // Unbind first: Mesa frees a context's framebuffer only when it is no longer current.
    OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
    OSMesaDestroyContext(gl);
  }
  /// The context must be current in the calling thread, or every GL call silently does
  /// nothing and the image stays all zero; so make it current before each use.
  void make_current() {
    if (!OSMesaMakeCurrent(gl, buffer.data(), GL_UNSIGNED_BYTE, width, height))
      throw BackendError("OSMesaMakeCurrent failed");
  }
};

Renderer::Renderer(const mjModel_* model, bool shadows, bool sky)
    : model_(model), gl_(std::make_unique<Context>(model, shadows, sky)) {}

Renderer::~Renderer() = default;

int Renderer::width() const { return gl_->width; }
int Renderer::height() const { return gl_->height; }

Image Renderer::render(mjData_* data, const View& view, int width, int height) {
  if (width > gl_->width || height > gl_->height)
    throw BackendError("mujoco_sim: view larger than the offscreen buffer");
  gl_->make_current();
  mjr_setBuffer(mjFB_OFFSCREEN, &gl_->context);
  mjvCamera cam;
  mjv_defaultCamera(&cam);
  if (view.camera_id >= 0) {
    cam.type = mjCAMERA_FIXED;
    cam.fixedcamid = view.camera_id;
  } else {
    cam.type = mjCAMERA_TRACKING;
    cam.trackbodyid = view.track_body;
    cam.azimuth = view.azimuth_deg;
    cam.elevation = view.elevation_deg;
    cam.distance = view.distance_m;
  }
  mjv_updateScene(model_, data, &gl_->option, nullptr, &cam, mjCAT_ALL, &gl_->scene);
  const mjrRect viewport{0, 0, width, height};
  mjr_render(viewport, &gl_->scene, &gl_->context);
  Image flipped = Image::make(width, height, PixelFormat::rgb8);
  std::vector<unsigned char> rgb(static_cast<std::size_t>(width) * height * 3);
  mjr_readPixels(rgb.data(), nullptr, viewport, &gl_->context);
  // GL rows are bottom-up.
  bool any = false;
  for (int v = 0; v < height; ++v) {
    const unsigned char* src = rgb.data() + static_cast<std::size_t>(height - 1 - v) * width * 3;
    std::memcpy(flipped.row(v), src, static_cast<std::size_t>(width) * 3);
  }
  for (unsigned char b : rgb) any = any || b != 0;
  if (!any) throw BackendError("mujoco_sim: rendered an all-zero image (no current GL context?)");
  return flipped;
}

}  // namespace pawprint::sim
