#include "fba/body/bvh.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <utility>

#include <Eigen/Geometry>

#include "fba/file_io.h"
#include "fba/text_lines.h"

namespace fba::body {
namespace {

constexpr size_t kMaxJoints = 4096;  // the largest skeletons seen have a few hundred
constexpr double kMinFrameTime = 1e-5, kMaxFrameTime = 60.0;

constexpr std::array<std::string_view, 6> kChannelNames = {"Xposition", "Yposition", "Zposition",
                                                            "Xrotation", "Yrotation", "Zrotation"};

bool EqualsIgnoreCase(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i)
    if (std::tolower(static_cast<unsigned char>(a[i])) != std::tolower(static_cast<unsigned char>(b[i]))) return false;
  return true;
}

std::optional<BvhChannel> ChannelByName(std::string_view name) {
  for (size_t i = 0; i < kChannelNames.size(); ++i)
    if (EqualsIgnoreCase(name, kChannelNames[i])) return static_cast<BvhChannel>(i);
  return std::nullopt;
}

// The hierarchy as a stream of tokens with their line numbers. Lines are kept whole so that a
// joint name may run to the end of its line.
class TokenStream {
 public:
  explicit TokenStream(std::string_view text) : lines_(text) {}

  // The next token (false at the end of the text).
  bool Next(std::string_view& token, int64_t& line) {
    while (!tokens_.Next(token)) {
      if (!NextLine()) return false;
    }
    line = line_number_;
    return true;
  }
  // The rest of the current line after the last token returned (trimmed).
  std::string_view RestOfLine() {
    std::string_view rest;
    std::string_view token;
    text::Tokens copy = tokens_;
    const char* begin = nullptr;
    const char* end = nullptr;
    while (copy.Next(token)) {
      if (!begin) begin = token.data();
      end = token.data() + token.size();
    }
    if (begin) rest = std::string_view(begin, static_cast<size_t>(end - begin));
    tokens_ = text::Tokens({});
    return rest;
  }
  // Whether the current line has more tokens.
  bool LineHasMore() const { return tokens_.CountRemaining() > 0; }
  // The next whole line (for motion data), skipping what is left of the current one only if
  // nothing is left.
  bool NextDataLine(std::string_view& line, int64_t& number) {
    if (LineHasMore()) {
      line = RestOfLine();
      number = line_number_;
      return true;
    }
    if (!NextLine()) return false;
    line = current_;
    number = line_number_;
    tokens_ = text::Tokens({});
    return true;
  }
  int64_t line() const { return line_number_; }
  int64_t physical_lines() const { return lines_.physical_lines(); }

 private:
  bool NextLine() {
    text::TextLine l;
    if (!lines_.NextWithComments(l)) return false;
    current_ = l.text;
    line_number_ = l.number;
    tokens_ = text::Tokens(current_);
    return true;
  }

  text::Lines lines_;
  text::Tokens tokens_{std::string_view{}};
  std::string_view current_;
  int64_t line_number_ = 0;
};

class Reader {
 public:
  Reader(std::string_view text, const BvhReadOptions& options, BvhReadResult& out)
      : stream_(text), diag_(options.source_name, out.warnings), out_(out) {}

  Status Read() {
    FBA_RETURN_IF_ERROR(Expect("HIERARCHY"));
    std::string_view token;
    int64_t line = 0;
    if (!stream_.Next(token, line)) return diag_.Error(stream_.line(), "expected ROOT, found the end of the file");
    if (token != "ROOT") return diag_.Error(line, "expected ROOT, found " + text::Quote(token));
    FBA_RETURN_IF_ERROR(ReadJoint(line, /*end_site=*/false));
    if (!stream_.Next(token, line)) return diag_.Error(stream_.line(), "expected MOTION, found the end of the file");
    if (token == "ROOT")
      return diag_.Error(line, "expected MOTION, found a second ROOT (files with several skeletons are not supported)");
    if (token == "}") return diag_.Error(line, "expected MOTION, found '}' (more closing than opening braces)");
    if (token != "MOTION") return diag_.Error(line, "expected MOTION, found " + text::Quote(token));
    out_.bvh.IndexChannels();
    if (out_.bvh.channel_count == 0) return diag_.Error(line, "expected CHANNELS in the hierarchy, found none: nothing moves");
    return ReadMotion();
  }

