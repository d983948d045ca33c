// .fap text reader and writer (fba-bitstream.md §8.1). The reader is deliberately tolerant of
// the quirks of real producers (see the corpus notes in /work/shared/corpus/SOURCES.md, which
// tests use but the product never reads) and strict about anything it cannot interpret: every
// failure is one line "file:line: expected ..., found ...".
//
// Memory is bounded by the text, never by what the text claims: lines are scanned in place,
// tokens are never collected into containers, and the header's frame count is only a hint.
//
// One parser serves both entry points. It takes one meaningful line at a time from a line
// splitter that works on whatever text is available: ReadFapText hands it a whole text,
// FapStreamReader the text of a pipe as it arrives. The rules, the messages and the results
// are therefore the same however the text is split.
#include "fba/fap_file.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <limits>
#include <memory>
#include <system_error>
#include <utility>

#include "fba/file_io.h"
#include "fba/text_lines.h"

namespace fba {
namespace {

using text::IsMaskEntry;
using text::LooksLikeMaskLine;
using text::ParseDouble;
using text::ParseInt64;
using text::Quote;
using text::Tokens;
using text::Trim;

// Greta writes a 69th mask entry (its FAP array has a null FAP 0 and it prints indices
// 1..69). In the corpus the extra entry is the last one: Greta's eyelid files set entries
// 19-22 to values 626 626 133 133, which only make sense as FAP 19-22 (top lids, then
// bottom lids), and the lip values of "AU Interpolation_2" pair up as left/right FAPs only
// when entry k is FAP k.
constexpr int kGretaMaskEntries = kNumFaps + 1;
constexpr int kVisemeFields = 4;
constexpr int kExpressionFields = 6;
// A frame needs at least a 68-entry mask line (136 bytes) and a value line; reserving more
// frames than the text could hold would let a header claim memory.
constexpr size_t kMinBytesPerFrame = 2 * kNumFaps + 2;

struct ValueCounts {
  int low_level = 0;
  bool viseme = false;
  bool expression = false;
  bool greta_extra = false;  // the 69th mask entry was 1: one trailing value to drop
  int64_t full() const {
    return low_level + (viseme ? kVisemeFields : 0) + (expression ? kExpressionFields : 0) + (greta_extra ? 1 : 0);
  }
};

// The rules of the format, one meaningful line at a time: the first line (a header, a message
// label or already a mask line), then mask and value lines in turn.
class FapParser {
 public:
  explicit FapParser(const FapReadOptions& options)
      : options_(options), diagnostics_(options.source_name, result_.warnings) {}
  FapParser(const FapParser&) = delete;
  FapParser& operator=(const FapParser&) = delete;

  Status CheckOptions() const {
    if (!(options_.headerless_fps > 0 && options_.headerless_fps <= text::kMaxFps)) {
      return InvalidArgument(options_.source_name + ": headerless frame rate must be in (0, 1000], got " +
                             std::to_string(options_.headerless_fps));
    }
    return Status::Ok();
  }

  // Returns true when the line completed a frame, which is then in `frame`.
  Result<bool> Line(std::string_view line, int64_t number, FapFrame& frame) {
    if (expect_ == Expect::kFirstLine) {
      header_line_ = number;
      expect_ = Expect::kMask;
      if (LooksLikeMaskLine(line)) {
        StartHeaderless(number);  // and the line is the first mask line
      } else if (Tokens(line).CountRemaining() == 1) {
        FBA_RETURN_IF_ERROR(ReadMessageLabel(line, number));
        return false;
      } else {
        FBA_RETURN_IF_ERROR(ParseHeader(line, number));
        return false;
      }
    }
    if (expect_ == Expect::kMask) {
      pending_ = FapFrame{};
      counts_ = ValueCounts{};
      mask_line_ = number;
      FBA_RETURN_IF_ERROR(ParseMask(line, number, pending_.mask, counts_));
      expect_ = Expect::kValues;
      return false;
    }
    FBA_RETURN_IF_ERROR(ParseValues(line, number, mask_line_, counts_, pending_));
    frame = pending_;
    ++frames_;
    expect_ = Expect::kMask;
    return true;
  }

