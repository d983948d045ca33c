#include "fba/render/face_model.h"

#include <filesystem>

#include "fba/render/image.h"

namespace fba::render {

Status ValidateModel(const FaceModel& model) {
  const size_t n = model.positions.size();
  const std::string who = "model '" + model.name + "'";
  if (n == 0 || model.triangles.empty()) return InvalidArgument(who + ": no vertices or no triangles");
  if (model.colors.size() != n || model.parts.size() != n)
    return InvalidArgument(who + ": colour and part arrays must have one entry per vertex");
  for (size_t i = 0; i < model.triangles.size(); ++i)
    for (uint32_t v : model.triangles[i])
      if (v >= n) return InvalidArgument(who + ": triangle " + std::to_string(i) + " uses vertex " + std::to_string(v) +
                                         " of " + std::to_string(n));
  for (const auto& list : model.influences)
    for (const VertexInfluence& inf : list)
      if (inf.vertex >= n) return InvalidArgument(who + ": FAP influence on missing vertex " + std::to_string(inf.vertex));
  auto check_weighted = [&](const std::vector<WeightedVertex>& list, const char* what) -> Status {
    for (const WeightedVertex& w : list)
      if (w.vertex >= n) return InvalidArgument(who + ": " + what + " uses missing vertex " + std::to_string(w.vertex));
    return Status::Ok();
  };
  FBA_RETURN_IF_ERROR(check_weighted(model.head, "head rotation"));
  if (model.jaw) FBA_RETURN_IF_ERROR(check_weighted(model.jaw->vertices, "jaw"));
  for (const auto& eye : model.eyes) {
    if (!eye) continue;
    for (uint32_t v : eye->eyeball)
      if (v >= n) return InvalidArgument(who + ": eyeball uses missing vertex " + std::to_string(v));
    for (uint32_t v : eye->lids)
      if (v >= n) return InvalidArgument(who + ": eyelid uses missing vertex " + std::to_string(v));
  }
  for (const auto& [id, v] : model.feature_vertices)
    if (v >= n) return InvalidArgument(who + ": feature point " + FeaturePointName(id) + " on missing vertex");
  auto units = ComputeFapUnits(model.feature_points);
  if (!units.ok()) return InvalidArgument(who + ": " + units.status().message());
  if (model.units.irisd <= 0 || model.units.es <= 0 || model.units.ens <= 0 || model.units.mns <= 0 ||
      model.units.mw <= 0)
    return InvalidArgument(who + ": FAP units are not set");
  return Status::Ok();
}

Result<FaceModel> LoadModel(const std::string& name_or_path) {
  if (name_or_path.empty() || name_or_path == "default") return DefaultFace();
  const std::string ext = std::filesystem::path(name_or_path).extension().string();
  if (ext == ".wfm") return LoadCandide3(name_or_path);
  return InvalidArgument("model '" + name_or_path + "': expected 'default' or a Candide-3 .wfm file");
}

uint64_t ImageHash(const Image& image) {
  uint64_t h = 1469598103934665603ull;
  auto mix = [&](uint8_t byte) {
    h ^= byte;
    h *= 1099511628211ull;
  };
  for (int shift = 0; shift < 32; shift += 8) mix(static_cast<uint8_t>(static_cast<uint32_t>(image.width) >> shift));
  for (int shift = 0; shift < 32; shift += 8) mix(static_cast<uint8_t>(static_cast<uint32_t>(image.height) >> shift));
  for (uint8_t b : image.rgb) mix(b);
  return h;
}

}  // namespace fba::render
