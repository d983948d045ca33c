#include "fba/body_render/body_renderer.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "fba/render/renderer.h"

namespace fba::render {
namespace {

using Eigen::Vector3d;

Vec3f ToVec3f(const Vector3d& v) { return {static_cast<float>(v.x()), static_cast<float>(v.y()), static_cast<float>(v.z())}; }
Vector3d ToVector3d(Vec3f v) { return {v.x, v.y, v.z}; }

constexpr double kAzimuthDegrees = 30, kElevationDegrees = 12, kFovDegrees = 30;
constexpr double kPupilDistance = 0.063;  // metres, adult mean
constexpr double kFloorTile = 0.5;

// The camera's axes for a viewing direction (from the target toward the eye).
struct Axes {
  Vector3d back, right, up;
};
Axes ViewAxes() {
  const double az = body::Radians(kAzimuthDegrees), el = body::Radians(kElevationDegrees);
  Axes a;
  a.back = Vector3d(std::sin(az) * std::cos(el), std::sin(el), std::cos(az) * std::cos(el));
  a.right = Vector3d(0, 1, 0).cross(a.back).normalized();
  a.up = a.back.cross(a.right);
  return a;
}

// Draws the checker floor into `image` (depth is thrown away: the body is always above it).
void DrawFloor(Image& image, const Camera& camera, const Lighting& lighting, const Box3& area) {
  if (area.empty()) return;
  const double x0 = std::floor((area.lo.x() - 1.0) / kFloorTile) * kFloorTile, x1 = std::ceil((area.hi.x() + 1.0) / kFloorTile) * kFloorTile;
  const double z0 = std::floor((area.lo.z() - 1.0) / kFloorTile) * kFloorTile, z1 = std::ceil((area.hi.z() + 1.0) / kFloorTile) * kFloorTile;
  const int nx = std::min(200, static_cast<int>(std::lround((x1 - x0) / kFloorTile)));
  const int nz = std::min(200, static_cast<int>(std::lround((z1 - z0) / kFloorTile)));
  std::vector<Vec3f> positions, normals;
  std::vector<ColorF> colors;
  std::vector<std::array<uint32_t, 3>> triangles;
  // Each tile's own four corners (so tiles keep flat colours), split into small tiles near the
  // camera would not be needed: the floor is kept within the motion's reach plus a metre.
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < nz; ++j) {
      const float xa = static_cast<float>(x0 + i * kFloorTile), xb = static_cast<float>(x0 + (i + 1) * kFloorTile);
      const float za = static_cast<float>(z0 + j * kFloorTile), zb = static_cast<float>(z0 + (j + 1) * kFloorTile);
      const ColorF c = ((i + j) % 2 == 0) ? ColorF{0.42f, 0.43f, 0.45f} : ColorF{0.33f, 0.34f, 0.36f};
      const uint32_t base = static_cast<uint32_t>(positions.size());
      for (Vec3f p : {Vec3f{xa, 0, za}, Vec3f{xb, 0, za}, Vec3f{xb, 0, zb}, Vec3f{xa, 0, zb}}) {
        positions.push_back(p);
        normals.push_back({0, 1, 0});
        colors.push_back(c);
      }
      // Counter-clockwise seen from above (+y).
      triangles.push_back({base, base + 2, base + 1});
      triangles.push_back({base, base + 3, base + 2});
    }
  std::vector<ScreenVertex> screen;
  ShadeAndProject(positions, normals, colors, camera, lighting, image.width, image.height, screen);
  Rasterizer raster;
  const Image background = image;
  raster.Begin(image, background);
  for (const auto& t : triangles) raster.Draw(screen[t[0]], screen[t[1]], screen[t[2]]);
}

}  // namespace