 private:
  Status Expect(std::string_view keyword) {
    std::string_view token;
    int64_t line = 0;
    if (!stream_.Next(token, line))
      return diag_.Error(stream_.line(), "expected " + std::string(keyword) + ", found the end of the file");
    if (token != keyword) return diag_.Error(line, "expected " + std::string(keyword) + ", found " + text::Quote(token));
    return Status::Ok();
  }

  Status ReadNumber(std::string_view what, double& value) {
    std::string_view token;
    int64_t line = 0;
    if (!stream_.Next(token, line)) return diag_.Error(stream_.line(), "expected " + std::string(what) + ", found the end of the file");
    if (!text::ParseDouble(token, value)) return diag_.Error(line, "expected " + std::string(what) + ", found " + text::Quote(token));
    return Status::Ok();
  }

  // Reads a joint's name (ROOT / JOINT) and block; the keyword has been read. Iterative over
  // the nesting (an explicit stack), so depth costs no native stack.
  Status ReadJoint(int64_t keyword_line, bool end_site) {
    struct Open {
      int joint;
      bool has_offset = false, has_channels = false;
    };
    std::vector<Open> stack;
    auto open = [&](int64_t line, bool site) -> Status {
      if (out_.bvh.joints.size() >= kMaxJoints)
        return diag_.Error(line, "expected at most " + std::to_string(kMaxJoints) + " joints, found more");
      BvhJoint j;
      j.end_site = site;
      j.line = line;
      j.parent = stack.empty() ? -1 : stack.back().joint;
      if (!site) {
        j.name = std::string(stream_.RestOfLine());
        bool brace_on_line = false;
        if (j.name.size() >= 1 && j.name.back() == '{') {
          j.name.pop_back();
          j.name = std::string(text::Trim(j.name));
          brace_on_line = true;
        }
        if (j.name.empty()) return diag_.Error(line, "expected a joint name after the keyword, found none");
        if (out_.bvh.Find(j.name)) return diag_.Error(line, "expected unique joint names, found " + text::Quote(j.name) + " again");
        out_.bvh.joints.push_back(std::move(j));
        stack.push_back({static_cast<int>(out_.bvh.joints.size()) - 1});
        if (brace_on_line) return Status::Ok();
      } else {
        // "End Site" (the keyword "End" has been read): "Site" follows, maybe a brace too.
        std::string_view token;
        int64_t l = 0;
        if (!stream_.Next(token, l) || !EqualsIgnoreCase(token, "Site"))
          return diag_.Error(l ? l : line, "expected 'Site' after 'End', found " + (l ? text::Quote(token) : std::string("the end of the file")));
        out_.bvh.joints.push_back(std::move(j));
        stack.push_back({static_cast<int>(out_.bvh.joints.size()) - 1});
      }
      std::string_view brace;
      int64_t l = 0;
      if (!stream_.Next(brace, l)) return diag_.Error(stream_.line(), "expected '{', found the end of the file");
      if (brace != "{") return diag_.Error(l, "expected '{', found " + text::Quote(brace));
      return Status::Ok();
    };
    FBA_RETURN_IF_ERROR(open(keyword_line, end_site));
    while (!stack.empty()) {
      std::string_view token;
      int64_t line = 0;
      if (!stream_.Next(token, line)) {
        const BvhJoint& j = out_.bvh.joints[static_cast<size_t>(stack.back().joint)];
        return diag_.Error(stream_.line(), "expected '}' closing " + Describe(j) + " (line " + std::to_string(j.line) +
                                               "), found the end of the file");
      }
      Open& top = stack.back();
      BvhJoint& joint = out_.bvh.joints[static_cast<size_t>(top.joint)];
      if (token == "OFFSET") {
        if (top.has_offset) return diag_.Error(line, "expected one OFFSET per joint, found a second in " + Describe(joint));
        top.has_offset = true;
        for (int k = 0; k < 3; ++k) FBA_RETURN_IF_ERROR(ReadNumber("an OFFSET coordinate", joint.offset[k]));
      } else if (token == "CHANNELS") {
        if (joint.end_site) return diag_.Error(line, "expected no CHANNELS in an End Site, found some");
        if (top.has_channels) return diag_.Error(line, "expected one CHANNELS per joint, found a second in " + Describe(joint));
        top.has_channels = true;
        FBA_RETURN_IF_ERROR(ReadChannels(line, joint));
      } else if (token == "JOINT" || token == "ROOT") {
        if (token == "ROOT") return diag_.Error(line, "expected JOINT inside a joint, found ROOT");
        if (joint.end_site) return diag_.Error(line, "expected only an OFFSET in an End Site, found JOINT");
        FBA_RETURN_IF_ERROR(open(line, false));
      } else if (EqualsIgnoreCase(token, "End")) {
        if (joint.end_site) return diag_.Error(line, "expected only an OFFSET in an End Site, found another End Site");
        FBA_RETURN_IF_ERROR(open(line, true));
      } else if (token == "}") {
        if (!top.has_offset) return diag_.Error(line, "expected an OFFSET in " + Describe(joint) + ", found none before '}'");
        stack.pop_back();
      } else if (token == "MOTION") {
        return diag_.Error(line, "expected '}' closing " + Describe(joint) + " (line " + std::to_string(joint.line) +
                                     "), found MOTION (more opening than closing braces)");
      } else if (token == "{") {
        return diag_.Error(line, "expected OFFSET, CHANNELS, JOINT, End Site or '}', found a second '{'");
      } else {
        return diag_.Error(line, "expected OFFSET, CHANNELS, JOINT, End Site or '}' in " + Describe(joint) + ", found " +
                                     text::Quote(token));
      }
    }
    return Status::Ok();
  }

