// Renders the default humanoid posed by BAP frames (and, when a face track comes with it, the
// face model on its neck, posed by the FAPs) with the reference rasterizer: the same z-buffer,
// lighting and projection as the face renderer (fba/render/shading.h), bit-identical output for
// identical input. The floor (a checker board at y = 0) is drawn once into the background.
#pragma once

#include <optional>
#include <span>
#include <vector>

#include "fba/bap_track.h"
#include "fba/body/humanoid.h"
#include "fba/body/pose.h"
#include "fba/body_render/body_mesh.h"
#include "fba/fap_track.h"
#include "fba/render/deform.h"
#include "fba/render/face_shapes.h"
#include "fba/render/face_model.h"
#include "fba/render/image.h"
#include "fba/render/shading.h"
#include "fba/status.h"

namespace fba::render {

struct Box3 {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e30), hi = Eigen::Vector3d::Constant(-1e30);
  void Add(const Eigen::Vector3d& p) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  bool empty() const { return lo.x() > hi.x(); }
};

// Where a track takes the body: every joint and site over every frame (held BAPs).
Box3 MotionBounds(const body::Humanoid& humanoid, const BapTrack& track, body::AxisSigns signs);

// A camera that sees the whole box from the front left, a little above (the humanoid faces +z),
// with a margin; `aspect` = width / height.
Camera FramingBodyCamera(const Box3& box, double aspect);

struct BodyRenderOptions {
  int width = 512;
  int height = 512;
  int supersample = 1;  // 1..4
  body::AxisSigns signs = body::AxisSigns::kTable;
  Rgb8 background_top{58, 66, 80};
  Rgb8 background_bottom{24, 27, 34};
  bool floor = true;
  // The area the floor covers (the camera's box is used when empty).
  Box3 floor_area;
};

class BodyRenderer {
 public:
  // `face`, when given, replaces the drawn head by that face model on the neck (scaled to an
  // adult's 63 mm between the pupils, its feature point 7.1 on the skull base).
  static Result<BodyRenderer> Create(const body::Humanoid& humanoid, const Camera& camera, BodyRenderOptions options = {},
                                     std::optional<FaceModel> face = std::nullopt);

  void Render(const body::BodyAngles& angles, Image& out) { Render(angles, nullptr, out); }
  // With the face (ignored when the renderer has none): `face_values` pose it.
  void Render(const body::BodyAngles& angles, const FapValues* face_values, Image& out);

  const body::BodyPose& pose() const { return pose_; }
  const Camera& camera() const { return camera_; }
  bool has_face() const { return face_.has_value(); }
  size_t triangle_count() const { return triangles_.size(); }

  BodyRenderer(BodyRenderer&& other) noexcept;
  BodyRenderer& operator=(BodyRenderer&&) = delete;
  BodyRenderer(const BodyRenderer&) = delete;

 private:
  BodyRenderer(const body::Humanoid& humanoid, const Camera& camera, BodyRenderOptions options, std::optional<FaceModel> face);
  void Rasterize(Image& target);

  const body::Humanoid& humanoid_;
  Camera camera_;
  BodyRenderOptions options_;
  Lighting lighting_;
  BodyMesh mesh_;
  std::optional<FaceModel> face_;
  std::optional<Deformer> deformer_;
  float face_scale_ = 1;
  std::vector<std::array<uint32_t, 3>> triangles_;  // the body's (without the head when a face is drawn), then the face's
  Image background_, internal_;
  body::BodyPose pose_;
  std::vector<Vec3f> positions_, normals_, face_posed_, face_normals_;
  std::vector<ColorF> colors_;
  std::vector<ScreenVertex> screen_;
  Rasterizer raster_;
};

// Plays the frames of a figure, face and body, the way an MPEG-4 player shows them: each part
// holds its absent values (FapHold, BapHold), a part without data so far is neutral (the rest
// pose). The one entry point for every source: a .bap with a .fap beside it (fba render --face)
// and, once streams carry body planes, each decoded frame of an .fba with its optional body.
class FigurePlayer {
 public:
  // `body_angle_unit`: the unit of the body frames' rotations (BapTrack::angle_unit).
  FigurePlayer(BodyRenderer& renderer, BapAngleUnit body_angle_unit) : renderer_(renderer) { units_.angle_unit = body_angle_unit; }

  // `face`: this picture's face frame, or nullptr (the last one holds); `body`: its body frame,
  // or nullptr (the last one holds).
  void Render(const FapFrame* face, const BapFrame* body, Image& out);

 private:
  BodyRenderer& renderer_;
  BapTrack units_;  // no frames: carries the angle unit for body::AnglesOfFrame
  FapHold face_hold_;
  body::BapHold body_hold_;
};

}  // namespace fba::render
