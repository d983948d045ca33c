# fba_synthesis -> fba_core only: emotion profiles (Raouzaiou, Tsapatsoulis, Kollias), the
# Whissell emotion wheel, keyframe timelines and FAP track synthesis; recognition (the same
# profiles, inverted) and what the analysis side sends (Figure 1).
add_library(fba_synthesis STATIC
  archetype_data.cpp
  emotion_resolve.cpp
  emotion_words.cpp
  profile.cpp
  recognize.cpp
  send.cpp
  synthesize.cpp
  text_lines.cpp
  timeline.cpp
)
target_link_libraries(fba_synthesis PUBLIC fba_core)
fba_install_library(fba_synthesis synthesis)
# Same seed, same bytes on every platform: forbid fused multiply-add contraction (clang
# contracts by default on some targets), so every product and sum rounds as written.
target_compile_options(fba_synthesis PRIVATE -ffp-contract=off)