  // At the end of the text, after `physical_lines` lines.
  Status End(int64_t physical_lines) {
    if (expect_ == Expect::kFirstLine) {
      return Error(std::max<int64_t>(physical_lines, 1),
                   "expected a header 'version name fps nframes' or a mask line, found end of file");
    }
    if (expect_ == Expect::kValues) {
      return Error(mask_line_, "expected a value line after this mask line, found end of file");
    }
    return Finish();
  }

  Status LineTooLong(int64_t number) const {
    return Error(number, "expected a line of at most " + std::to_string(kMaxFapLineBytes) + " bytes, found a longer one");
  }

  // The header (a track without frames), the warnings so far and the header's claims.
  const FapReadResult& header() const { return result_; }
  bool header_read() const { return expect_ != Expect::kFirstLine; }
  FapReadResult TakeHeader() { return std::move(result_); }

 private:
  Status Error(int64_t line, const std::string& what) const { return diagnostics_.Error(line, what); }
  void Warn(int64_t line, const std::string& what) { diagnostics_.Warn(line, what); }
  void WarnOnce(bool& warned, int64_t line, const std::string& what) { diagnostics_.WarnOnce(warned, line, what); }

  void StartHeaderless(int64_t line) {
    result_.headerless = true;
    result_.track.name.clear();
    result_.track.fps = options_.headerless_fps;
    std::array<char, 32> buf{};
    const auto fps_end = std::to_chars(buf.data(), buf.data() + buf.size(), options_.headerless_fps).ptr;
    Warn(line, "no header line (a headerless FAP message); reading it at " +
                   std::string(buf.data(), fps_end) + " fps");
  }

  // SEMAINE's FAP messages for Greta's realtime player may begin with a line holding one
  // integer: the player takes the first line of a message as its label (the animation id it
  // groups frames by) and reads mask/value pairs after it (SEMAINE-3.1 @ 7e21c23b,
  // RealtimePlayer FramesManager::AddFAPFrame). The label becomes the track's name.
  Status ReadMessageLabel(std::string_view line, int64_t number) {
    int64_t label = 0;
    bool out_of_range = false;
    if (!ParseInt64(line, label, out_of_range) || out_of_range) {
      return Error(number, "expected a header 'version name fps nframes', a mask line or a message label, found " +
                               Quote(line));
    }
    StartHeaderless(number);
    result_.track.name = std::string(line);
    Warn(number, "lone integer " + std::string(line) + " taken as the message label (track name)");
    return Status::Ok();
  }

  Status ParseHeader(std::string_view line, int64_t number) {
    text::TextHeader header;
    FBA_RETURN_IF_ERROR(text::ParseTextHeader(line, number, diagnostics_, header));
    const std::string_view version = header.version;
    // 2.0 and 2.1 are what real producers write; 2.2 is what the reference encoder expects.
    if (version != "2.0" && version != "2.1" && version != "2.2") {
      Warn(number, "unknown .fap version " + Quote(version) + " (known: 2.0, 2.1, 2.2); reading it as 2.1");
    }
    result_.track.version = std::string(version);
    result_.track.name = std::string(header.name);
    result_.track.fps = header.fps;
    result_.declared_frames = header.declared_frames;
    return Status::Ok();
  }