  std::string Describe(const BvhJoint& j) const {
    if (!j.end_site) return "joint " + text::Quote(j.name);
    return "the End Site of " + (j.parent >= 0 ? text::Quote(out_.bvh.joints[static_cast<size_t>(j.parent)].name) : std::string("?"));
  }

  Status ReadChannels(int64_t line, BvhJoint& joint) {
    std::string_view token;
    int64_t l = 0;
    if (!stream_.Next(token, l)) return diag_.Error(line, "expected a channel count after CHANNELS, found the end of the file");
    int64_t count = 0;
    bool out_of_range = false;
    if (!text::ParseInt64(token, count, out_of_range) || out_of_range || count < 0 || count > 6)
      return diag_.Error(l, "expected a channel count 0..6 after CHANNELS, found " + text::Quote(token));
    for (int64_t i = 0; i < count; ++i) {
      if (!stream_.Next(token, l))
        return diag_.Error(stream_.line(), "expected " + std::to_string(count) + " channel names after 'CHANNELS " +
                                               std::to_string(count) + "', found " + std::to_string(i));
      const auto channel = ChannelByName(token);
      if (!channel)
        return diag_.Error(l, "expected " + std::to_string(count) + " channel names after 'CHANNELS " + std::to_string(count) +
                                  "', found " + std::to_string(i) + " and then " + text::Quote(token));
      if (std::find(joint.channels.begin(), joint.channels.end(), *channel) != joint.channels.end())
        return diag_.Error(l, "expected each channel once per joint, found " + text::Quote(token) + " twice in " + Describe(joint));
      joint.channels.push_back(*channel);
    }
    // A channel name right after the list means the count is too small.
    if (stream_.LineHasMore()) {
      text::Tokens rest(stream_.RestOfLine());
      std::string_view extra;
      if (rest.Next(extra) && ChannelByName(extra))
        return diag_.Error(l, "expected " + std::to_string(count) + " channel names after 'CHANNELS " + std::to_string(count) +
                                  "', found more (" + text::Quote(extra) + ")");
      return diag_.Error(l, "expected the end of the CHANNELS line, found " + text::Quote(extra));
    }
    return Status::Ok();
  }

