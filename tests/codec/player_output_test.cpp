// The .fap files the tools write play right in Xface, Greta and VREng (issue 17): `fba decode`
// of every conformance vector and of every corpus track's stream, and `fba synth`, checked
// against models of those players' readers (tests/player_readers.h) and against D's output.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "codec/decoder.h"
#include "codec/encoder.h"
#include "fba/fap_file.h"
#include "fba/file_io.h"
#include "player_readers.h"
#include "test_support.h"

namespace fba::codec {
namespace {

namespace fs = std::filesystem;
using fba::testing::RunCli;

std::string Q(const std::string& s) { return "'" + s + "'"; }

std::string ReadText(const std::string& path) {
  auto text = ReadWholeFile(path);
  EXPECT_TRUE(text.ok()) << text.status().message();
  return text.ok() ? *text : std::string();
}

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  size_t start = 0;
  while (start < text.size()) {
    const size_t end = text.find('\n', start);
    if (end == std::string::npos) {
      lines.push_back(text.substr(start));
      break;
    }
    lines.push_back(text.substr(start, end - start));
    start = end + 1;
  }
  return lines;
}

// Every rule of issue 17 that a file shows by itself, and the players' view of it.
void ExpectPlaysInThePlayers(const std::string& text, const std::string& what) {
  SCOPED_TRACE(what);
  auto ours = ReadFapText(text);
  ASSERT_TRUE(ours.ok()) << ours.status().message();
  EXPECT_TRUE(ours->warnings.empty()) << ours->warnings.front();
  const FapTrack& t = ours->track;
  ASSERT_FALSE(t.frames.empty());

  // Layout: a header of four tokens without a trailing blank; mask and value lines end with
  // exactly one blank; no gaps in the frame numbers; the count is the frames written.
  const std::vector<std::string> lines = Lines(text);
  ASSERT_EQ(lines.size(), 1 + 2 * t.frames.size());
  EXPECT_EQ(fba::testing::VrengHeaderFrames(text), static_cast<int64_t>(t.frames.size())) << lines[0];
  for (size_t i = 1; i < lines.size(); ++i) {
    ASSERT_GE(lines[i].size(), 2u) << "line " << i + 1;
    EXPECT_EQ(lines[i].back(), ' ') << "line " << i + 1;
    EXPECT_NE(lines[i][lines[i].size() - 2], ' ') << "line " << i + 1;
  }
  for (size_t i = 0; i < t.frames.size(); ++i) ASSERT_EQ(t.frames[i].frame_number, static_cast<int64_t>(i));
  std::istringstream header(lines[0]);
  std::string version, name, fps;
  header >> version >> name >> fps;
  EXPECT_EQ(version, "2.1");
  EXPECT_EQ(name, FapHeaderName(name));
  if (t.fps == std::floor(t.fps)) {
    EXPECT_EQ(fps, std::to_string(static_cast<int64_t>(t.fps)));  // "25", not "25.0"
  }

  bool high_level = false;
  for (const FapFrame& f : t.frames) high_level |= f.has(1) || f.has(2);
  const fba::testing::PlayerRead xface = fba::testing::XfaceRead(text);
  ASSERT_EQ(xface.error, "");
  EXPECT_EQ(xface.frames, static_cast<int64_t>(t.frames.size()));
  EXPECT_EQ(xface.fps, static_cast<short>(t.fps));
  const fba::testing::PlayerRead greta_disk = fba::testing::GretaDiskHeader(text);
  if (t.fps == std::floor(t.fps)) {
    EXPECT_EQ(greta_disk.error, "");
    EXPECT_EQ(greta_disk.frames, static_cast<int64_t>(t.frames.size()));
    EXPECT_EQ(greta_disk.fps, t.fps);
  }
  // Greta's network reader takes FAP 1 and 2 as one value each: only files without them.
  fba::testing::PlayerRead greta_net;
  if (!high_level && t.fps == std::floor(t.fps)) {
    greta_net = fba::testing::GretaBufferRead(text);
    ASSERT_EQ(greta_net.error, "");
    ASSERT_EQ(greta_net.by_frame.size(), t.frames.size());
  }
  for (size_t i = 0; i < t.frames.size(); ++i) {
    for (int fap = 1; fap <= kNumFaps; ++fap) {
      const size_t k = static_cast<size_t>(fap - 1);
      ASSERT_EQ(xface.by_frame[i].mask[k], t.frames[i].has(fap)) << "frame " << i << " FAP " << fap;
      if (fap < kFirstLowLevelFap || !t.frames[i].has(fap)) continue;
      ASSERT_EQ(xface.by_frame[i].value[k], t.frames[i].value(fap)) << "frame " << i << " FAP " << fap;
      if (!greta_net.by_frame.empty()) {
        ASSERT_EQ(greta_net.by_frame[i].value[k], t.frames[i].value(fap)) << "frame " << i << " FAP " << fap;
      }
    }
  }
}

// What `fba decode` must write for a stream, from D's output frame by frame: for every frame
// slot the values of the last plane at or before it, and every FAP the stream has given a
// value so far (coded or copied) in the mask.
void ExpectHeldValuesOfD(const std::string& stream, const FapTrack& written) {
  const DecodeResult d = DecodeStream(stream, {.output = {.fill_skipped = false, .hold_explicit = false}});
  ASSERT_TRUE(d.error.ok()) << d.error.message();
  size_t plane = 0;
  FapMask given;
  for (size_t slot = 0; slot < written.frames.size(); ++slot) {
    while (plane + 1 < d.frames.size() && d.frames[plane + 1].plane.frame_index <= static_cast<int64_t>(slot)) {
      given |= d.frames[plane].frame.mask | d.frames[plane].mirrored;
      ++plane;
    }
    const DecodedFrame& out = d.frames[plane];
    ASSERT_LE(out.plane.frame_index, static_cast<int64_t>(slot));
    const FapMask mask = given | out.frame.mask | out.mirrored;
    const FapFrame& f = written.frames[slot];
    ASSERT_EQ(f.mask, mask) << "slot " << slot;
    for (int fap = kFirstLowLevelFap; fap <= kNumFaps; ++fap)
      if (mask.test(static_cast<size_t>(fap - 1))) {
        ASSERT_EQ(f.value(fap), out.frame.value(fap)) << "slot " << slot;
      }
  }
}

// The library's decode of a stream, written as fba decode writes it, checked both ways.
void ExpectDecodePlays(const std::string& stream, const std::string& name, bool no_warnings = false) {
  const DecodeResult d = DecodeStream(stream);
  ASSERT_TRUE(d.error.ok()) << name << ": " << d.error.message();
  if (no_warnings) {
    EXPECT_TRUE(FapPlayerWarnings(d.track, name, "--fps").empty()) << name;
  }
  const std::string text = WriteFapText(d.track);
  ExpectPlaysInThePlayers(text, name);
  auto read = ReadFapText(text);
  ASSERT_TRUE(read.ok()) << name;
  ExpectHeldValuesOfD(stream, read->track);
}

fs::path VectorDir() { return fba::testing::SourceDir() / "conformance" / "vectors"; }

// `fba decode` writes WriteFapText(DecodeStream(...).track) with the stream's base name (checked
// on three vectors through the binary); every vector and corpus stream is checked through the
// library, which is fast.
TEST(PlayerOutput, DecodeWritesWhatTheLibraryDecodes) {
  fba::testing::TempDir tmp;
  for (const std::string name : {"skip_frames", "mask_change", "visemes_expressions_q3"}) {
    SCOPED_TRACE(name);
    const fs::path in = VectorDir() / (name + ".fba");
    const std::string out = tmp.file(name + ".fap");
    const auto r = RunCli("decode " + Q(in.string()) + " -o " + Q(out));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(r.err, "");
    FapTrack track = DecodeStream(ReadText(in.string())).track;
    track.name = name;
    const std::string text = ReadText(out);
    EXPECT_TRUE(text == WriteFapText(track)) << "fba decode and DecodeStream differ";
    ExpectPlaysInThePlayers(text, name);
  }
}

TEST(PlayerOutput, DecodeOfEveryConformanceVector) {
  int decoded = 0;
  for (const auto& entry : fs::directory_iterator(VectorDir())) {
    const std::string name = entry.path().filename().string();
    if (name.rfind("fail_", 0) == 0) continue;
    if (name.rfind("body_", 0) == 0) continue;  // no face data: no .fap to play
    ExpectDecodePlays(ReadText(entry.path().string()), name);
    ++decoded;
  }
  EXPECT_GE(decoded, 19);
}

TEST(PlayerOutput, DecodeOfEveryCorpusTrack) {
  FBA_REQUIRE_SHARED();
  int decoded = 0;
  for (const auto& entry : fs::recursive_directory_iterator(fba::testing::CorpusDir() / "fap")) {
    if (entry.path().extension() != ".fap") continue;
    const std::string name = entry.path().lexically_relative(fba::testing::CorpusDir()).string();
    auto input = ReadFapFile(entry.path().string());
    ASSERT_TRUE(input.ok()) << input.status().message();
    for (const int period : {1, 25}) {
      auto stream = EncodeTrack(input->track, {.intra_period = period});
      ASSERT_TRUE(stream.ok()) << name << ": " << stream.status().message();
      ExpectDecodePlays(std::string(stream->bytes.begin(), stream->bytes.end()), name, /*no_warnings=*/true);
    }
    ++decoded;
  }
  EXPECT_GE(decoded, 20);
}

TEST(PlayerOutput, DecodeNamesTheTrackAsOneToken) {
  fba::testing::TempDir tmp;
  const std::string spaced = tmp.file("AU Interpolation 2.fba");
  fs::copy_file(VectorDir() / "quant_1.fba", spaced);
  const auto r = RunCli("decode " + Q(spaced) + " -o " + Q(tmp.file("out.fap")));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string text = ReadText(tmp.file("out.fap"));
  EXPECT_EQ(text.substr(0, text.find('\n')), "2.1 AU_Interpolation_2 25 60");
  ExpectPlaysInThePlayers(text, "spaced name");
}

TEST(PlayerOutput, SynthesizedTracks) {
  fba::testing::TempDir tmp;
  for (const std::string args : {"--emotion joy --blinks", "--mixed", "--emotion fear --fap2 also --fps 30"}) {
    const auto r = RunCli("synth " + args + " -o " + Q(tmp.file("s.fap")));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(r.err.find("warning"), std::string::npos) << r.err;
    ExpectPlaysInThePlayers(ReadText(tmp.file("s.fap")), "synth " + args);
  }
}

TEST(PlayerOutput, RatesThatAreNotWholeNumbersWarn) {
  fba::testing::TempDir tmp;
  const auto synth = RunCli("synth --emotion joy --fps 12.5 -o " + Q(tmp.file("s.fap")));
  ASSERT_EQ(synth.exit_code, 0) << synth.err;
  EXPECT_NE(synth.err.find("fba: warning: " + tmp.file("s.fap") + ": frame rate 12.5 is not a whole number: Greta"),
            std::string::npos)
      << synth.err;
  EXPECT_NE(synth.err.find("Xface truncates it to 12"), std::string::npos) << synth.err;
  EXPECT_NE(synth.err.find("--fps"), std::string::npos) << synth.err;
  EXPECT_EQ(ReadText(tmp.file("s.fap")).substr(0, 17), "2.1 fba_synth 12.");

  // 29.97 from a stream's frame_rate / frequency_offset; --fps forces a whole rate.
  const std::string v = (VectorDir() / "frame_rate_offset_time_code.fba").string();
  const auto dec = RunCli("decode " + Q(v) + " -o " + Q(tmp.file("d.fap")));
  ASSERT_EQ(dec.exit_code, 0) << dec.err;
  EXPECT_NE(dec.err.find("frame rate 29.97002997002997 is not a whole number"), std::string::npos) << dec.err;
  EXPECT_NE(dec.err.find("--fps RATE"), std::string::npos) << dec.err;
  const auto forced = RunCli("decode " + Q(v) + " -o " + Q(tmp.file("d.fap")) + " --fps 30");
  ASSERT_EQ(forced.exit_code, 0) << forced.err;
  EXPECT_EQ(forced.err, "");
  const std::string text = ReadText(tmp.file("d.fap"));
  EXPECT_EQ(text.substr(0, text.find('\n')), "2.1 frame_rate_offset_time_code 30 40");
  ExpectPlaysInThePlayers(text, "--fps 30");
}

TEST(PlayerOutput, KeepGapsWritesTheStreamsNumbering) {
  fba::testing::TempDir tmp;
  const std::string v = (VectorDir() / "skip_frames.fba").string();
  const auto r = RunCli("decode " + Q(v) + " -o " + Q(tmp.file("g.fap")) + " --keep-gaps");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("Xface indexes its frames by number"), std::string::npos) << r.err;
  auto gapped = ReadFapFile(tmp.file("g.fap"));
  ASSERT_TRUE(gapped.ok()) << gapped.status().message();
  const DecodeResult d = DecodeStream(ReadText(v), {.output = {.fill_skipped = false}});
  ASSERT_EQ(gapped->track.frames.size(), d.frames.size());
  EXPECT_EQ(gapped->declared_frames, static_cast<int64_t>(d.frames.size()));
  for (size_t i = 0; i < d.frames.size(); ++i)
    EXPECT_EQ(gapped->track.frames[i].frame_number, d.frames[i].plane.frame_index) << i;
  EXPECT_NE(fba::testing::XfaceRead(ReadText(tmp.file("g.fap"))).error.find("(Xface crashes)"), std::string::npos);

