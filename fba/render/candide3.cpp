// Candide-3 (.wfm) reader. The file lists vertices, triangles, animation units (11 FACS-based
// AUVs, then MPEG-4 FAP units named "# FAP 3 open_jaw", "# FAP10 raise_b_lip_lm", ...), shape
// units and shape parameters. Each FAP unit is a list of "vertex dx dy dz" rows: the vertex's
// displacement per FAP unit. The FAPU of each FAP comes from fap_table.h (the file's unit
// comment is not trusted: it calls FAP 15 MNS where MPEG-4 says MW).
#include <algorithm>
#include <charconv>
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "fba/file_io.h"
#include "fba/render/face_model.h"

namespace fba::render {
namespace {

// Candide's vertex 6 is the point under the nose where it meets the upper lip (MPEG-4 9.15);
// no FAP moves it, so the loader names it (Ahlberg, CANDIDE-3, LiTH-ISY-R-2326, vertex list).
constexpr uint32_t kCandideNoseBase = 6;
// Eyeball FAPs 23..26 are rows of unit vectors in the file; a rotation of a radians moves the
// pupil by about a * r, r being the eyeball radius, taken as 0.19 ES0 (12 mm eyeball radius
// over a 63 mm pupil distance).
constexpr double kEyeRadiusInEs0 = 0.19;

constexpr ColorF kSkin{0.88f, 0.66f, 0.54f};
constexpr ColorF kLip{0.74f, 0.30f, 0.32f};
constexpr ColorF kBrow{0.30f, 0.20f, 0.14f};
constexpr ColorF kPupil{0.10f, 0.12f, 0.16f};

struct Line {
  int number;
  std::string_view text;
};

class WfmReader {
 public:
  WfmReader(std::string_view text, std::string source) : source_(std::move(source)) {
    int number = 0;
    size_t pos = 0;
    while (pos <= text.size()) {
      size_t end = text.find('\n', pos);
      if (end == std::string_view::npos) end = text.size();
      std::string_view line = text.substr(pos, end - pos);
      ++number;
      while (!line.empty() && (line.back() == '\r' || line.back() == ' ' || line.back() == '\t')) line.remove_suffix(1);
      while (!line.empty() && (line.front() == ' ' || line.front() == '\t')) line.remove_prefix(1);
      if (!line.empty()) lines_.push_back({number, line});
      if (end == text.size()) break;
      pos = end + 1;
    }
  }

  Status Error(const std::string& what) const {
    const int line = next_ < lines_.size() ? lines_[next_].number : (lines_.empty() ? 1 : lines_.back().number);
    return ParseError(source_ + ":" + std::to_string(line) + ": " + what);
  }
  bool done() const { return next_ >= lines_.size(); }
  const Line& peek() const { return lines_[next_]; }
  void skip() { ++next_; }
  bool peek_comment() const { return !done() && peek().text.front() == '#'; }

  // Skips to the line after the section header "# NAME:"; false if it does not exist.
  bool Seek(std::string_view header) {
    for (size_t i = 0; i < lines_.size(); ++i) {
      std::string_view t = lines_[i].text;
      if (!t.starts_with("#")) continue;
      t.remove_prefix(1);
      while (!t.empty() && t.front() == ' ') t.remove_prefix(1);
      if (t.starts_with(header)) {
        next_ = i + 1;
        return true;
      }
    }
    return false;
  }

  Result<std::vector<double>> Numbers(size_t count, const char* what) {
    if (done()) return Error(std::string("expected ") + what + ", found end of file");
    const Line& line = peek();
    std::vector<double> out;
    std::string_view rest = line.text;
    while (!rest.empty()) {
      const size_t sp = rest.find_first_of(" \t");
      const std::string_view tok = rest.substr(0, sp);
      double v = 0;
      auto [ptr, ec] = std::from_chars(tok.data(), tok.data() + tok.size(), v);
      if (ec != std::errc() || ptr != tok.data() + tok.size())
        return Error(std::string("expected ") + what + ", found '" + std::string(line.text) + "'");
      out.push_back(v);
      if (sp == std::string_view::npos) break;
      rest = rest.substr(sp);
      while (!rest.empty() && (rest.front() == ' ' || rest.front() == '\t')) rest.remove_prefix(1);
    }
    if (out.size() != count)
      return Error(std::string("expected ") + what + " (" + std::to_string(count) + " numbers), found '" +
                   std::string(line.text) + "'");
    skip();
    return out;
  }