  Status ReadMotion() {
    std::string_view token;
    int64_t line = 0;
    if (!stream_.Next(token, line)) return diag_.Error(stream_.line(), "expected 'Frames:', found the end of the file");
    if (!EqualsIgnoreCase(token, "Frames:")) return diag_.Error(line, "expected 'Frames:', found " + text::Quote(token));
    const int64_t frames_line = line;
    if (!stream_.Next(token, line)) return diag_.Error(stream_.line(), "expected a frame count, found the end of the file");
    int64_t declared = 0;
    bool out_of_range = false;
    if (!text::ParseInt64(token, declared, out_of_range) || out_of_range || declared < 0 || declared > text::kMaxDeclaredFrames)
      return diag_.Error(line, "expected a frame count 0.." + std::to_string(text::kMaxDeclaredFrames) + " after 'Frames:', found " +
                                   text::Quote(token));
    out_.declared_frames = declared;
    if (!stream_.Next(token, line) || !EqualsIgnoreCase(token, "Frame"))
      return diag_.Error(line ? line : stream_.line(), "expected 'Frame Time:', found " + (line ? text::Quote(token) : std::string("the end of the file")));
    if (!stream_.Next(token, line) || !EqualsIgnoreCase(token, "Time:"))
      return diag_.Error(line, "expected 'Frame Time:', found 'Frame' " + text::Quote(token));
    double frame_time = 0;
    if (!stream_.Next(token, line)) return diag_.Error(stream_.line(), "expected a frame time, found the end of the file");
    if (!text::ParseDouble(token, frame_time) || !(frame_time >= kMinFrameTime && frame_time <= kMaxFrameTime))
      return diag_.Error(line, "expected a frame time in seconds between 0.00001 and 60, found " + text::Quote(token));
    out_.bvh.frame_time = frame_time;

    const int channels = out_.bvh.channel_count;
    std::string_view data;
    int64_t number = 0;
    int64_t present = 0;
    while (stream_.NextDataLine(data, number)) {
      text::Tokens tokens(data);
      int values = 0;
      std::string_view v;
      const size_t start = out_.bvh.motion.size();
      while (tokens.Next(v)) {
        double x = 0;
        if (!text::ParseDouble(v, x))
          return diag_.Error(number, "expected a number (value " + std::to_string(values + 1) + " of frame " +
                                         std::to_string(present) + "), found " + text::Quote(v));
        if (values >= channels)
          return diag_.Error(number, "expected " + std::to_string(channels) + " values for frame " + std::to_string(present) +
                                         " (one per channel), found " + std::to_string(values + 1 + tokens.CountRemaining()));
        out_.bvh.motion.push_back(x);
        ++values;
      }
      if (values < channels) {
        out_.bvh.motion.resize(start);
        return diag_.Error(number, "expected " + std::to_string(channels) + " values for frame " + std::to_string(present) +
                                       " (one per channel), found " + std::to_string(values));
      }
      ++present;
    }
    if (present < declared)
      return diag_.Error(stream_.physical_lines(), "expected " + std::to_string(declared) + " frames ('Frames:' on line " +
                                                       std::to_string(frames_line) + "), found " + std::to_string(present));
    if (present > declared)
      diag_.Warn(frames_line, "'Frames:' declares " + std::to_string(declared) + " frames, the file has " +
                                  std::to_string(present) + "; keeping the " + std::to_string(present) + " present");
    return Status::Ok();
  }

  TokenStream stream_;
  text::Diagnostics diag_;
  BvhReadResult& out_;
};

void AppendFixed(std::string& out, double v) {
  if (std::fabs(v) < 5e-7) v = 0;  // no "-0.000000"
  std::array<char, 64> buf{};
  const auto r = std::to_chars(buf.data(), buf.data() + buf.size(), v, std::chars_format::fixed, 6);
  out.append(buf.data(), r.ptr);
}

}  // namespace

std::string_view BvhChannelName(BvhChannel channel) { return kChannelNames[static_cast<size_t>(channel)]; }

std::vector<Axis> BvhJoint::RotationOrder() const {
  std::vector<Axis> order;
  for (BvhChannel c : channels)
    if (IsRotation(c)) order.push_back(ChannelAxis(c));
  return order;
}