  // By default every skipped slot is there, repeating the held values, the flags cleared.
  const auto filled = RunCli("decode " + Q(v) + " -o " + Q(tmp.file("f.fap")));
  ASSERT_EQ(filled.exit_code, 0) << filled.err;
  auto full = ReadFapFile(tmp.file("f.fap"));
  ASSERT_TRUE(full.ok());
  EXPECT_EQ(full->track.frames.size(),
            static_cast<size_t>(d.frames.back().plane.frame_index + 1 + d.frames.back().plane.frames_skipped));
}

TEST(PlayerOutput, CodedMaskOnlyWritesEachPlanesMask) {
  fba::testing::TempDir tmp;
  const std::string v = (VectorDir() / "mask_change.fba").string();
  const auto r = RunCli("decode " + Q(v) + " -o " + Q(tmp.file("c.fap")) + " --coded-mask-only");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto coded = ReadFapFile(tmp.file("c.fap"));
  ASSERT_TRUE(coded.ok());
  const DecodeResult d = DecodeStream(ReadText(v));
  ASSERT_EQ(coded->track.frames.size(), d.frames.size());
  int held_out = 0;
  for (size_t i = 0; i < d.frames.size(); ++i) {
    const FapFrame want = FrameForOutput(d.frames[i]);
    EXPECT_EQ(coded->track.frames[i].mask, want.mask) << i;
    EXPECT_EQ(coded->track.frames[i].values, want.values) << i;
    held_out += static_cast<int>(d.track.frames[i].mask.count() - want.mask.count());
  }
  EXPECT_GT(held_out, 100);  // the default keeps the FAPs that left the mask at frames 20 and 40
}

