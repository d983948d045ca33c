// FapStreamReader: .fap text read as it arrives. Whatever the chunking, it gives exactly what
// ReadFapText gives (frames, header, warnings, the error), frames leave as soon as their value
// line ends, and a stream never makes it keep more than one line of data.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "fap_test_text.h"
#include "fba/fap_file.h"
#include "test_support.h"

namespace fba {
namespace {

using testing::Mask;
using testing::Named;

// What a reader produced: the track (header + frames), the warnings, or the error.
struct Outcome {
  bool ok = false;
  std::string error;
  FapTrack track;
  std::vector<std::string> warnings;
  bool headerless = false;
  int64_t declared = 0;
};

Outcome Whole(const std::string& text, const FapReadOptions& options) {
  Outcome o;
  auto r = ReadFapText(text, options);
  if (!r.ok()) {
    o.error = r.status().message();
    return o;
  }
  o.ok = true;
  o.track = r->track;
  o.warnings = r->warnings;
  o.headerless = r->headerless;
  o.declared = r->declared_frames;
  return o;
}

// Feeds `text` in the chunks `next_size` asks for, pulling every frame as soon as it is ready.
Outcome Streamed(const std::string& text, const FapReadOptions& options, const std::function<size_t()>& next_size) {
  Outcome o;
  FapStreamReader reader(options);
  size_t pos = 0;
  FapFrame frame;
  for (;;) {
    auto event = reader.Next(frame);
    if (!event.ok()) {
      o.error = event.status().message();
      auto again = reader.Next(frame);  // an error is final
      EXPECT_FALSE(again.ok());
      if (!again.ok()) {
        EXPECT_EQ(again.status().message(), o.error);
      }
      return o;
    }
    if (*event == FapReadEvent::kEndOfFile) break;
    if (*event == FapReadEvent::kFrame) {
      o.track.frames.push_back(frame);
      continue;
    }
    if (pos == text.size()) {
      reader.PushEnd();
      continue;
    }
    const size_t n = std::min(text.size() - pos, std::max<size_t>(1, next_size()));
    reader.Push(std::string_view(text).substr(pos, n));
    pos += n;
  }
  o.ok = true;
  const std::vector<FapFrame> frames = std::move(o.track.frames);
  o.track = reader.header();
  o.track.frames = frames;
  o.warnings = reader.warnings();
  o.headerless = reader.headerless();
  o.declared = reader.declared_frames();
  return o;
}

void ExpectSame(const Outcome& whole, const Outcome& streamed, const std::string& what) {
  SCOPED_TRACE(what);
  ASSERT_EQ(whole.ok, streamed.ok) << whole.error << " | " << streamed.error;
  EXPECT_EQ(whole.error, streamed.error);
  EXPECT_TRUE(whole.track == streamed.track);
  EXPECT_EQ(whole.warnings, streamed.warnings);
  EXPECT_EQ(whole.headerless, streamed.headerless);
  EXPECT_EQ(whole.declared, streamed.declared);
}

// Every chunk size from 1 to 9 bytes, the whole text at once, and seeded random splits.
void ExpectSameForEverySplit(const std::string& text, const std::string& name = "s.fap") {
  const FapReadOptions options = Named(name);
  const Outcome whole = Whole(text, options);
  for (size_t size = 1; size <= 9; ++size)
    ExpectSame(whole, Streamed(text, options, [size] { return size; }), "chunks of " + std::to_string(size));
  ExpectSame(whole, Streamed(text, options, [&] { return text.size(); }), "one chunk");
  std::mt19937 rng(12345);
  for (int round = 0; round < 20; ++round)
    ExpectSame(whole, Streamed(text, options, [&] { return static_cast<size_t>(rng() % 300); }),
               "random round " + std::to_string(round));
}

TEST(FapStreamReader, EveryQuirkReadsTheSameInAnyChunks) {
  const std::string m = Mask({3, 4});
  const std::vector<std::string> texts = {
      "2.1 plain 25 2\n" + m + "\n0 10 20\n" + m + "\n1 11 21\n",
      "\xEF\xBB\xBF" "2.1 bom 25 1\r\n" + m + "\r\n0 1 2\r\n",                 // BOM and CRLF
      "2.1 cr 25 2\r" + m + "\r0 1 2\r\r" + m + "\r1 3 4",                     // lone CRs, no final newline
      "# lead\n#\n\n2.1 C:\\path with spaces\\x 12.5 1\n  # mid\n" + m + " \t\n0 1.6 -2\n",  // comments, float
      m + "\n0 5 6\n" + m + "\n1 7 8\n",                                        // headerless
      "42\n" + m + "\n0 5 6\n",                                                 // message label
      "2.1 greta 25 1\n" + Mask({1, 2, 3}) + " 0\n0 7 3 9\n",                  // 69 entries, one-value FAP 1/2
      "2.0 n 25 5\n" + m + "\n0 1 2\n",                                         // declared count differs
      "3.7 odd 25 1\n" + m + "\n0 1 2\n",                                       // unknown version
      "2.1 n 25 1\n" + m + "\n0 1 2\n#" + std::string(5000, 'c'),             // long comment at the end
  };
  for (size_t i = 0; i < texts.size(); ++i) {
    SCOPED_TRACE("text " + std::to_string(i));
    ExpectSameForEverySplit(texts[i]);
  }
}

TEST(FapStreamReader, EveryErrorIsTheSameInAnyChunks) {
  const std::string m = Mask({3});
  const std::vector<std::string> texts = {
      "",
      "\n\n# only comments\n",
      "\r#",                                                    // a comment ending with the text
      "2.1 n 25 1\n",
      "2.1 n 25 1\n" + m + "\n",
      "2.1 n 25 1\n" + m + "\n0 1 2\n",
      "2.1 n 25 1\n" + m + "\n0 x\n",
      "2.1 n 0 1\n" + m + "\n0 1\n",
      "2.1 n 25 1\n0 0 1\n0 1\n",
      "2.1 n 25 1\n" + m + "\n0 " + std::string(kMaxFapLineBytes, '9') + "\n",  // past the line limit
      "2.1 n 25 1\n" + std::string(kMaxFapLineBytes + 10, ' ') + "#\n",         // blanks past it, then '#'
  };
  for (size_t i = 0; i < texts.size(); ++i) {
    SCOPED_TRACE("text " + std::to_string(i));
    const FapReadOptions options = Named("e.fap");
    const Outcome whole = Whole(texts[i], options);
    EXPECT_FALSE(whole.ok);
    for (size_t size : {size_t{1}, size_t{7}, size_t{4096}, texts[i].size()}) {
      if (size > 0) ExpectSame(whole, Streamed(texts[i], options, [size] { return size; }), std::to_string(size));
    }
  }
}

TEST(FapStreamReader, AFrameLeavesAsSoonAsItsValueLineEnds) {
  const std::string m = Mask({3});
  FapStreamReader reader(Named("live"));
  FapFrame frame;
  reader.Push("2.1 live 25 1000\n" + m + "\n0 12");
  auto event = reader.Next(frame);
  ASSERT_TRUE(event.ok());
  EXPECT_EQ(*event, FapReadEvent::kNeedMoreData);  // "0 12" may go on: "0 123"
  EXPECT_TRUE(reader.header_read());
  EXPECT_EQ(reader.header().name, "live");
  EXPECT_EQ(reader.header().fps, 25);
  reader.Push("3\n");
  event = reader.Next(frame);
  ASSERT_TRUE(event.ok());
  ASSERT_EQ(*event, FapReadEvent::kFrame);
  EXPECT_EQ(frame.value(3), 123);
  event = reader.Next(frame);
  ASSERT_TRUE(event.ok());
  EXPECT_EQ(*event, FapReadEvent::kNeedMoreData);
  reader.PushEnd();
  event = reader.Next(frame);
  ASSERT_TRUE(event.ok());
  EXPECT_EQ(*event, FapReadEvent::kEndOfFile);
  ASSERT_EQ(reader.warnings().size(), 1u);  // 1 of 1000 declared frames
  EXPECT_NE(reader.warnings()[0].find("live:1: header declares 1000 frames"), std::string::npos);
}

TEST(FapStreamReader, ACrAtTheEndOfAChunkWaitsForItsLf) {
  // "\r" then "\n" in the next chunk is one line end: the value line is physical line 3.
  const std::string m = Mask({3});
  FapStreamReader reader(Named("crlf"));
  FapFrame frame;
  reader.Push("2.1 n 25 1\r\n" + m + "\r");
  auto event = reader.Next(frame);
  ASSERT_TRUE(event.ok());
  EXPECT_EQ(*event, FapReadEvent::kNeedMoreData);
  reader.Push("\n0 x\r\n");
  event = reader.Next(frame);
  ASSERT_FALSE(event.ok());
  EXPECT_EQ(event.status().message().rfind("crlf:3: expected an integer for FAP 3", 0), 0u) << event.status().message();
}

TEST(FapStreamReader, AnEndlessLineIsRefusedBeforeItEnds) {
  // Constant memory: past kMaxFapLineBytes without a line end the reader stops waiting.
  FapStreamReader reader(Named("endless"));
  FapFrame frame;
  reader.Push("2.1 n 25 1\n" + Mask({3}) + "\n0 ");
  const std::string digits(64 * 1024, '7');
  Result<FapReadEvent> event = FapReadEvent::kNeedMoreData;
  size_t pushed = 0;
  while (event.ok() && *event == FapReadEvent::kNeedMoreData && pushed <= 2 * kMaxFapLineBytes) {
    reader.Push(digits);
    pushed += digits.size();
    event = reader.Next(frame);
  }
  ASSERT_FALSE(event.ok());
  EXPECT_EQ(event.status().message(), "endless:3: expected a line of at most 1048576 bytes, found a longer one");
  EXPECT_LE(pushed, kMaxFapLineBytes + digits.size());
}

TEST(FapStreamReader, AnEndlessCommentIsDroppedAsItArrives) {
  FapStreamReader reader(Named("talk"));
  FapFrame frame;
  reader.Push("2.1 n 25 1\n# ");
  const std::string words(64 * 1024, 'w');
  for (int i = 0; i < 64; ++i) {  // 4 MB of comment
    reader.Push(words);
    auto event = reader.Next(frame);
    ASSERT_TRUE(event.ok()) << event.status().message();
    ASSERT_EQ(*event, FapReadEvent::kNeedMoreData);
  }
  reader.Push("\n" + Mask({3}) + "\n0 5\n");
  reader.PushEnd();
  auto event = reader.Next(frame);
  ASSERT_TRUE(event.ok()) << event.status().message();
  ASSERT_EQ(*event, FapReadEvent::kFrame);
  EXPECT_EQ(frame.value(3), 5);
}

TEST(FapStreamReader, CorpusFilesReadTheSameInAnyChunks) {
  FBA_REQUIRE_SHARED();
  int files = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(testing::CorpusDir() / "fap")) {
    if (entry.path().extension() != ".fap") continue;
    std::ifstream in(entry.path(), std::ios::binary);
    const std::string text((std::istreambuf_iterator<char>(in)), {});
    const FapReadOptions options = Named(entry.path().filename().string());
    const Outcome whole = Whole(text, options);
    std::mt19937 rng(static_cast<uint32_t>(text.size()));
    ExpectSame(whole, Streamed(text, options, [&] { return static_cast<size_t>(1 + rng() % 97); }),
               entry.path().string());
    ++files;
  }
  EXPECT_GT(files, 10);
}

}  // namespace
}  // namespace fba