std::optional<int> Bvh::Find(std::string_view name) const {
  for (size_t i = 0; i < joints.size(); ++i)
    if (!joints[i].end_site && joints[i].name == name) return static_cast<int>(i);
  return std::nullopt;
}

double Bvh::fps() const {
  const double raw = 1.0 / frame_time;
  const double nearest = std::round(raw);
  return nearest > 0 && std::fabs(raw - nearest) <= 1e-4 * raw ? nearest : raw;
}

void Bvh::IndexChannels() {
  int next = 0;
  for (BvhJoint& j : joints) {
    j.first_channel = next;
    next += static_cast<int>(j.channels.size());
  }
  channel_count = next;
}

Result<BvhReadResult> ReadBvhText(std::string_view text, const BvhReadOptions& options) {
  if (text.substr(0, text::kUtf8Bom.size()) == text::kUtf8Bom) text.remove_prefix(text::kUtf8Bom.size());
  BvhReadResult out;
  Reader reader(text, options, out);
  FBA_RETURN_IF_ERROR(reader.Read());
  return out;
}

Result<BvhReadResult> ReadBvhFile(const std::string& path, BvhReadOptions options) {
  FBA_ASSIGN_OR_RETURN(const std::string text, ReadWholeFile(path));
  if (options.source_name == "<input>") options.source_name = path;
  return ReadBvhText(text, options);
}

std::string WriteBvhText(const Bvh& bvh) {
  std::string out = "HIERARCHY\n";
  std::vector<int> depth(bvh.joints.size(), 0);
  auto indent = [&](int d) { out.append(static_cast<size_t>(d), '\t'); };
  // Close blocks as the walk leaves them: hierarchy order is depth-first, so a joint's block
  // closes before the next joint that is not its descendant.
  std::vector<int> open;
  auto close_until = [&](int parent) {
    while (!open.empty() && open.back() != parent) {
      open.pop_back();
      indent(static_cast<int>(open.size()));
      out += "}\n";
    }
  };
  for (size_t i = 0; i < bvh.joints.size(); ++i) {
    const BvhJoint& j = bvh.joints[i];
    close_until(j.parent);
    const int d = static_cast<int>(open.size());
    indent(d);
    if (j.end_site) out += "End Site\n";
    else out += (j.parent < 0 ? "ROOT " : "JOINT ") + j.name + "\n";
    indent(d);
    out += "{\n";
    indent(d + 1);
    out += "OFFSET ";
    for (int k = 0; k < 3; ++k) {
      AppendFixed(out, j.offset[k]);
      out += k < 2 ? " " : "\n";
    }
    if (!j.end_site) {
      indent(d + 1);
      out += "CHANNELS ";
      text::AppendInt(out, static_cast<int64_t>(j.channels.size()));
      for (BvhChannel c : j.channels) {
        out += ' ';
        out += BvhChannelName(c);
      }
      out += '\n';
    }
    open.push_back(static_cast<int>(i));
  }
  close_until(-1);
  out += "MOTION\nFrames: ";
  text::AppendInt(out, static_cast<int64_t>(bvh.frames()));
  out += "\nFrame Time: " + text::ShortestDouble(bvh.frame_time) + "\n";
  for (size_t f = 0; f < bvh.frames(); ++f) {
    const auto values = bvh.frame(f);
    for (size_t k = 0; k < values.size(); ++k) {
      if (k) out += ' ';
      AppendFixed(out, values[k]);
    }
    out += '\n';
  }
  return out;
}

Eigen::Matrix3d BvhLocalRotation(const BvhJoint& joint, std::span<const double> frame) {
  Eigen::Matrix3d r = Eigen::Matrix3d::Identity();
  for (size_t k = 0; k < joint.channels.size(); ++k)
    if (IsRotation(joint.channels[k]))
      r = r * AxisRotation(ChannelAxis(joint.channels[k]), Radians(frame[static_cast<size_t>(joint.first_channel) + k]));
  return r;
}