  Status ParseMask(std::string_view line, int64_t number, FapMask& mask, ValueCounts& counts) {
    Tokens tokens(line);
    std::string_view token;
    int64_t index = 0;
    while (tokens.Next(token)) {
      ++index;
      if (index > kGretaMaskEntries) break;
      if (!IsMaskEntry(token)) {
        return Error(number, "expected mask entry " + std::to_string(index) + " to be 0 or 1, found " + Quote(token));
      }
      if (token == "0") continue;
      if (index == kGretaMaskEntries) {
        counts.greta_extra = true;
      } else if (index == 1) {
        counts.viseme = true;
      } else if (index == 2) {
        counts.expression = true;
      } else {
        ++counts.low_level;
      }
      if (index <= kNumFaps) mask.set(static_cast<size_t>(index - 1));
    }
    if (index > kGretaMaskEntries) index += tokens.CountRemaining();
    if (index != kNumFaps && index != kGretaMaskEntries) {
      return Error(number, "expected a mask line of " + std::to_string(kNumFaps) + " entries (0 or 1), found " +
                               std::to_string(index) + (index == 1 ? " entry" : " entries"));
    }
    if (index == kGretaMaskEntries) {
      WarnOnce(warned_greta_mask_, number,
               "69-entry mask line (Greta writes a null 69th entry); entry 69 ignored");
    }
    if (counts.greta_extra) {
      WarnOnce(warned_greta_extra_, number, "mask entry 69 is 1; its value will be dropped");
    }
    return Status::Ok();
  }

  // One FAP value in FAP units: an integer, or a float rounded to the nearest integer.
  Status ParseValue(std::string_view token, int64_t number, const std::string& what, int32_t& out) {
    int64_t integer = 0;
    bool out_of_range = false;
    double real = 0;
    if (ParseInt64(token, integer, out_of_range)) {
      if (out_of_range || integer < std::numeric_limits<int32_t>::min() ||
          integer > std::numeric_limits<int32_t>::max()) {
        return Error(number, "expected " + what + " within int32, found " + Quote(token));
      }
      out = static_cast<int32_t>(integer);
      return Status::Ok();
    }
    if (!ParseDouble(token, real)) return Error(number, "expected an integer for " + what + ", found " + Quote(token));
    const double rounded = std::round(real);
    if (rounded < std::numeric_limits<int32_t>::min() || rounded > std::numeric_limits<int32_t>::max()) {
      return Error(number, "expected " + what + " within int32, found " + Quote(token));
    }
    WarnOnce(warned_float_, number, "non-integer value " + Quote(token) + " (" + what +
                                        ") rounded to the nearest integer; further ones are rounded silently");
    out = static_cast<int32_t>(rounded);
    return Status::Ok();
  }

  Status ParseField(Tokens& tokens, int64_t number, const std::string& what, int lo, int hi, int& out) {
    std::string_view token;
    tokens.Next(token);  // the count was checked before
    int32_t value = 0;
    FBA_RETURN_IF_ERROR(ParseValue(token, number, what, value));
    if (value < lo || value > hi) {
      return Error(number, "expected " + what + " in " + std::to_string(lo) + ".." + std::to_string(hi) +
                               ", found " + Quote(token));
    }
    out = value;
    return Status::Ok();
  }

  Status ParseViseme(Tokens& tokens, int64_t number, bool one_value, VisemeParams& v) {
    if (one_value) {
      // Greta's single value is the viseme itself; show it fully (blend 63 weights select1).
      FBA_RETURN_IF_ERROR(ParseField(tokens, number, "the viseme (FAP 1, one-value form)", 0, kNumVisemes - 1,
                                     v.select1));
      v.blend = 63;
      return Status::Ok();
    }
    FBA_RETURN_IF_ERROR(ParseField(tokens, number, "viseme_select1 (FAP 1)", 0, kNumVisemes - 1, v.select1));
    FBA_RETURN_IF_ERROR(ParseField(tokens, number, "viseme_select2 (FAP 1)", 0, kNumVisemes - 1, v.select2));
    FBA_RETURN_IF_ERROR(ParseField(tokens, number, "viseme_blend (FAP 1)", 0, 63, v.blend));
    return ParseField(tokens, number, "viseme_def (FAP 1)", 0, 1, v.def);
  }

