// Renders a face model posed by FAP frames into RGB images: deformation, per-vertex normals and
// lighting (one fixed directional light plus ambient), projection and rasterization. Output is
// bit-identical for identical input: one thread, fixed operation order, no fused multiply-add.
#pragma once

#include <array>
#include <optional>
#include <vector>

#include "fba/fap_track.h"
#include "fba/render/deform.h"
#include "fba/render/face_model.h"
#include "fba/render/face_shapes.h"
#include "fba/render/image.h"
#include "fba/render/raster.h"
#include "fba/status.h"

namespace fba::render {

struct Camera {
  Vec3f eye{0, 0, 8};
  Vec3f target{0, 0, 0};
  Vec3f up{0, 1, 0};
  double fov_y_degrees = 20;
};

struct RenderOptions {
  int width = 512;
  int height = 512;
  std::optional<Camera> camera;  // default: FramingCamera(model, width / height)
  int supersample = 1;           // 1..4: render k x k samples per pixel and average them
  Rgb8 background_top{58, 66, 80};
  Rgb8 background_bottom{24, 27, 34};
};

inline constexpr int kMaxImageSide = 8192;

// A camera in front of the face (on +z) that frames the head with a small margin.
Camera FramingCamera(const FaceModel& model, double aspect);

class Renderer {
 public:
  // Checks the model and the options (sizes 1..8192, supersample 1..4).
  static Result<Renderer> Create(FaceModel model, RenderOptions options = {});

  // The frame as given: masked low-level FAPs plus its high-level shapes; unmasked FAPs are
  // neutral. To play a track, pass frames through FapHold first.
  Image Render(const FapFrame& frame);
  void Render(const FapFrame& frame, Image& out);
  void RenderValues(const FapValues& values, Image& out);

  // Where a model-space point lands in the output picture (pixels, origin at the top-left
  // corner, y down; the same projection the rasterizer uses, before sub-pixel snapping).
  // nullopt for a point behind the camera.
  std::optional<std::array<double, 2>> ProjectToPixels(Vec3f p) const;

  // Vertex positions of the last render (for vertex-error metrics).
  const std::vector<Vec3f>& posed_positions() const { return posed_; }
  const FaceModel& model() const { return model_; }
  const RenderOptions& options() const { return options_; }
  const Camera& camera() const { return camera_; }

  Renderer(Renderer&& other) noexcept;
  Renderer& operator=(Renderer&&) = delete;
  Renderer(const Renderer&) = delete;

 private:
  Renderer(FaceModel model, RenderOptions options);
  void Shade();
  void Rasterize(Image& target);

  FaceModel model_;
  RenderOptions options_;
  Camera camera_;
  Deformer deformer_;
  Image background_;   // at the internal (supersampled) size
  Image internal_;     // supersampled frame, when supersample > 1
  std::vector<Vec3f> posed_, normals_;
  std::vector<ScreenVertex> screen_;
  Rasterizer raster_;
};

}  // namespace fba::render