Box3 MotionBounds(const body::Humanoid& h, const BapTrack& track, body::AxisSigns signs) {
  Box3 box;
  body::BapHold hold;
  body::BodyPose pose;
  for (const BapFrame& f : track.frames) {
    body::ComputePose(h, body::AnglesOfFrame(track, hold.Apply(f)), signs, pose);
    for (const Vector3d& p : pose.position) box.Add(p);
    for (int s = 0; s < static_cast<int>(h.sites().size()); ++s) box.Add(pose.SitePosition(h, s));
  }
  if (track.frames.empty()) {  // the rest pose
    for (const body::Joint& j : h.joints()) box.Add(j.center);
    for (const body::Site& s : h.sites()) box.Add(s.rest);
  }
  return box;
}

Camera FramingBodyCamera(const Box3& input, double aspect) {
  Box3 box = input;
  box.Add(Vector3d(box.lo.x(), 0, box.lo.z()));  // keep the floor under the feet in view
  const Vector3d center = 0.5 * (box.lo + box.hi);
  const Axes axes = ViewAxes();
  double half_w = 0, half_h = 0, half_d = 0;
  for (int corner = 0; corner < 8; ++corner) {
    const Vector3d p((corner & 1) ? box.hi.x() : box.lo.x(), (corner & 2) ? box.hi.y() : box.lo.y(), (corner & 4) ? box.hi.z() : box.lo.z());
    const Vector3d d = p - center;
    half_w = std::max(half_w, std::fabs(d.dot(axes.right)));
    half_h = std::max(half_h, std::fabs(d.dot(axes.up)));
    half_d = std::max(half_d, std::fabs(d.dot(axes.back)));
  }
  const double tan_half = std::tan(body::Radians(kFovDegrees) / 2);
  const double margin = 1.08;
  const double distance = margin * std::max(half_h / tan_half, half_w / (tan_half * std::max(aspect, 1e-3))) + half_d;
  Camera cam;
  cam.fov_y_degrees = kFovDegrees;
  cam.target = ToVec3f(center);
  cam.eye = ToVec3f(center + distance * axes.back);
  cam.up = {0, 1, 0};
  return cam;
}

Result<BodyRenderer> BodyRenderer::Create(const body::Humanoid& humanoid, const Camera& camera, BodyRenderOptions options,
                                          std::optional<FaceModel> face) {
  if (options.width < 1 || options.height < 1 || options.width > kMaxImageSide || options.height > kMaxImageSide)
    return InvalidArgument("render size " + std::to_string(options.width) + "x" + std::to_string(options.height) +
                           ": each side must be 1.." + std::to_string(kMaxImageSide));
  if (options.supersample < 1 || options.supersample > 4)
    return InvalidArgument("supersample " + std::to_string(options.supersample) + ": expected 1..4");
  if (!(camera.fov_y_degrees > 1 && camera.fov_y_degrees < 170)) return InvalidArgument("camera field of view must be 1..170 degrees");
  if (face) {
    FBA_RETURN_IF_ERROR(ValidateModel(*face));
    if (!(face->units.es > 0)) return InvalidArgument("the face model has no eye separation to scale it by");
  }
  return BodyRenderer(humanoid, camera, options, std::move(face));
}