Eigen::Vector3d BvhLocalTranslation(const BvhJoint& joint, std::span<const double> frame) {
  Eigen::Vector3d t = joint.offset;
  for (size_t k = 0; k < joint.channels.size(); ++k)
    if (!IsRotation(joint.channels[k]))
      t[static_cast<int>(joint.channels[k])] += frame[static_cast<size_t>(joint.first_channel) + k];
  return t;
}

double SetBvhLocalRotation(const BvhJoint& joint, const Eigen::Matrix3d& R, std::span<double> frame) {
  const std::vector<Axis> order = joint.RotationOrder();
  if (order.empty()) return AngleOf(R);
  const std::array<Axis, 3> sequence = CompleteSequence(order);
  const std::array<double, 3> angles = DecomposeEuler(R, sequence);
  size_t r = 0;
  for (size_t k = 0; k < joint.channels.size(); ++k)
    if (IsRotation(joint.channels[k])) frame[static_cast<size_t>(joint.first_channel) + k] = Degrees(angles[r++]);
  if (order.size() == 3) return 0.0;
  const Eigen::Matrix3d kept = BvhLocalRotation(joint, frame);
  return AngleOf(kept.transpose() * R);
}

void SetBvhLocalTranslation(const BvhJoint& joint, const Eigen::Vector3d& t, std::span<double> frame) {
  for (size_t k = 0; k < joint.channels.size(); ++k)
    if (!IsRotation(joint.channels[k])) {
      const int axis = static_cast<int>(joint.channels[k]);
      frame[static_cast<size_t>(joint.first_channel) + k] = t[axis] - joint.offset[axis];
    }
}

double BvhRestHeight(const Bvh& bvh) {
  std::vector<Eigen::Vector3d> rest(bvh.joints.size());
  double lo = 0, hi = 0;
  for (size_t i = 0; i < bvh.joints.size(); ++i) {
    const BvhJoint& j = bvh.joints[i];
    rest[i] = j.parent < 0 ? j.offset : rest[static_cast<size_t>(j.parent)] + j.offset;
    if (i == 0 || rest[i].y() < lo) lo = rest[i].y();
    if (i == 0 || rest[i].y() > hi) hi = rest[i].y();
  }
  return hi - lo;
}

Bvh ResampleBvh(const Bvh& bvh, double fps) {
  Bvh out = bvh;
  out.frame_time = 1.0 / fps;
  out.motion.clear();
  const size_t n = bvh.frames();
  const double span = static_cast<double>(n - 1) * bvh.frame_time;
  const size_t m = static_cast<size_t>(std::floor(span * fps + 1e-9)) + 1;
  out.motion.resize(m * static_cast<size_t>(bvh.channel_count));
  for (size_t i = 0; i < m; ++i) {
    const double at = static_cast<double>(i) / fps / bvh.frame_time;  // position in source frames
    const size_t f0 = std::min(static_cast<size_t>(std::floor(at)), n - 1);
    const size_t f1 = std::min(f0 + 1, n - 1);
    const double w = std::clamp(at - static_cast<double>(f0), 0.0, 1.0);
    const auto a = bvh.frame(f0), b = bvh.frame(f1);
    auto dst = out.frame(i);
    for (const BvhJoint& j : bvh.joints) {
      if (j.channels.empty()) continue;
      bool has_rotation = false;
      for (size_t k = 0; k < j.channels.size(); ++k) {
        const size_t c = static_cast<size_t>(j.first_channel) + k;
        if (IsRotation(j.channels[k])) has_rotation = true;
        else dst[c] = a[c] + (b[c] - a[c]) * w;
      }
      if (!has_rotation) continue;
      if (w == 0.0 || f0 == f1) {
        for (size_t k = 0; k < j.channels.size(); ++k)
          if (IsRotation(j.channels[k])) dst[static_cast<size_t>(j.first_channel) + k] = a[static_cast<size_t>(j.first_channel) + k];
        continue;
      }
      const Eigen::Quaterniond qa(BvhLocalRotation(j, a)), qb(BvhLocalRotation(j, b));
      (void)SetBvhLocalRotation(j, qa.slerp(w, qb).toRotationMatrix(), dst);
    }
  }
  return out;
}

}  // namespace fba::body