  Result<int> Count(const char* what, int max) {
    FBA_ASSIGN_OR_RETURN(std::vector<double> v, Numbers(1, what));
    if (v[0] < 0 || v[0] > max || v[0] != std::floor(v[0]))
      return ParseError(source_ + ":" + std::to_string(lines_[next_ - 1].number) + ": " + what + " " +
                        std::to_string(v[0]) + " is not an integer in 0.." + std::to_string(max));
    return static_cast<int>(v[0]);
  }

  const std::string& source() const { return source_; }

 private:
  std::string source_;
  std::vector<Line> lines_;
  size_t next_ = 0;
};

struct Unit {
  std::string name;  // the comment line that names it, without "# "
  std::vector<std::pair<uint32_t, Vec3f>> rows;
};

Result<std::vector<Unit>> ReadUnits(WfmReader& in, int count, size_t vertices, const char* what) {
  std::vector<Unit> units;
  for (int u = 0; u < count; ++u) {
    Unit unit;
    while (in.peek_comment()) {
      std::string_view c = in.peek().text.substr(1);
      while (!c.empty() && c.front() == ' ') c.remove_prefix(1);
      if (unit.name.empty()) unit.name = std::string(c);
      in.skip();
    }
    FBA_ASSIGN_OR_RETURN(int rows, in.Count(what, static_cast<int>(vertices)));
    for (int r = 0; r < rows; ++r) {
      FBA_ASSIGN_OR_RETURN(std::vector<double> v, in.Numbers(4, "a unit row 'vertex dx dy dz'"));
      if (v[0] < 0 || v[0] >= static_cast<double>(vertices) || v[0] != std::floor(v[0]))
        return in.Error("unit '" + unit.name + "' names vertex " + std::to_string(v[0]) + " of " +
                        std::to_string(vertices));
      unit.rows.push_back({static_cast<uint32_t>(v[0]),
                           {static_cast<float>(v[1]), static_cast<float>(v[2]), static_cast<float>(v[3])}});
    }
    units.push_back(std::move(unit));
  }
  return units;
}

// "FAP 3 open_jaw" / "FAP10 raise_b_lip_lm" -> 3 / 10.
std::optional<int> FapNumberOfUnit(std::string_view name) {
  if (!name.starts_with("FAP")) return std::nullopt;
  name.remove_prefix(3);
  while (!name.empty() && name.front() == ' ') name.remove_prefix(1);
  int n = 0;
  auto [ptr, ec] = std::from_chars(name.data(), name.data() + name.size(), n);
  if (ec != std::errc() || n < kFirstLowLevelFap || n > kNumFaps) return std::nullopt;
  return n;
}

// Candide's face list mixes windings. Make each connected piece consistent (neighbours traverse
// their shared edge in opposite directions), then turn each piece to face +z, where the mask
// looks.
void OrientTriangles(FaceModel& model) {
  auto& tris = model.triangles;
  std::map<std::pair<uint32_t, uint32_t>, std::vector<size_t>> by_edge;
  for (size_t i = 0; i < tris.size(); ++i)
    for (int k = 0; k < 3; ++k) {
      const uint32_t a = tris[i][k], b = tris[i][(k + 1) % 3];
      by_edge[{std::min(a, b), std::max(a, b)}].push_back(i);
    }
  auto has_directed = [&](size_t t, uint32_t a, uint32_t b) {
    for (int k = 0; k < 3; ++k)
      if (tris[t][k] == a && tris[t][(k + 1) % 3] == b) return true;
    return false;
  };
  std::vector<int> piece(tris.size(), -1);
  int pieces = 0;
  for (size_t seed = 0; seed < tris.size(); ++seed) {
    if (piece[seed] >= 0) continue;
    std::vector<size_t> stack{seed}, members;
    piece[seed] = pieces;
    while (!stack.empty()) {
      const size_t t = stack.back();
      stack.pop_back();
      members.push_back(t);
      for (int k = 0; k < 3; ++k) {
        const uint32_t a = tris[t][k], b = tris[t][(k + 1) % 3];
        for (size_t n : by_edge[{std::min(a, b), std::max(a, b)}]) {
          if (piece[n] >= 0) continue;
          if (has_directed(n, a, b)) std::swap(tris[n][1], tris[n][2]);  // same direction: flip it
          piece[n] = pieces;
          stack.push_back(n);
        }
      }
    }
    double facing = 0;
    for (size_t t : members) {
      const auto& p = model.positions;
      facing += Cross(p[tris[t][1]] - p[tris[t][0]], p[tris[t][2]] - p[tris[t][0]]).z;
    }
    if (facing < 0)
      for (size_t t : members) std::swap(tris[t][1], tris[t][2]);
    ++pieces;
  }
}

}  // namespace

Result<FaceModel> ParseCandide3(std::string_view text, const std::string& source_name) {
  WfmReader in(text, source_name);
  FaceModel model;
  model.name = "candide3";
  if (!in.Seek("VERTEX LIST")) return ParseError(source_name + ":1: expected a '# VERTEX LIST:' section");
  FBA_ASSIGN_OR_RETURN(int nv, in.Count("the vertex count", 1 << 20));
  for (int i = 0; i < nv; ++i) {
    FBA_ASSIGN_OR_RETURN(std::vector<double> v, in.Numbers(3, "a vertex 'x y z'"));
    model.positions.push_back({static_cast<float>(v[0]), static_cast<float>(v[1]), static_cast<float>(v[2])});
  }
  const size_t n = model.positions.size();
  if (!in.Seek("FACE LIST")) return in.Error("expected a '# FACE LIST:' section");
  FBA_ASSIGN_OR_RETURN(int nf, in.Count("the face count", 1 << 21));
  for (int i = 0; i < nf; ++i) {
    FBA_ASSIGN_OR_RETURN(std::vector<double> v, in.Numbers(3, "a face 'a b c'"));
    std::array<uint32_t, 3> t{};
    for (int k = 0; k < 3; ++k) {
      if (v[k] < 0 || v[k] >= static_cast<double>(n) || v[k] != std::floor(v[k]))
        return ParseError(source_name + ": face " + std::to_string(i) + " names vertex " + std::to_string(v[k]) +
                          " of " + std::to_string(n));
      t[k] = static_cast<uint32_t>(v[k]);
    }
    model.triangles.push_back(t);
  }
  if (!in.Seek("ANIMATION UNITS LIST")) return in.Error("expected a '# ANIMATION UNITS LIST:' section");
  FBA_ASSIGN_OR_RETURN(int na, in.Count("the animation unit count", 4096));
  FBA_ASSIGN_OR_RETURN(std::vector<Unit> units, ReadUnits(in, na, n, "an animation unit's row count"));
  if (in.Seek("SHAPE UNITS LIST")) {
    FBA_ASSIGN_OR_RETURN(int ns, in.Count("the shape unit count", 4096));
    FBA_ASSIGN_OR_RETURN(std::vector<Unit> shapes, ReadUnits(in, ns, n, "a shape unit's row count"));
    if (in.Seek("SHAPE PARAMETERS")) {
      FBA_ASSIGN_OR_RETURN(int np, in.Count("the shape parameter count", ns));
      for (int i = 0; i < np; ++i) {
        FBA_ASSIGN_OR_RETURN(std::vector<double> v, in.Numbers(2, "a shape parameter 'unit value'"));
        if (v[0] < 0 || v[0] >= ns || v[0] != std::floor(v[0])) return in.Error("shape parameter names no shape unit");
        for (const auto& [vertex, d] : shapes[static_cast<size_t>(v[0])].rows)
          model.positions[vertex] += d * static_cast<float>(v[1]);
      }
    }
  }

  OrientTriangles(model);

  // Feature points: the vertex a FAP unit moves the most (first listed on ties); for the
  // eyeball FAPs, the centre of the pupil's vertices.
  std::map<int, const Unit*> fap_units;
  for (const Unit& u : units)
    if (auto fap = FapNumberOfUnit(u.name)) fap_units.emplace(*fap, &u);
  for (const auto& [fap, unit] : fap_units) {
    const FapInfo& info = Fap(fap);
    if (!info.feature_point.valid() || unit->rows.empty() || model.feature_points.get(info.feature_point)) continue;
    if (info.motion == FapMotion::kRotateYaw || info.motion == FapMotion::kRotatePitch || info.motion == FapMotion::kScale ||
        fap == 27 || fap == 28) {
      Vec3f sum;
      for (const auto& row : unit->rows) sum += model.positions[row.first];
      sum = sum * (1.0f / static_cast<float>(unit->rows.size()));
      model.feature_points.set(info.feature_point, {sum.x, sum.y, sum.z});
      continue;
    }
    const auto* best = &unit->rows.front();
    for (const auto& row : unit->rows)
      if (Length(row.second) > Length(best->second) + 1e-6f) best = &row;
    model.feature_vertices.push_back({info.feature_point, best->first});
    const Vec3f p = model.positions[best->first];
    model.feature_points.set(info.feature_point, {p.x, p.y, p.z});
  }
  if (n <= kCandideNoseBase) return ParseError(source_name + ": too few vertices for Candide-3");
  model.feature_vertices.push_back({{9, 15}, kCandideNoseBase});
  {
    const Vec3f p = model.positions[kCandideNoseBase];
    model.feature_points.set({9, 15}, {p.x, p.y, p.z});
  }
  auto units_or = ComputeFapUnits(model.feature_points);
  if (!units_or.ok())
    return ParseError(source_name + ": FAP units need the FAP 4, 6, 7, 19, 21, 23, 24, 53 and 54 units (" +
                      units_or.status().message() + ")");
  model.units = *units_or;

  // Colours: lips, brows and pupils from the units that move them.
  model.colors.assign(n, kSkin);
  model.parts.assign(n, Part::kSkin);
  for (const auto& [fap, unit] : fap_units) {
    const int group = Fap(fap).group;
    for (const auto& row : unit->rows) {
      if ((group == 2 && fap != 3 && fap != 14 && fap != 15 && fap != 18) || group == 8) model.colors[row.first] = kLip;
      if (group == 4) model.colors[row.first] = kBrow;
      if (fap >= 23 && fap <= 30) {
        model.colors[row.first] = kPupil;
        model.parts[row.first] = fap % 2 == 1 ? Part::kLeftEyeball : Part::kRightEyeball;
      }
    }
  }

  // Rig: each row is a displacement per FAP unit.
  const double eye_radius = kEyeRadiusInEs0 * model.units.es * 1024.0;
  for (const auto& [fap, unit] : fap_units) {
    const FapInfo& info = Fap(fap);
    const double scale = info.unit == FapUnit::kAU ? FapUnits::kAngleUnit * eye_radius : model.units.of(info.unit);
    for (const auto& [vertex, d] : unit->rows)
      if (d.x != 0 || d.y != 0 || d.z != 0)
        model.influences[static_cast<size_t>(fap - 1)].push_back({vertex, d * static_cast<float>(scale)});
  }
  // Head rotation about the top of the spine: below the chin, at the back of the mask.
  float min_y = model.positions.front().y, min_z = model.positions.front().z;
  for (const Vec3f& p : model.positions) {
    min_y = std::min(min_y, p.y);
    min_z = std::min(min_z, p.z);
  }
  model.head_pivot = {0, min_y, min_z};
  model.feature_points.set({7, 1}, {0, min_y, min_z});
  for (uint32_t v = 0; v < n; ++v) model.head.push_back({v, 1.0f});
  FBA_RETURN_IF_ERROR(ValidateModel(model));
  return model;
}

Result<FaceModel> LoadCandide3(const std::string& path) {
  FBA_ASSIGN_OR_RETURN(std::string text, ReadWholeFile(path, 64u << 20));
  return ParseCandide3(text, path);
}

}  // namespace fba::render
