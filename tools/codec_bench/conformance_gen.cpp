// Writes the FAP codec conformance vectors and their manifest:
//
//   fba_conformance_gen OUT_DIR      (normally: conformance/)
//
// creates OUT_DIR/vectors/*.fba and OUT_DIR/manifest.csv. The vectors are defined in
// conformance/vector_defs.h (shared with tests/codec/conformance_test.cpp, which checks the
// committed files against the same definitions). For every vector the manifest records the
// md5 of the stream and of its decoded .fap text (fba::WriteFapText of the decoded track with
// the default decoder options, i.e. what `fba decode` writes); for the must-fail vectors, the
// exact error message. Lines starting with '#' say why hashes changed (kManifestNotes).
#include <cstdio>
#include <filesystem>
#include <string>

#include "codec/decoder.h"
#include "conformance/md5.h"
#include "conformance/vector_defs.h"
#include "fba/bap_file.h"
#include "fba/fap_file.h"
#include "fba/file_io.h"

namespace {

std::string CsvQuote(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

// Why the hashes are what they are; kept with the manifest so that a reviewer sees a change's
// reason beside it. One '#' line each.
constexpr const char* kManifestNotes[] = {
    "# decoded_fap_md5 is the md5 of the .fap text fba decode writes by default (WriteFapText of DecodeResult::track).",
    "# It changed for every vector with the player conventions of issue 17: every mask and value line ends with one",
    "# blank (Greta's network reader needs it); a FAP stays in the mask with the decoder's held value once the stream",
    "# has given it one (Xface and Greta zero masked-out FAPs; this changes the values of mask_change);",
    "# frames the stream skips are written, repeating the held values, so frame numbers have no gaps (skip_frames).",
    "# skip_frames.fba: its decoded md5 changed again with issue 18 (its stream did not): a plane's",
    "# number_of_frames_to_skip now skips the frames after that plane, as the reference decoder D does.",
    "# quant_31.fba: its stream changed with issue 18 (its decoded md5 did not): the encoder now skips static",
    "# frames (skip_static, on by default), 566 -> 552 bytes for the same decoded track.",
    "# Issue 20 adds body (BAP) vectors and three columns: decoded_bap_md5 (WriteBapText of DecodeResult::body_track),",
    "# body_frames and bqp_table (the BAP step table to decode with: nothing in a stream says which). fail_body.fba",
    "# went: body data is decoded now. The body vectors were made with skip_frames after the plane (issue 18) and",
    "# skip_static for body planes too. fail_body_missing_ranges.fba: the symbol of its range-less BAP is 0 (it was",
    "# an uninitialised value, so the bytes after the error's bit depended on the build).",
};

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: fba_conformance_gen OUT_DIR\n");
    return 2;
  }
  const std::filesystem::path dir = argv[1];
  std::filesystem::create_directories(dir / "vectors");
  std::string manifest;
  for (const char* note : kManifestNotes) manifest += std::string(note) + "\n";
  manifest += "file,expect,stream_md5,decoded_fap_md5,frames,error,covers,decoded_bap_md5,body_frames,bqp_table\n";
  int failures = 0;
  for (const fba::conformance::Vector& v : fba::conformance::BuildVectors()) {
    if (v.bytes.empty()) {
      std::fprintf(stderr, "%s: the encoder refused its input\n", v.name.c_str());
      ++failures;
      continue;
    }
    const std::string stream(v.bytes.begin(), v.bytes.end());
    fba::codec::DecoderOptions opt;
    opt.source_name = v.name;
    opt.bqp_table = v.bqp_table;
    const fba::codec::DecodeResult r = fba::codec::DecodeStream(stream, opt);
    if (r.error.ok() == v.must_fail) {
      std::fprintf(stderr, "%s: expected %s, got %s\n", v.name.c_str(), v.must_fail ? "an error" : "success",
                   r.error.ok() ? "success" : r.error.message().c_str());
      ++failures;
    }
    const std::string fap_md5 = r.error.ok() ? fba::conformance::Md5Hex(fba::WriteFapText(r.track)) : "";
    const std::string bap_md5 = r.error.ok() && !r.body_track.frames.empty()
                                    ? fba::conformance::Md5Hex(fba::WriteBapText(r.body_track)->text)
                                    : "";
    manifest += v.name + "," + (v.must_fail ? "fail" : "ok") + "," + fba::conformance::Md5Hex(stream) + "," + fap_md5 +
                "," + std::to_string(r.track.frames.size()) + "," + CsvQuote(r.error.ok() ? "" : r.error.message()) +
                "," + CsvQuote(v.covers) + "," + bap_md5 + "," + std::to_string(r.body_track.frames.size()) + "," +
                std::string(fba::BqpTableName(v.bqp_table)) + "\n";
    const fba::Status st = fba::WriteFileAtomic((dir / "vectors" / v.name).string(), stream);
    if (!st.ok()) {
      std::fprintf(stderr, "%s\n", st.message().c_str());
      return 1;
    }
    std::printf("%-40s %6zu bytes  %s\n", v.name.c_str(), v.bytes.size(),
                r.error.ok() ? "ok" : r.error.message().c_str());
  }
  const fba::Status st = fba::WriteFileAtomic((dir / "manifest.csv").string(), manifest);
  if (!st.ok()) {
    std::fprintf(stderr, "%s\n", st.message().c_str());
    return 1;
  }
  return failures == 0 ? 0 : 1;
}
