#include "fba/render/renderer.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace fba::render {
namespace {

// Light from the viewer's upper left (the face's right is the viewer's left, -x).
constexpr Lighting kFaceLighting{{-0.42f, 0.52f, 0.74f}, 0.34f, 0.78f};

}  // namespace

Camera FramingCamera(const FaceModel& model, double aspect) {
  Vec3f lo{std::numeric_limits<float>::max(), std::numeric_limits<float>::max(), std::numeric_limits<float>::max()};
  Vec3f hi = lo * -1.0f;
  for (size_t i = 0; i < model.positions.size(); ++i) {
    if (model.parts[i] == Part::kNeck) continue;
    const Vec3f p = model.positions[i];
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
    hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
  }
  Camera cam;
  cam.fov_y_degrees = 20;
  const Vec3f center = (lo + hi) * 0.5f;
  // Leave room below the chin for the neck and a margin all round.
  const double half_h = 0.5 * (hi.y - lo.y) * 1.12, half_w = 0.5 * (hi.x - lo.x) * 1.12;
  const double tan_half = std::tan(cam.fov_y_degrees * 0.5 * 3.14159265358979323846 / 180.0);
  const double need = std::max(half_h, half_w / std::max(aspect, 1e-3));
  const double distance = need / tan_half + hi.z;
  cam.target = {center.x, center.y - static_cast<float>(0.04 * (hi.y - lo.y)), center.z};
  cam.eye = {cam.target.x, cam.target.y, static_cast<float>(center.z + distance)};
  return cam;
}

Result<Renderer> Renderer::Create(FaceModel model, RenderOptions options) {
  FBA_RETURN_IF_ERROR(ValidateModel(model));
  if (options.width < 1 || options.height < 1 || options.width > kMaxImageSide || options.height > kMaxImageSide)
    return InvalidArgument("render size " + std::to_string(options.width) + "x" + std::to_string(options.height) +
                           ": each side must be 1.." + std::to_string(kMaxImageSide));
  if (options.supersample < 1 || options.supersample > 4)
    return InvalidArgument("supersample " + std::to_string(options.supersample) + ": expected 1..4");
  if (options.camera && !(options.camera->fov_y_degrees > 1 && options.camera->fov_y_degrees < 170))
    return InvalidArgument("camera field of view must be 1..170 degrees");
  return Renderer(std::move(model), options);
}

Renderer::Renderer(FaceModel model, RenderOptions options)
    : model_(std::move(model)), options_(options), deformer_(model_) {
  camera_ = options_.camera ? *options_.camera
                            : FramingCamera(model_, static_cast<double>(options_.width) / options_.height);
  const int k = options_.supersample;
  background_ = GradientBackground(options_.width * k, options_.height * k, options_.background_top, options_.background_bottom);
}

Renderer::Renderer(Renderer&& other) noexcept
    : model_(std::move(other.model_)),
      options_(other.options_),
      camera_(other.camera_),
      deformer_(model_),
      background_(std::move(other.background_)),
      internal_(std::move(other.internal_)),
      posed_(std::move(other.posed_)),
      normals_(std::move(other.normals_)),
      screen_(std::move(other.screen_)),
      raster_(std::move(other.raster_)) {}

Image Renderer::Render(const FapFrame& frame) {
  Image out;
  Render(frame, out);
  return out;
}

void Renderer::Render(const FapFrame& frame, Image& out) { RenderValues(EffectiveFapValues(frame), out); }

void Renderer::RenderValues(const FapValues& values, Image& out) {
  deformer_.Pose(values, posed_);
  Shade();
  const int k = options_.supersample;
  if (k == 1) {
    Rasterize(out);
    return;
  }
  Rasterize(internal_);
  Downsample(internal_, k, options_.width, options_.height, out);
}

void Renderer::Shade() {
  AccumulateNormals(posed_, model_.triangles, normals_);
  const int k = options_.supersample;
  ShadeAndProject(posed_, normals_, model_.colors, camera_, kFaceLighting, options_.width * k, options_.height * k, screen_);
}

std::optional<std::array<double, 2>> Renderer::ProjectToPixels(Vec3f p) const {
  const Camera& cam = camera_;
  const Vec3f forward = Normalized(cam.target - cam.eye);
  const Vec3f right = Normalized(Cross(forward, cam.up));
  const Vec3f up = Cross(right, forward);
  const double w = options_.width, h = options_.height;
  const double focal = 0.5 * h / std::tan(cam.fov_y_degrees * 0.5 * 3.14159265358979323846 / 180.0);
  const Vec3f rel = p - cam.eye;
  const double zc = Dot(rel, forward);
  if (!(zc > 1e-3)) return std::nullopt;
  return std::array<double, 2>{0.5 * w + Dot(rel, right) * focal / zc, 0.5 * h - Dot(rel, up) * focal / zc};
}

void Renderer::Rasterize(Image& target) {
  raster_.Begin(target, background_);
  for (const auto& t : model_.triangles) raster_.Draw(screen_[t[0]], screen_[t[1]], screen_[t[2]]);
}

}  // namespace fba::render