  Status ParseExpression(Tokens& tokens, int64_t number, bool one_value, ExpressionParams& e) {
    if (one_value) {
      // Greta's single value is the expression itself, at full intensity.
      FBA_RETURN_IF_ERROR(ParseField(tokens, number, "the expression (FAP 2, one-value form)", 0,
                                     kNumExpressions - 1, e.select1));
      e.intensity1 = 63;
      return Status::Ok();
    }
    const int last = kNumExpressions - 1;
    FBA_RETURN_IF_ERROR(ParseField(tokens, number, "expression_select1 (FAP 2)", 0, last, e.select1));
    FBA_RETURN_IF_ERROR(ParseField(tokens, number, "expression_intensity1 (FAP 2)", 0, 63, e.intensity1));
    FBA_RETURN_IF_ERROR(ParseField(tokens, number, "expression_select2 (FAP 2)", 0, last, e.select2));
    FBA_RETURN_IF_ERROR(ParseField(tokens, number, "expression_intensity2 (FAP 2)", 0, 63, e.intensity2));
    FBA_RETURN_IF_ERROR(ParseField(tokens, number, "init_face (FAP 2)", 0, 1, e.init_face));
    return ParseField(tokens, number, "expression_def (FAP 2)", 0, 1, e.def);
  }

  Status ParseValues(std::string_view line, int64_t number, int64_t mask_line, const ValueCounts& counts,
                     FapFrame& frame) {
    Tokens tokens(line);
    std::string_view token;
    tokens.Next(token);  // a meaningful line has at least one token
    bool out_of_range = false;
    if (!ParseInt64(token, frame.frame_number, out_of_range) || out_of_range) {
      return Error(number, "expected an integer frame number at the start of the value line, found " + Quote(token));
    }
    // Greta writes FAP 1 and 2 as one plain value each instead of 4 and 6 fields; the value
    // count tells the forms apart (the shortfalls 3, 5 and 8 are distinct).
    const int64_t found = tokens.CountRemaining();
    const int64_t full = counts.full();
    const int64_t shortfall = full - found;
    const bool viseme_one = counts.viseme && (shortfall == kVisemeFields - 1 ||
                                              shortfall == kVisemeFields + kExpressionFields - 2);
    const bool expression_one = counts.expression && (shortfall == kExpressionFields - 1 ||
                                                      shortfall == kVisemeFields + kExpressionFields - 2);
    const int64_t expected = full - (viseme_one ? kVisemeFields - 1 : 0) - (expression_one ? kExpressionFields - 1 : 0);
    if (found != expected) {
      return Error(number, text::ValueCountMismatch(full, frame.frame_number, mask_line, found));
    }
    if (viseme_one || expression_one) {
      WarnOnce(warned_one_value_, number,
               "FAP 1/2 given as a single value (Greta's form) instead of 4/6 fields; taken as the "
               "viseme/expression number at full weight");
    }
    if (counts.viseme) FBA_RETURN_IF_ERROR(ParseViseme(tokens, number, viseme_one, frame.viseme));
    if (counts.expression) FBA_RETURN_IF_ERROR(ParseExpression(tokens, number, expression_one, frame.expression));
    for (int fap = kFirstLowLevelFap; fap <= kNumFaps; ++fap) {
      if (!frame.has(fap)) continue;
      tokens.Next(token);
      int32_t value = 0;
      FBA_RETURN_IF_ERROR(
          ParseValue(token, number, "FAP " + std::to_string(fap) + " (" + std::string(Fap(fap).name) + ")", value));
      frame.values[static_cast<size_t>(fap - 1)] = value;
    }
    if (counts.greta_extra) {
      tokens.Next(token);
      int32_t ignored = 0;
      FBA_RETURN_IF_ERROR(ParseValue(token, number, "the value of mask entry 69", ignored));
    }
    return Status::Ok();
  }

