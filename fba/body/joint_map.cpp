#include "fba/body/joint_map.h"

#include <algorithm>
#include <charconv>
#include <cctype>
#include <cmath>

#include "fba/file_io.h"
#include "fba/text_lines.h"

namespace fba::body {
namespace {

// The CMU skeleton (cmuconvert-max BVH: ROOT Hips, LHipJoint, ..., RThumb). Measured on
// 131_01.bvh: the knees and the toes hinge about (0.940, +-0.342, 0), i.e. x turned 20 deg about
// z (the CMU femur axis: thighs and shins also point 20 deg out at rest); the elbows about
// (-0.866, 0, +-0.5), x turned 30 deg about y. Hence frame=z+-20 on the legs and frame=y+-30 on
// the arms (hands and thumbs continue the forearm). LHipJoint, RHipJoint, LeftCollar,
// RightCollar, lhand and rhand never move.
constexpr std::string_view kCmuMap = R"(# fba joint map "cmu": the CMU motion capture skeleton as converted for 3ds Max
# (ROOT Hips ... RThumb, Z Y X rotation channels), e.g. ../shared/corpus/bvh/131_01.bvh.
# BVH joint   humanoid joint(s)                     rest frame of the BVH bone
Hips          HumanoidRoot
LHipJoint     -
LeftHip       l_hip                                 frame=z20
LeftKnee      l_knee
LeftAnkle     l_ankle>l_subtalar                    frame=z20
LeftToe       l_metatarsal
RHipJoint     -
RightHip      r_hip                                 frame=z-20
RightKnee     r_knee
RightAnkle    r_ankle>r_subtalar                    frame=z-20
RightToe      r_metatarsal
lowerback     vl5
Chest         vl1
Chest2        vt6
lowerneck     vc7
Neck          vc4
Head          skullbase
LeftCollar    l_sternoclavicular
LeftShoulder  l_shoulder                            frame=y30
LeftElbow     l_elbow
LeftWrist     l_wrist                               frame=y30
lhand         -
LFingers      l_index1+l_middle1+l_ring1+l_pinky1   frame=y30
LThumb        l_thumb1                              frame=y30
RightCollar   r_sternoclavicular
RightShoulder r_shoulder                            frame=y-30
RightElbow    r_elbow
RightWrist    r_wrist                               frame=y-30
rhand         -
RFingers      r_index1+r_middle1+r_ring1+r_pinky1   frame=y-30
RThumb        r_thumb1                              frame=y-30
)";

// "z20", "y-30", "z20y-30.5": axis letters each followed by a signed number of degrees.
bool ParseFrame(std::string_view text, Eigen::Matrix3d& frame) {
  frame = Eigen::Matrix3d::Identity();
  if (text.empty()) return false;
  size_t i = 0;
  while (i < text.size()) {
    const char a = static_cast<char>(std::tolower(static_cast<unsigned char>(text[i])));
    if (a != 'x' && a != 'y' && a != 'z') return false;
    size_t j = ++i;
    while (j < text.size() && std::string_view("+-.0123456789eE").find(text[j]) != std::string_view::npos &&
           !(j > i && (text[j] == '+' || text[j] == '-') && text[j - 1] != 'e' && text[j - 1] != 'E'))
      ++j;
    double degrees = 0;
    if (!text::ParseDouble(text.substr(i, j - i), degrees) || std::fabs(degrees) > 360) return false;
    frame = frame * AxisRotation(static_cast<Axis>(a - 'x'), Radians(degrees));
    i = j;
  }
  return true;
}

bool IsAncestor(const Humanoid& h, int ancestor, int joint) {
  for (int j = h.joint(joint).parent; j >= 0; j = h.joint(j).parent)
    if (j == ancestor) return true;
  return false;
}

std::vector<std::string_view> Split(std::string_view s, char sep) {
  std::vector<std::string_view> out;
  size_t start = 0;
  for (size_t i = 0; i <= s.size(); ++i)
    if (i == s.size() || s[i] == sep) {
      out.push_back(s.substr(start, i - start));
      start = i + 1;
    }
  return out;
}

}  // namespace

const JointMapEntry* JointMap::Find(std::string_view bvh_joint) const {
  for (const JointMapEntry& e : entries)
    if (e.bvh == bvh_joint) return &e;
  return nullptr;
}

