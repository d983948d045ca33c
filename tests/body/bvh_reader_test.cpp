// The BVH reader and writer: the format's variations, exact round trips, and one-line errors with
// line numbers for every kind of malformed file.
#include <gtest/gtest.h>

#include <string>

#include "fba/body/bvh.h"

namespace fba::body {
namespace {

// Two joints and an End Site; the root has six channels (position first), the child three.
constexpr char kSmall[] =
    "HIERARCHY\n"
    "ROOT Hips\n"
    "{\n"
    "\tOFFSET 0 0 0\n"
    "\tCHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
    "\tJOINT Left Knee\n"
    "\t{\n"
    "\t\tOFFSET 1.5 -4 0.25\n"
    "\t\tCHANNELS 3 Xrotation Yrotation Zrotation\n"
    "\t\tEnd Site\n"
    "\t\t{\n"
    "\t\t\tOFFSET 0 -4 0\n"
    "\t\t}\n"
    "\t}\n"
    "}\n"
    "MOTION\n"
    "Frames: 2\n"
    "Frame Time: .04\n"
    "1 2 3 10 20 30 40 50 60\n"
    "-1 -2 -3 -10 -20 -30 5e1 0 -0\n";

Result<BvhReadResult> Read(const std::string& text) { return ReadBvhText(text, {.source_name = "t.bvh"}); }

TEST(BvhReader, ReadsTheHierarchyAndTheMotion) {
  auto r = Read(kSmall);
  ASSERT_TRUE(r.ok()) << r.status().message();
  const Bvh& b = r->bvh;
  ASSERT_EQ(b.joints.size(), 3u);
  EXPECT_EQ(b.joints[1].name, "Left Knee");  // names may hold spaces
  EXPECT_EQ(b.joints[1].parent, 0);
  EXPECT_TRUE(b.joints[2].end_site);
  EXPECT_EQ(b.joints[1].offset, Eigen::Vector3d(1.5, -4, 0.25));
  EXPECT_EQ(b.channel_count, 9);
  EXPECT_EQ(b.joints[1].first_channel, 6);
  EXPECT_EQ(b.frames(), 2u);
  EXPECT_DOUBLE_EQ(b.frame(1)[6], 50.0);
  EXPECT_DOUBLE_EQ(b.frame_time, 0.04);
  EXPECT_DOUBLE_EQ(b.fps(), 25.0);
  EXPECT_EQ(b.joints[0].RotationOrder(), (std::vector<Axis>{Axis::kZ, Axis::kX, Axis::kY}));
  EXPECT_TRUE(r->warnings.empty());
}

TEST(BvhReader, ChannelOrderIsTheRotationOrder) {
  const Bvh b = Read(kSmall)->bvh;
  // Root: Z X Y listed, so R = Rz(10) Rx(20) Ry(30); t = offset + (1, 2, 3).
  const Eigen::Matrix3d expected = AxisRotation(Axis::kZ, Radians(10)) * AxisRotation(Axis::kX, Radians(20)) *
                                   AxisRotation(Axis::kY, Radians(30));
  EXPECT_TRUE(BvhLocalRotation(b.joints[0], b.frame(0)).isApprox(expected, 1e-12));
  EXPECT_EQ(BvhLocalTranslation(b.joints[0], b.frame(0)), Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(BvhLocalTranslation(b.joints[1], b.frame(0)), b.joints[1].offset);
  // Setting the channels from a rotation gives the same rotation back.
  std::vector<double> values(9, 0.0);
  EXPECT_LT(SetBvhLocalRotation(b.joints[0], expected, values), 1e-12);
  EXPECT_NEAR(values[3], 10, 1e-9);
  EXPECT_NEAR(values[4], 20, 1e-9);
  EXPECT_NEAR(values[5], 30, 1e-9);
}

TEST(BvhReader, AcceptsLineEndsBracesAndCaseVariants) {
  std::string crlf, cr;
  for (char c : std::string(kSmall)) {
    crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
    cr += c == '\n' ? '\r' : c;
  }
  for (const std::string& text : {crlf, cr, "\xEF\xBB\xBF" + std::string(kSmall)}) {
    auto r = Read(text);
    ASSERT_TRUE(r.ok()) << r.status().message();
    EXPECT_EQ(r->bvh.motion, Read(kSmall)->bvh.motion);
  }
  std::string same_line = kSmall;
  same_line.replace(same_line.find("ROOT Hips\n{"), 11, "ROOT Hips {");
  same_line.replace(same_line.find("End Site\n\t\t{"), 12, "end site {");
  same_line.replace(same_line.find("Xrotation Yrotation Zrotation"), 29, "xrotation YROTATION Zrotation");
  auto r = Read(same_line);
  ASSERT_TRUE(r.ok()) << r.status().message();
  EXPECT_EQ(r->bvh.joints.size(), 3u);
}

TEST(BvhReader, WritesWhatItReads) {
  const Bvh b = Read(kSmall)->bvh;
  const std::string text = WriteBvhText(b);
  auto again = Read(text);
  ASSERT_TRUE(again.ok()) << again.status().message() << "\n" << text;
  EXPECT_EQ(WriteBvhText(again->bvh), text);
  EXPECT_EQ(again->bvh.motion, b.motion);
  EXPECT_EQ(again->bvh.frame_time, b.frame_time);
  EXPECT_NE(text.find("Frame Time: 0.04\n"), std::string::npos);
  EXPECT_EQ(text.find("-0.000000"), std::string::npos);
}

TEST(BvhReader, KeepsExtraFramesWithAWarning) {
  std::string text = kSmall;
  text += "0 0 0 0 0 0 0 0 0\n";
  auto r = Read(text);
  ASSERT_TRUE(r.ok()) << r.status().message();
  EXPECT_EQ(r->bvh.frames(), 3u);
  ASSERT_EQ(r->warnings.size(), 1u);
  EXPECT_EQ(r->warnings[0], "t.bvh:17: 'Frames:' declares 2 frames, the file has 3; keeping the 3 present");
}

struct Bad {
  const char* what;
  std::string from, to;      // replace the first `from` in kSmall by `to`
  std::string message;       // the whole one-line error
};

TEST(BvhReader, MalformedFilesGiveOneLineErrorsWithLineNumbers) {
  const Bad cases[] = {
      {"no hierarchy", "HIERARCHY\n", "", "t.bvh:1: expected HIERARCHY, found 'ROOT'"},
      {"unbalanced: a missing close", "\t}\n}\nMOTION", "\t}\nMOTION",
       "t.bvh:15: expected '}' closing joint 'Hips' (line 2), found MOTION (more opening than closing braces)"},
      {"unbalanced: an extra close", "}\nMOTION", "}\n}\nMOTION", "t.bvh:16: expected MOTION, found '}' (more closing than opening braces)"},
      {"channel count too large", "CHANNELS 3 Xrotation Yrotation Zrotation", "CHANNELS 4 Xrotation Yrotation Zrotation",
       "t.bvh:10: expected 4 channel names after 'CHANNELS 4', found 3 and then 'End'"},
      {"channel count too small", "CHANNELS 3 Xrotation Yrotation Zrotation", "CHANNELS 2 Xrotation Yrotation Zrotation",
       "t.bvh:9: expected 2 channel names after 'CHANNELS 2', found more ('Zrotation')"},
      {"unknown channel", "Yrotation Zrotation\n", "Yrotation Wrotation\n",
       "t.bvh:9: expected 3 channel names after 'CHANNELS 3', found 2 and then 'Wrotation'"},
      {"repeated channel", "Xrotation Yrotation Zrotation", "Xrotation Yrotation Xrotation",
       "t.bvh:9: expected each channel once per joint, found 'Xrotation' twice in joint 'Left Knee'"},
      {"bad offset", "OFFSET 1.5 -4 0.25", "OFFSET 1.5 -4 abc", "t.bvh:8: expected an OFFSET coordinate, found 'abc'"},
      {"missing offset", "\t\tOFFSET 1.5 -4 0.25\n", "", "t.bvh:13: expected an OFFSET in joint 'Left Knee', found none before '}'"},
      {"channels in an end site", "\t\t\tOFFSET 0 -4 0\n", "\t\t\tOFFSET 0 -4 0\n\t\t\tCHANNELS 1 Xrotation\n",
       "t.bvh:13: expected no CHANNELS in an End Site, found some"},
      {"unknown keyword", "\tJOINT Left Knee", "\tBONE Left Knee",
       "t.bvh:6: expected OFFSET, CHANNELS, JOINT, End Site or '}' in joint 'Hips', found 'BONE'"},
      {"two roots", "}\nMOTION", "}\nROOT Other\n{\n}\nMOTION",
       "t.bvh:16: expected MOTION, found a second ROOT (files with several skeletons are not supported)"},
      {"repeated name", "JOINT Left Knee", "JOINT Hips", "t.bvh:6: expected unique joint names, found 'Hips' again"},
      {"non-numeric motion", "-1 -2 -3 -10", "-1 -2 x3 -10", "t.bvh:20: expected a number (value 3 of frame 1), found 'x3'"},
      {"NaN in motion", "40 50 60", "40 nan 60", "t.bvh:19: expected a number (value 8 of frame 0), found 'nan'"},
      {"too few values", " 5e1 0 -0\n", " 5e1 0\n", "t.bvh:20: expected 9 values for frame 1 (one per channel), found 8"},
      {"too many values", "40 50 60\n", "40 50 60 70\n", "t.bvh:19: expected 9 values for frame 0 (one per channel), found 10"},
      {"too few frames", "Frames: 2", "Frames: 3", "t.bvh:20: expected 3 frames ('Frames:' on line 17), found 2"},
      {"zero frame time", "Frame Time: .04", "Frame Time: 0", "t.bvh:18: expected a frame time in seconds between 0.00001 and 60, found '0'"},
      {"absurd frame time", "Frame Time: .04", "Frame Time: 1e9",
       "t.bvh:18: expected a frame time in seconds between 0.00001 and 60, found '1e9'"},
      {"negative frame count", "Frames: 2", "Frames: -2", "t.bvh:17: expected a frame count 0..2147483647 after 'Frames:', found '-2'"},
      {"truncated hierarchy", "\t\tEnd Site", "", ""},
  };
  for (const Bad& c : cases) {
    std::string text = kSmall;
    const size_t at = text.find(c.from);
    ASSERT_NE(at, std::string::npos) << c.what;
    text.replace(at, c.from.size(), c.to);
    auto r = Read(text);
    ASSERT_FALSE(r.ok()) << c.what;
    const std::string& m = r.status().message();
    EXPECT_EQ(m.find('\n'), std::string::npos) << c.what;
    if (!c.message.empty()) EXPECT_EQ(m, c.message) << c.what;
    else EXPECT_EQ(m.rfind("t.bvh:", 0), 0u) << c.what << ": " << m;
  }
  // Cut anywhere: always a clean error or (at a frame boundary past the header) a valid file.
  const std::string full = kSmall;
  for (size_t n = 0; n < full.size(); ++n) {
    auto r = Read(full.substr(0, n));
    if (!r.ok()) {
      EXPECT_EQ(r.status().message().rfind("t.bvh:", 0), 0u) << n << ": " << r.status().message();
    }
  }
}

TEST(BvhReader, ResamplesAlongTheShortestArc) {
  Bvh b = Read(kSmall)->bvh;
  // Frame 0 and 1 of the knee: the same rotation in different channel values still interpolates
  // between rotations, and positions linearly.
  const Bvh half = ResampleBvh(b, 50);  // 0.04 s span at 50 fps: frames at 0, 0.02, 0.04
  ASSERT_EQ(half.frames(), 3u);
  EXPECT_EQ(half.frame(0)[0], 1);
  EXPECT_EQ(half.frame(2)[0], -1);
  EXPECT_NEAR(half.frame(1)[0], 0, 1e-12);
  const Eigen::Quaterniond a(BvhLocalRotation(b.joints[1], b.frame(0))), c(BvhLocalRotation(b.joints[1], b.frame(1)));
  const Eigen::Matrix3d mid = a.slerp(0.5, c).toRotationMatrix();
  EXPECT_LT(AngleOf(mid.transpose() * BvhLocalRotation(half.joints[1], half.frame(1))), 1e-9);
  // Same rate: the same frames.
  EXPECT_EQ(ResampleBvh(b, 25).motion, b.motion);
  EXPECT_DOUBLE_EQ(BvhRestHeight(b), 8.0);
}

}  // namespace
}  // namespace fba::body