  Status Finish() {
    if (frames_ == 0 && (result_.headerless || result_.declared_frames > 0)) {
      return Error(header_line_, (result_.headerless ? std::string("expected mask and value lines")
                                                     : "header declares " + std::to_string(result_.declared_frames) +
                                                           " frames; expected mask and value lines") +
                                     ", found end of file");
    }
    if (!result_.headerless && frames_ != result_.declared_frames) {
      Warn(header_line_, text::DeclaredFramesMismatch(result_.declared_frames, frames_));
    }
    return Status::Ok();
  }

  enum class Expect { kFirstLine, kMask, kValues };

  const FapReadOptions& options_;
  FapReadResult result_;  // header and warnings; the frames go to the caller one by one
  text::Diagnostics diagnostics_;
  Expect expect_ = Expect::kFirstLine;
  FapFrame pending_;  // the frame whose mask line has been read
  ValueCounts counts_;
  int64_t mask_line_ = 0;
  int64_t frames_ = 0;
  int64_t header_line_ = 1;
  bool warned_greta_mask_ = false;
  bool warned_greta_extra_ = false;
  bool warned_float_ = false;
  bool warned_one_value_ = false;
};

// The line splitter feeding the parser: the whole reader, on the text available so far. An
// error is final: every later call returns it again.
class FapScanner {
 public:
  explicit FapScanner(FapReadOptions options) : options_(std::move(options)), parser_(options_) {}
  FapScanner(const FapScanner&) = delete;
  FapScanner& operator=(const FapScanner&) = delete;

  // `text` is the input not consumed yet (`final`: no more will come); `consumed` says how
  // much of it this call used.
  Result<FapReadEvent> Next(std::string_view text, bool final, size_t& consumed, FapFrame& frame) {
    consumed = 0;
    if (!failure_.ok()) return failure_;
    if (ended_) return FapReadEvent::kEndOfFile;
    if (!started_) {
      // A UTF-8 byte order mark before the first line is dropped (wait for three bytes).
      if (!final && text.size() < text::kUtf8Bom.size() && text::kUtf8Bom.substr(0, text.size()) == text)
        return FapReadEvent::kNeedMoreData;
      started_ = true;
      if (Status st = parser_.CheckOptions(); !st.ok()) return Fail(std::move(st));
      if (text.substr(0, text::kUtf8Bom.size()) == text::kUtf8Bom) consumed = text::kUtf8Bom.size();
    }
    for (;;) {
      size_t used = 0;
      text::TextLine line;
      const auto got = splitter_.Next(text.substr(consumed), final, /*skip_comments=*/true, used, line);
      consumed += used;
      switch (got) {
        case text::LineSplitter::Got::kNeedMore:
          return FapReadEvent::kNeedMoreData;
        case text::LineSplitter::Got::kTooLong:
          return Fail(parser_.LineTooLong(splitter_.too_long_line()));
        case text::LineSplitter::Got::kEnd:
          if (Status st = parser_.End(splitter_.physical_lines()); !st.ok()) return Fail(std::move(st));
          ended_ = true;
          return FapReadEvent::kEndOfFile;
        case text::LineSplitter::Got::kLine: {
          Result<bool> completed = parser_.Line(line.text, line.number, frame);
          if (!completed.ok()) return Fail(completed.status());
          if (*completed) return FapReadEvent::kFrame;
          break;
        }
      }
    }
  }

  FapParser& parser() { return parser_; }
  const FapParser& parser() const { return parser_; }

 private:
  Result<FapReadEvent> Fail(Status status) {
    failure_ = std::move(status);
    return failure_;
  }