Result<JointMap> ParseJointMap(std::string_view text, const std::string& source_name, const Humanoid& humanoid) {
  std::vector<std::string> warnings;
  text::Diagnostics diag(source_name, warnings);
  if (text.substr(0, text::kUtf8Bom.size()) == text::kUtf8Bom) text.remove_prefix(text::kUtf8Bom.size());
  JointMap map;
  map.name = source_name;
  std::vector<int> driven_by(static_cast<size_t>(humanoid.size()), 0);
  text::Lines lines(text);
  std::string_view line;
  int64_t number = 0;
  while (lines.Next(line, number)) {
    text::Tokens tokens(line);
    std::string_view bvh, target, option;
    tokens.Next(bvh);
    if (!tokens.Next(target)) return diag.Error(number, "expected 'BVH_JOINT TARGET', found only " + text::Quote(bvh));
    JointMapEntry e;
    e.bvh = std::string(bvh);
    e.line = number;
    if (map.Find(e.bvh)) return diag.Error(number, "expected each BVH joint once, found " + text::Quote(bvh) + " again");
    while (tokens.Next(option)) {
      if (option.substr(0, 6) != "frame=" || !ParseFrame(option.substr(6), e.frame))
        return diag.Error(number, "expected 'frame=' and axis rotations in degrees such as z20 or y-30 after the target, found " +
                                      text::Quote(option));
      e.frame_text = std::string(option.substr(6));
    }
    if (target != "-") {
      const bool chain = target.find('>') != std::string_view::npos;
      if (chain && target.find('+') != std::string_view::npos)
        return diag.Error(number, "expected a chain (a>b) or copies (a+b), found both in " + text::Quote(target));
      e.chain = chain;
      for (std::string_view name : Split(target, chain ? '>' : '+')) {
        const auto joint = humanoid.Find(name);
        if (!joint) return diag.Error(number, "expected a humanoid joint name (e.g. l_knee), found " + text::Quote(name));
        if (driven_by[static_cast<size_t>(*joint)])
          return diag.Error(number, "expected each humanoid joint driven once, found " + text::Quote(name) +
                                        " already driven on line " + std::to_string(driven_by[static_cast<size_t>(*joint)]));
        driven_by[static_cast<size_t>(*joint)] = static_cast<int>(number);
        e.targets.push_back(*joint);
      }
      if (chain) {
        size_t dofs = 0;
        std::vector<Axis> axes;
        for (size_t i = 0; i < e.targets.size(); ++i) {
          const Joint& j = humanoid.joint(e.targets[i]);
          if (i > 0 && !IsAncestor(humanoid, e.targets[i - 1], e.targets[i]))
            return diag.Error(number, "expected each joint of a chain below the previous one, found " + text::Quote(j.name) +
                                          " not below " + text::Quote(humanoid.joint(e.targets[i - 1]).name));
          if (!j.frame.isApprox(humanoid.joint(e.targets[0]).frame))
            return diag.Error(number, "expected the joints of a chain to share one rotation frame, found " + text::Quote(target));
          for (const Dof& d : j.dofs) {
            if (std::find(axes.begin(), axes.end(), d.axis) != axes.end())
              return diag.Error(number, "expected a chain whose dofs turn about distinct axes, found " + text::Quote(target) +
                                            " turning twice about " + std::string(1, AxisLetter(d.axis)));
            axes.push_back(d.axis);
          }
          dofs += j.dofs.size();
        }
        if (dofs > 3) return diag.Error(number, "expected a chain of at most 3 dofs, found " + std::to_string(dofs));
      } else {
        for (int a : e.targets)
          for (int b : e.targets)
            if (IsAncestor(humanoid, a, b))
              return diag.Error(number, "expected copies of which none is below another, found " +
                                            text::Quote(humanoid.joint(b).name) + " below " + text::Quote(humanoid.joint(a).name));
      }
    }
    map.entries.push_back(std::move(e));
  }
  if (map.entries.empty()) return diag.Error(lines.physical_lines(), "expected at least one 'BVH_JOINT TARGET' line, found none");
  return map;
}

Result<JointMap> LoadJointMap(const std::string& path, const Humanoid& humanoid) {
  FBA_ASSIGN_OR_RETURN(const std::string text, ReadWholeFile(path));
  return ParseJointMap(text, path, humanoid);
}

std::vector<std::string_view> BuiltinJointMapNames() { return {"cmu", "hanim"}; }

std::optional<std::string> BuiltinJointMapText(std::string_view name) {
  if (name == "cmu") return std::string(kCmuMap);
  if (name == "hanim") {
    std::string text = "# fba joint map \"hanim\": every joint of the default humanoid by its own name\n";
    for (const Joint& j : Humanoid::Default().joints()) text += j.name + " " + j.name + "\n";
    return text;
  }
  return std::nullopt;
}

Result<JointMap> BuiltinJointMap(std::string_view name, const Humanoid& humanoid) {
  const auto text = BuiltinJointMapText(name);
  if (!text) return InvalidArgument("unknown joint map '" + std::string(name) + "': expected cmu, hanim or a file");
  FBA_ASSIGN_OR_RETURN(JointMap map, ParseJointMap(*text, std::string(name), humanoid));
  map.name = std::string(name);
  return map;
}

}  // namespace fba::body
