// Body streams as a player meets them: resync after damage, constant memory while streaming,
// the frames skip_static leaves out (body and face + body), and AlignBodyToFace.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "body_test_util.h"
#include "codec/decoder.h"
#include "codec/encoder.h"
#include "codec/track_align.h"
#include "robustness_util.h"

namespace fba::codec {
namespace {

BapMask Arms() { return BapMaskRange(32, 39) | BapMaskRange(42, 47) | BapMaskRange(184, 186); }

// Where the plane start codes (00 00 01 BB) are.
std::vector<size_t> PlaneStartCodes(const std::vector<uint8_t>& s) {
  std::vector<size_t> at;
  for (size_t i = 4; i + 3 < s.size(); ++i)
    if (s[i] == 0 && s[i + 1] == 0 && s[i + 2] == 1 && s[i + 3] == 0xBB) at.push_back(i);
  return at;
}

TEST(BodyStream, ResyncSkipsADamagedPeriodToTheNextPlaneStartCode) {
  const BapTrack track = SmoothBody(31, 60, Arms());
  EncoderOptions opt;
  opt.intra_period = 10;
  opt.plane_start_codes = true;
  opt.skip_static = false;
  auto enc = EncodeBodyTrack(track, opt);
  ASSERT_TRUE(enc.ok()) << enc.status().message();
  std::vector<uint8_t> stream = enc->bytes;
  const std::vector<size_t> codes = PlaneStartCodes(stream);
  ASSERT_EQ(codes.size(), 6u);  // intra planes 0, 10, ..., 50
  // Plane 10's bap_mask_type of group 1 becomes 2 (illegal): bits 0-2 are is_intra and the object
  // mask, 3 is_frame_rate (1), 4-16 the rate, 17 is_time_code, 18 skip_frames, 19-23 bap_quant,
  // 24 a marker, 25-26 the type (00: group 1 is not masked): set bit 25.
  stream[codes[1] + 4 + 3] = static_cast<uint8_t>(stream[codes[1] + 4 + 3] | 0x40);

  const DecodeResult strict = DecodeStream(stream, {.source_name = "b.fba"});
  ASSERT_FALSE(strict.error.ok());
  EXPECT_NE(strict.error.message().find("b.fba: bit "), std::string::npos) << strict.error.message();
  EXPECT_NE(strict.error.message().find("(plane 10): bap_mask_type 2 in group 1"), std::string::npos)
      << strict.error.message();
  EXPECT_EQ(strict.body_track.frames.size(), 10u);

  const DecodeResult resync = DecodeStream(stream, {.source_name = "b.fba", .resync = true});
  ASSERT_TRUE(resync.error.ok()) << resync.error.message();
  ASSERT_FALSE(resync.warnings.empty());
  EXPECT_NE(resync.warnings[0].find("resynchronising"), std::string::npos) << resync.warnings[0];
  // Planes 10..19 are lost; the rest comes back within the bound.
  BapTrack expected = track;
  expected.frames.erase(expected.frames.begin() + 10, expected.frames.begin() + 20);
  BapTrack got = resync.body_track;
  ASSERT_EQ(got.frames.size(), 50u);
  ExpectWithinStep(expected, got, 1, BqpTable::kReference);
}

TEST(BodyStream, StreamingAFullBodyUsesBoundedMemory) {
  const BapTrack track = SmoothBody(32, 3000, BapMaskRange(1, kNumStandardBaps), 0.5);
  EncoderOptions opt;
  opt.intra_period = 250;
  auto enc = EncodeBodyTrack(track, opt);
  ASSERT_TRUE(enc.ok()) << enc.status().message();
  EXPECT_GT(enc->bytes.size(), 200000u);
  const testing::StreamedDecode s = testing::DecodeInChunks(enc->bytes, 333, {});
  ASSERT_TRUE(s.error.ok()) << s.error.message();
  EXPECT_TRUE(s.end_code);
  EXPECT_EQ(s.frames.back().plane.frame_index + 1 + s.frames.back().plane.frames_skipped, 3000);
  EXPECT_LT(s.peak_buffered, 8192u);  // about one intra plane of 186 BAPs, not the stream
}

// A frame is skipped only when every part it carries would stay as it is: body holds skip in a
// body stream; in a face + body stream only where the face holds too. Every frame comes back.
TEST(BodyStream, SkipStaticSkipsBodyFramesAndFaceAndBodyFramesOnlyWhenBothHold) {
  BapTrack body = SmoothBody(33, 60, Arms());
  for (int i = 11; i <= 25; ++i) {
    body.frames[static_cast<size_t>(i)] = body.frames[10];
    body.frames[static_cast<size_t>(i)].frame_number = i;
  }
  auto only_body = EncodeBodyTrack(body, {});
  ASSERT_TRUE(only_body.ok()) << only_body.status().message();
  ASSERT_GE(only_body->planes.size(), 11u);
  EXPECT_EQ(only_body->planes.size(), 45u);
  EXPECT_EQ(only_body->planes[10].frames_skipped, 15);
  EXPECT_EQ(only_body->planes[11].frame_index, 26);
  const DecodeResult d = DecodeStream(only_body->bytes);
  ASSERT_TRUE(d.error.ok()) << d.error.message();
  ExpectWithinStep(body, d.body_track, 1, BqpTable::kReference);

  FapTrack face;
  face.fps = 25;
  for (int i = 0; i < 60; ++i) {
    FapFrame f;
    f.frame_number = i;
    f.set(3, i < 30 ? i * 10 : 300);  // moves during the body's hold, holds from frame 30
    face.frames.push_back(f);
  }
  BapTrack both_body = body;
  for (int i = 31; i < 60; ++i) {  // the body holds from 30 on as well
    both_body.frames[static_cast<size_t>(i)] = both_body.frames[30];
    both_body.frames[static_cast<size_t>(i)].frame_number = i;
  }
  auto both = EncodeTracks(face, both_body, {.fap_quant = 0});
  ASSERT_TRUE(both.ok()) << both.status().message();
  EXPECT_EQ(both->planes.size(), 31u);  // frames 0..30 coded, 31..59 skipped by plane 30
  EXPECT_EQ(both->planes.back().frame_index, 30);
  EXPECT_EQ(both->planes.back().frames_skipped, 29);
  const DecodeResult db = DecodeStream(both->bytes);
  ASSERT_TRUE(db.error.ok()) << db.error.message();
  ASSERT_EQ(db.track.frames.size(), 60u);
  ASSERT_EQ(db.body_track.frames.size(), 60u);
  ExpectWithinStep(both_body, db.body_track, 1, BqpTable::kReference);
  for (int i = 0; i < 60; ++i) EXPECT_EQ(db.track.frames[static_cast<size_t>(i)].value(3), face.frames[static_cast<size_t>(i)].value(3));

  // Without skip_static every frame is a plane, and the stream is never smaller.
  auto every = EncodeTracks(face, both_body, {.fap_quant = 0, .skip_static = false});
  ASSERT_TRUE(every.ok());
  EXPECT_EQ(every->planes.size(), 60u);
  EXPECT_GE(every->bytes.size(), both->bytes.size());
}

TEST(BodyStream, AlignBodyToFaceResamplesAndHolds) {
  FapTrack face;
  face.fps = 30;
  for (int i = 0; i < 6; ++i) {
    FapFrame f;
    f.set(3, i);
    f.viseme.def = 1;
    f.mask.set(0);
    face.frames.push_back(f);
  }
  BapTrack body;
  body.fps = 10;
  for (int i = 0; i < 3; ++i) {
    BapFrame b;
    b.set(184, i * 100);
    body.frames.push_back(b);
  }
  const AlignedTracks a = AlignBodyToFace(face, body, "f.fap", "b.bap");
  // 3 frames at 10 fps are 9 at 30 fps (frame i takes body frame round(i / 3)); the face holds
  // its last frame for 3 more, without its one-frame viseme_def.
  ASSERT_EQ(a.body.frames.size(), 9u);
  ASSERT_EQ(a.face.frames.size(), 9u);
  const int want[9] = {0, 0, 100, 100, 100, 200, 200, 200, 200};
  for (size_t i = 0; i < 9; ++i) {
    EXPECT_EQ(a.body.frames[i].value(184), want[i]) << i;
    EXPECT_EQ(a.body.frames[i].frame_number, static_cast<int64_t>(i));
  }
  EXPECT_EQ(a.face.frames[8].value(3), 5);
  EXPECT_EQ(a.face.frames[5].viseme.def, 1);
  EXPECT_EQ(a.face.frames[8].viseme.def, 0);
  EXPECT_EQ(a.body.fps, 30);
  ASSERT_EQ(a.warnings.size(), 2u);
  EXPECT_EQ(a.warnings[0], "b.bap: resampled from 10 to 30 frames/s (the rate of f.fap; nearest frame): 3 -> 9 frames");
  EXPECT_EQ(a.warnings[1], "f.fap: 6 frames, the body 9: the face holds its last frame to the end");
  // Same rate and length: nothing changes, nothing to say.
  const AlignedTracks same = AlignBodyToFace(a.face, a.body, "f.fap", "b.bap");
  EXPECT_EQ(same.body.frames, a.body.frames);
  EXPECT_TRUE(same.warnings.empty());
}

}  // namespace
}  // namespace fba::codec
