// The codec calls of the module, shared by the face functions (module.cpp) and the body ones
// (py_body.cpp): the string arguments, and encoding / decoding with the GIL released, the
// library's warnings issued and its error raised.
#pragma once

#include <pybind11/pybind11.h>

#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <utility>

#include "codec/decoder.h"
#include "codec/encoder.h"
#include "fba/bap_table.h"
#include "tools/python/py_track.h"

namespace fba::python {

// The encoder's and decoder's string arguments; ValueError for any other name.
inline BqpTable BqpTableArgument(const std::string& name) {  // "reference", "standard"
  const auto table = BqpTableByName(name);
  if (!table) throw py::value_error("bqp_table: expected 'reference' or 'standard', got '" + name + "'");
  return *table;
}

inline codec::RangeChoice RangesArgument(const std::string& name) {  // "tight", "full", "defaults"
  static const std::map<std::string, codec::RangeChoice> kRanges = {
      {"tight", codec::RangeChoice::kTight}, {"full", codec::RangeChoice::kFull},
      {"defaults", codec::RangeChoice::kDefaults}};
  const auto range = kRanges.find(name);
  if (range == kRanges.end()) throw py::value_error("ranges: expected 'tight', 'full' or 'defaults', got '" + name + "'");
  return range->second;
}

// Runs `encode` (returning Result<codec::EncodedStream>) without the GIL; the stream's bytes.
template <typename Encode>
py::bytes EncodeWithoutGil(Encode&& encode) {
  std::optional<Result<codec::EncodedStream>> encoded;
  {
    py::gil_scoped_release unlocked;
    encoded.emplace(std::forward<Encode>(encode)());
  }
  const codec::EncodedStream stream = ValueOrRaise(std::move(*encoded));
  Warn(stream.warnings);
  return py::bytes(reinterpret_cast<const char*>(stream.bytes.data()), stream.bytes.size());
}

// The decoder's options for bytes handed in from Python.
inline codec::DecoderOptions DecoderOptionsFor(bool resync, bool lr_copy) {
  codec::DecoderOptions options;
  options.source_name = "<bytes>";
  options.resync = resync;
  options.lr_copy = lr_copy;
  return options;
}

// A whole stream decoded without the GIL; raises the error that stopped it.
inline codec::DecodeResult DecodeWithoutGil(std::string_view bytes, const codec::DecoderOptions& options) {
  codec::DecodeResult result;
  {
    py::gil_scoped_release unlocked;
    result = codec::DecodeStream(bytes, options);
  }
  Warn(result.warnings);
  ThrowIfError(result.error);
  return result;
}

}  // namespace fba::python
