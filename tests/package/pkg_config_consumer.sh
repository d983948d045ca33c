#!/bin/sh
# The consumer's sources built with pkg-config instead of CMake, against the install at $1.
# Usage: pkg_config_consumer.sh PREFIX SOURCE_DIR WORK_DIR CXX [FLAGS]
set -eu
prefix=$1 src=$2 work=$3 cxx=$4 flags=${5:-}
export PKG_CONFIG_PATH="$prefix/lib/pkgconfig"
unset PKG_CONFIG_LIBDIR 2>/dev/null || true
mkdir -p "$work"

# The layering rule, as pkg-config carries it: the codec requires the core only, never FFmpeg.
requires=$(pkg-config --print-requires fba-codec)
[ "$requires" = "fba-core" ] || { echo "fba-codec requires '$requires', expected 'fba-core'"; exit 1; }
case "$(pkg-config --libs fba-codec)" in *avcodec*) echo "fba-codec links FFmpeg"; exit 1 ;; esac

# shellcheck disable=SC2046,SC2086
$cxx -std=c++20 $flags "$src/codec_round_trip.cpp" -o "$work/codec_round_trip" $(pkg-config --cflags --libs fba-codec)
"$work/codec_round_trip"
# shellcheck disable=SC2046,SC2086
$cxx -std=c++20 $flags "$src/synth_and_render.cpp" -o "$work/synth_and_render" $(pkg-config --cflags --libs fba)
"$work/synth_and_render" "$work/joy.y4m"
