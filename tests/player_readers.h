// How the .fap readers of the players people use take a file, restated from their behaviour
// (issue 17; Xface XFace/src/XFace/FapFile.cpp, Greta's C++ FAPData.cpp in SEMAINE-3.1, VREng
// src/model/bap.cpp), so that tests can check that the files the tools write play right there.
// These are test oracles written for this project, not the players' code.
#pragma once

#include <array>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

namespace fba::testing {

inline constexpr int kPlayerFaps = 68;

// One frame as a player holds it: the mask and the low-level values (FAPs 1 and 2 as 0/1).
struct PlayerFrame {
  std::array<int, kPlayerFaps> mask{};
  std::array<double, kPlayerFaps> value{};
};

struct PlayerRead {
  std::string error = {};  // empty when the player reads the file as the header says
  double fps = 0;     // as the player keeps it
  int64_t frames = 0;
  std::vector<PlayerFrame> by_frame = {};  // indexed as the player indexes them
};

// Xface: `>>` reads version, the name (one token), fps (kept as a short) and the count; frames go
// into an array of `count` entries at the index the value line's frame number gives (a number
// outside it is a crash); values outside the mask are 0.
inline PlayerRead XfaceRead(const std::string& text) {
  PlayerRead r;
  std::istringstream in(text);
  float version = 0, fps = 0;
  std::string name;
  int64_t count = -1;
  if (!(in >> version >> name >> fps >> count) || count < 0) return {"header does not read as version name fps count"};
  r.fps = static_cast<short>(fps);
  r.frames = count;
  r.by_frame.resize(static_cast<size_t>(count));
  for (int64_t k = 0; k < count; ++k) {
    PlayerFrame f;
    for (int& m : f.mask)
      if (!(in >> m)) return {"mask of frame " + std::to_string(k) + " is short"};
    int64_t row = -1;
    if (!(in >> row) || row < 0 || row >= count)
      return {"frame " + std::to_string(k) + " is numbered " + std::to_string(row) + ": outside 0.." +
              std::to_string(count - 1) + " (Xface crashes)"};
    for (int i = 0; i < kPlayerFaps; ++i) {
      if (!f.mask[static_cast<size_t>(i)]) continue;
      const int fields = i == 0 ? 4 : i == 1 ? 6 : 1;
      std::string token;
      for (int j = 0; j < fields; ++j)
        if (!(in >> token)) return {"values of frame " + std::to_string(k) + " are short"};
      f.value[static_cast<size_t>(i)] = i < 2 ? 1 : std::atof(token.c_str());
    }
    r.by_frame[static_cast<size_t>(row)] = f;
  }
  return r;
}

// Greta's disk reader: `%s` for the version, then "%s %d %d" for name, fps and count (a rate
// that is not an integer stops the count from reading: 0 frames); frames in file order.
inline PlayerRead GretaDiskHeader(const std::string& text) {
  PlayerRead r;
  float version = 0;
  char name[256] = {};
  int fps = 0, count = 0;
  const int got = std::sscanf(text.c_str(), "%f %255s %d %d", &version, name, &fps, &count);
  if (got != 4) r.error = "header reads " + std::to_string(got) + " of 4 fields";
  r.fps = fps;
  r.frames = count;
  return r;
}

// Greta's network reader: the header with sscanf, then a pointer that steps over each entry by
// searching the next blank (and over each line end by searching the next '\n'). FAP 1 and 2 are
// one value each there, so only files without them are read by this model.
inline PlayerRead GretaBufferRead(const std::string& text) {
  PlayerRead r = GretaDiskHeader(text);
  if (!r.error.empty()) return r;
  const char* p = text.c_str();
  auto to_line_end = [&] {
    while (*p != '\n' && *p != 0) ++p;
    if (*p) ++p;
  };
  auto past_blank = [&] {
    while (*p != ' ' && *p != 0) ++p;
    if (*p) ++p;
  };
  to_line_end();
  for (int64_t k = 0; k < r.frames; ++k) {
    PlayerFrame f;
    for (int i = 0; i < kPlayerFaps; ++i) {
      if (std::sscanf(p, "%d", &f.mask[static_cast<size_t>(i)]) != 1) return {"mask of frame " + std::to_string(k)};
      past_blank();
    }
    to_line_end();
    int number = 0;
    if (std::sscanf(p, "%d", &number) != 1) return {"frame number of frame " + std::to_string(k)};
    past_blank();
    for (int i = 0; i < kPlayerFaps; ++i) {
      if (!f.mask[static_cast<size_t>(i)]) continue;
      int v = 0;
      if (std::sscanf(p, "%d", &v) != 1) return {"value of frame " + std::to_string(k)};
      f.value[static_cast<size_t>(i)] = v;
      past_blank();
    }
    to_line_end();
    r.by_frame.push_back(f);
  }
  return r;
}

// VREng: the header line split at blanks; its fourth token is the frame count.
inline std::optional<int64_t> VrengHeaderFrames(const std::string& text) {
  const std::string line = text.substr(0, text.find('\n'));
  std::vector<std::string> tokens;
  std::string token;
  std::istringstream in(line);
  while (in >> token) tokens.push_back(token);
  if (tokens.size() != 4 || line.back() == ' ') return std::nullopt;
  return std::atoll(tokens[3].c_str());
}

}  // namespace fba::testing
