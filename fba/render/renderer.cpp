#include "fba/render/renderer.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace fba::render {
namespace {

// Light from the viewer's upper left (the face's right is the viewer's left, -x).
constexpr Vec3f kLightDir{-0.42f, 0.52f, 0.74f};
constexpr float kAmbient = 0.34f, kDiffuse = 0.78f;

Vec3f Normalized(Vec3f v) {
  const float len = Length(v);
  return len > 0 ? v * (1.0f / len) : Vec3f{0, 0, 1};
}

Image Background(int width, int height, Rgb8 top, Rgb8 bottom) {
  Image img(width, height);
  for (int y = 0; y < height; ++y) {
    const float k = height > 1 ? static_cast<float>(y) / static_cast<float>(height - 1) : 0.0f;
    const Rgb8 c{static_cast<uint8_t>(std::lround(top.r + (bottom.r - top.r) * k)),
                 static_cast<uint8_t>(std::lround(top.g + (bottom.g - top.g) * k)),
                 static_cast<uint8_t>(std::lround(top.b + (bottom.b - top.b) * k))};
    for (int x = 0; x < width; ++x) img.put(x, y, c);
  }
  return img;
}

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
  background_ = Background(options_.width * k, options_.height * k, options_.background_top, options_.background_bottom);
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
  if (out.width != options_.width || out.height != options_.height) out = Image(options_.width, options_.height);
  const int iw = internal_.width, n = k * k;
  for (int y = 0; y < out.height; ++y)
    for (int x = 0; x < out.width; ++x)
      for (int ch = 0; ch < 3; ++ch) {
        int sum = 0;
        for (int dy = 0; dy < k; ++dy)
          for (int dx = 0; dx < k; ++dx)
            sum += internal_.rgb[(static_cast<size_t>(y * k + dy) * static_cast<size_t>(iw) + static_cast<size_t>(x * k + dx)) * 3 + static_cast<size_t>(ch)];
        out.rgb[out.index(x, y) + static_cast<size_t>(ch)] = static_cast<uint8_t>((sum + n / 2) / n);
      }
}

void Renderer::Shade() {
  const size_t n = posed_.size();
  normals_.assign(n, Vec3f{});
  for (const auto& t : model_.triangles) {
    const Vec3f p0 = posed_[t[0]], p1 = posed_[t[1]], p2 = posed_[t[2]];
    const Vec3f face = Cross(p1 - p0, p2 - p0);
    normals_[t[0]] += face;
    normals_[t[1]] += face;
    normals_[t[2]] += face;
  }
  const Vec3f light = Normalized(kLightDir);
  const Camera& cam = camera_;
  const Vec3f forward = Normalized(cam.target - cam.eye);
  const Vec3f right = Normalized(Cross(forward, cam.up));
  const Vec3f up = Cross(right, forward);
  const int k = options_.supersample;
  const float w = static_cast<float>(options_.width * k), h = static_cast<float>(options_.height * k);
  const float focal = static_cast<float>(0.5 * h / std::tan(cam.fov_y_degrees * 0.5 * 3.14159265358979323846 / 180.0));
  constexpr float kNear = 1e-3f, kLimit = 1e6f;
  screen_.resize(n);
  for (size_t i = 0; i < n; ++i) {
    const Vec3f rel = posed_[i] - cam.eye;
    const float zc = Dot(rel, forward);
    ScreenVertex& s = screen_[i];
    s.visible = zc > kNear;
    if (!s.visible) continue;
    s.inv_depth = 1.0f / zc;
    s.x = 0.5f * w + Dot(rel, right) * focal * s.inv_depth;
    s.y = 0.5f * h - Dot(rel, up) * focal * s.inv_depth;
    s.visible = std::fabs(s.x) < kLimit && std::fabs(s.y) < kLimit;
    Snap(s);
    const float lit = kAmbient + kDiffuse * std::max(0.0f, Dot(Normalized(normals_[i]), light));
    const ColorF c = model_.colors[i];
    s.r = 255.0f * c.r * lit;
    s.g = 255.0f * c.g * lit;
    s.b = 255.0f * c.b * lit;
  }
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