TEST(PlayerOutput, InfoTimesAGappedFileByItsFrameNumbers) {
  fba::testing::TempDir tmp;
  const std::string v = (VectorDir() / "skip_frames.fba").string();
  ASSERT_EQ(RunCli("decode " + Q(v) + " -o " + Q(tmp.file("g.fap")) + " --keep-gaps").exit_code, 0);
  ASSERT_EQ(RunCli("decode " + Q(v) + " -o " + Q(tmp.file("f.fap"))).exit_code, 0);
  const DecodeResult d = DecodeStream(ReadText(v), {.output = {.fill_skipped = false}});
  const int64_t slots = d.frames.back().plane.frame_index + 1 + d.frames.back().plane.frames_skipped;
  char want[64];
  std::snprintf(want, sizeof want, "duration    %.3f s", static_cast<double>(slots) / 25.0);
  const auto gapped = RunCli("info " + Q(tmp.file("g.fap")));
  ASSERT_EQ(gapped.exit_code, 0) << gapped.err;
  EXPECT_NE(gapped.out.find(std::string(want) + " (from the frame numbers; " +
                            std::to_string(slots - static_cast<int64_t>(d.frames.size())) + " numbers skipped)"),
            std::string::npos)
      << gapped.out;
  const auto filled = RunCli("info " + Q(tmp.file("f.fap")));
  EXPECT_NE(filled.out.find(std::string(want) + "\n"), std::string::npos) << filled.out;
}

}  // namespace
}  // namespace fba::codec