BodyRenderer::BodyRenderer(const body::Humanoid& humanoid, const Camera& camera, BodyRenderOptions options, std::optional<FaceModel> face)
    : humanoid_(humanoid), camera_(camera), options_(options), mesh_(DefaultBodyMesh(humanoid)), face_(std::move(face)) {
  // The light comes from the viewer's upper left, as on the face renderer's pictures.
  const Vector3d eye = ToVector3d(camera_.eye), target = ToVector3d(camera_.target);
  const Vector3d back = (eye - target).normalized();
  const Vector3d right = Vector3d(0, 1, 0).cross(back).normalized(), up = back.cross(right);
  lighting_.direction = ToVec3f(-0.42 * right + 0.52 * up + 0.74 * back);

  std::vector<bool> hidden(mesh_.triangles.size(), false);
  if (face_)
    for (uint32_t t : mesh_.head_triangles) hidden[t] = true;
  for (size_t t = 0; t < mesh_.triangles.size(); ++t)
    if (!hidden[t]) triangles_.push_back(mesh_.triangles[t]);
  colors_ = mesh_.colors;
  if (face_) {
    deformer_.emplace(*face_);
    face_scale_ = static_cast<float>(kPupilDistance / (face_->units.es * 1024.0));
    const uint32_t base = static_cast<uint32_t>(mesh_.positions.size());
    for (const auto& t : face_->triangles) {
      if (face_->parts[t[0]] == Part::kNeck || face_->parts[t[1]] == Part::kNeck || face_->parts[t[2]] == Part::kNeck) continue;
      triangles_.push_back({t[0] + base, t[1] + base, t[2] + base});
    }
    colors_.insert(colors_.end(), face_->colors.begin(), face_->colors.end());
  }
  const int k = options_.supersample;
  background_ = GradientBackground(options_.width * k, options_.height * k, options_.background_top, options_.background_bottom);
  if (options_.floor) {
    Box3 area = options_.floor_area;
    if (area.empty()) area.Add(target);
    DrawFloor(background_, camera_, lighting_, area);
  }
}

BodyRenderer::BodyRenderer(BodyRenderer&& o) noexcept
    : humanoid_(o.humanoid_),
      camera_(o.camera_),
      options_(o.options_),
      lighting_(o.lighting_),
      mesh_(std::move(o.mesh_)),
      face_(std::move(o.face_)),
      face_scale_(o.face_scale_),
      triangles_(std::move(o.triangles_)),
      background_(std::move(o.background_)),
      internal_(std::move(o.internal_)),
      colors_(std::move(o.colors_)),
      raster_(std::move(o.raster_)) {
  if (face_) deformer_.emplace(*face_);  // the deformer refers to the model, which moved
}

void BodyRenderer::Render(const body::BodyAngles& angles, const FapValues* face_values, Image& out) {
  body::ComputePose(humanoid_, angles, options_.signs, pose_);
  PoseBodyMesh(mesh_, humanoid_, pose_, positions_, normals_);
  if (face_) {
    static const FapValues kNeutral{};
    deformer_->Pose(face_values ? *face_values : kNeutral, face_posed_);
    // Face model units -> metres on the skull base: feature point 7.1 (the head pivot) at the
    // skull base's centre, turned with it.
    const int skull = *humanoid_.Find("skullbase");
    const Vector3d center = humanoid_.joint(skull).center;
    const Vec3f pivot = face_->head_pivot;
    for (Vec3f& p : face_posed_) {
      const Vector3d rest = center + face_scale_ * ToVector3d(p - pivot);
      p = ToVec3f(pose_.Place(humanoid_, skull, rest));
    }
    AccumulateNormals(face_posed_, face_->triangles, face_normals_);
    positions_.insert(positions_.end(), face_posed_.begin(), face_posed_.end());
    normals_.insert(normals_.end(), face_normals_.begin(), face_normals_.end());
  }
  const int k = options_.supersample;
  ShadeAndProject(positions_, normals_, colors_, camera_, lighting_, options_.width * k, options_.height * k, screen_);
  if (k == 1) {
    Rasterize(out);
    return;
  }
  Rasterize(internal_);
  Downsample(internal_, k, options_.width, options_.height, out);
}

void BodyRenderer::Rasterize(Image& target) {
  raster_.Begin(target, background_);
  for (const auto& t : triangles_) raster_.Draw(screen_[t[0]], screen_[t[1]], screen_[t[2]]);
}

void FigurePlayer::Render(const FapFrame* face, const BapFrame* body, Image& out) {
  if (face) face_hold_.Apply(*face);
  if (body) body_hold_.Apply(*body);
  const FapValues values = EffectiveFapValues(face_hold_.current());
  renderer_.Render(body::AnglesOfFrame(units_, body_hold_.current()), &values, out);
}

}  // namespace fba::render