  FapReadOptions options_;  // the parser refers to it
  text::LineSplitter splitter_{kMaxFapLineBytes};
  FapParser parser_;
  Status failure_;
  bool started_ = false;
  bool ended_ = false;
};

// Beyond these the players fail: Greta's disk reader keeps FAP 1 and 2 fields in arrays of
// 8000 frames on the stack (SEMAINE-3.1 @ 7e21c23b, Greta FAPData.cpp ReadFapFile); VREng
// keeps the frame count and frame numbers in 16 bits (philippedax/vreng, src/model/bap.cpp).
constexpr int64_t kGretaHighLevelFrames = 8000;
constexpr int64_t kVrengMaxFrames = 65535;

std::string FormatRate(double fps) {
  std::array<char, 32> buf{};
  const auto end = std::to_chars(buf.data(), buf.data() + buf.size(), fps).ptr;
  return std::string(buf.data(), end);
}

}  // namespace

Result<FapReadResult> ReadFapText(std::string_view text, const FapReadOptions& options) {
  FapScanner scanner(options);
  std::vector<FapFrame> frames;
  FapFrame frame;
  size_t pos = 0;
  for (;;) {
    size_t used = 0;
    FBA_ASSIGN_OR_RETURN(const FapReadEvent event, scanner.Next(text.substr(pos), true, used, frame));
    pos += used;
    if (event == FapReadEvent::kEndOfFile) break;
    if (frames.empty()) {
      frames.reserve(static_cast<size_t>(std::min<int64_t>(scanner.parser().header().declared_frames,
                                                           static_cast<int64_t>(text.size() / kMinBytesPerFrame) + 1)));
    }
    frames.push_back(frame);
  }
  FapReadResult result = scanner.parser().TakeHeader();
  result.track.frames = std::move(frames);
  return result;
}

Result<FapReadResult> ReadFapFile(const std::string& path, FapReadOptions options) {
  FBA_ASSIGN_OR_RETURN(std::string text, ReadWholeFile(path));
  options.source_name = path;
  return ReadFapText(text, options);
}

std::string FapHeaderName(std::string_view name) {
  std::string out(name);
  if (out.size() > kMaxFapHeaderName) {
    size_t cut = kMaxFapHeaderName;
    while (cut > 0 && (static_cast<unsigned char>(out[cut]) & 0xC0) == 0x80) --cut;  // not inside a character
    out.resize(cut);
  }
  for (char& c : out) {
    const auto u = static_cast<unsigned char>(c);
    if (u <= 0x20 || u == 0x7F) c = '_';
  }
  return out.empty() ? "fba" : out;
}

std::vector<std::string> FapPlayerWarnings(const FapTrack& track, std::string_view file_name,
                                           std::string_view rate_option) {
  std::vector<std::string> warnings;
  const std::string prefix = std::string(file_name) + ": ";
  if (track.fps != std::floor(track.fps)) {
    const std::string rate = FormatRate(track.fps);
    warnings.push_back(prefix + "frame rate " + rate +
                       " is not a whole number: Greta reads the rate as an integer and loads no frames, Xface "
                       "truncates it to " + std::to_string(static_cast<int>(track.fps)) + " frames/s; " +
                       std::string(rate_option) + " writes a whole rate");
  }
  for (size_t i = 0; i < track.frames.size(); ++i) {
    if (track.frames[i].frame_number == static_cast<int64_t>(i)) continue;
    warnings.push_back(prefix + "frame " + std::to_string(i) + " is numbered " +
                       std::to_string(track.frames[i].frame_number) + ", not " + std::to_string(i) +
                       ": Xface indexes its frames by number and crashes past the count, VREng waits for numbers "
                       "that do not come; those players need the numbers 0.." +
                       std::to_string(track.frames.size() - 1) + " in order");
    break;
  }
  for (size_t i = static_cast<size_t>(kGretaHighLevelFrames); i < track.frames.size(); ++i) {
    if (!track.frames[i].has(1) && !track.frames[i].has(2)) continue;
    warnings.push_back(prefix + "frame " + std::to_string(i) + " carries FAP 1/2: Greta's disk reader keeps their fields " +
                       "in " + std::to_string(kGretaHighLevelFrames) + "-frame arrays and overflows them");
    break;
  }
  if (static_cast<int64_t>(track.frames.size()) > kVrengMaxFrames) {
    warnings.push_back(prefix + std::to_string(track.frames.size()) + " frames: VREng counts frames in 16 bits (at most " +
                       std::to_string(kVrengMaxFrames) + ")");
  }
  return warnings;
}

struct FapStreamReader::Impl {
  explicit Impl(FapReadOptions options) : scanner(std::move(options)) {}
  FapScanner scanner;
  std::string buffer;  // the input not consumed yet starts at `pos`
  size_t pos = 0;
  bool end = false;
};

FapStreamReader::FapStreamReader(FapReadOptions options) : impl_(std::make_unique<Impl>(std::move(options))) {}
FapStreamReader::~FapStreamReader() = default;
FapStreamReader::FapStreamReader(FapStreamReader&&) noexcept = default;
FapStreamReader& FapStreamReader::operator=(FapStreamReader&&) noexcept = default;

void FapStreamReader::Push(std::string_view bytes) {
  Impl& s = *impl_;
  if (s.end) return;
  if (s.pos > 0 && s.pos >= s.buffer.size() / 2) {  // amortised: each byte moves at most once more
    s.buffer.erase(0, s.pos);
    s.pos = 0;
  }
  s.buffer.append(bytes);
}

void FapStreamReader::PushEnd() { impl_->end = true; }

Result<FapReadEvent> FapStreamReader::Next(FapFrame& frame) {
  Impl& s = *impl_;
  size_t used = 0;
  Result<FapReadEvent> event = s.scanner.Next(std::string_view(s.buffer).substr(s.pos), s.end, used, frame);
  s.pos += used;
  return event;
}

bool FapStreamReader::header_read() const { return impl_->scanner.parser().header_read(); }
const FapTrack& FapStreamReader::header() const { return impl_->scanner.parser().header().track; }
bool FapStreamReader::headerless() const { return impl_->scanner.parser().header().headerless; }
int64_t FapStreamReader::declared_frames() const { return impl_->scanner.parser().header().declared_frames; }
const std::vector<std::string>& FapStreamReader::warnings() const {
  return impl_->scanner.parser().header().warnings;
}

std::string WriteFapText(const FapTrack& track) {
  std::string out = "2.1 " + FapHeaderName(track.name) + " " + FormatRate(track.fps) + " ";
  text::AppendInt(out, static_cast<int64_t>(track.frames.size()));
  out += '\n';
  out.reserve(out.size() + track.frames.size() * (2 * kNumFaps + 8 * kNumFaps));
  // Every mask and value line ends with one blank: Greta's network reader (ReadFapBuffer) steps
  // from value to value by searching the next blank, so without it the last entry of a line
  // runs into the next line.
  for (const FapFrame& frame : track.frames) {
    for (int fap = 1; fap <= kNumFaps; ++fap) {
      out += frame.has(fap) ? '1' : '0';
      out += ' ';
    }
    out += '\n';
    text::AppendInt(out, frame.frame_number);
    if (frame.has(1)) {
      for (int v : {frame.viseme.select1, frame.viseme.select2, frame.viseme.blend, frame.viseme.def}) {
        out += ' ';
        text::AppendInt(out, v);
      }
    }
    if (frame.has(2)) {
      const ExpressionParams& e = frame.expression;
      for (int v : {e.select1, e.intensity1, e.select2, e.intensity2, e.init_face, e.def}) {
        out += ' ';
        text::AppendInt(out, v);
      }
    }
    for (int fap = kFirstLowLevelFap; fap <= kNumFaps; ++fap) {
      if (!frame.has(fap)) continue;
      out += ' ';
      text::AppendInt(out, frame.value(fap));
    }
    out += " \n";
  }
  return out;
}

}  // namespace fba
