#include "synthesis/recognize.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "fba/fap_table.h"

namespace fba::synthesis {
namespace {

constexpr int kGoldenIterations = 40;  // shrinks the bracket by 0.618^40 ~ 4e-9
constexpr int kBlendSteps = 10;        // blends at secondary weights 0.1, 0.2, ..., 0.9

double RampOf(double low, double high) { return std::max(0.5 * (high - low), 0.5); }

double Trapezoid(double low, double high, double ramp, double value) {
  if (value < low) return std::max(0.0, 1.0 - (low - value) / ramp);
  if (value > high) return std::max(0.0, 1.0 - (value - high) / ramp);
  return 1.0;
}

// The t = a_profile / a interval on which value * t lies in [low, high] (G > 0; swapped for G < 0).
void ScaleInterval(double value, double low, double high, double& from, double& to) {
  from = low / value;
  to = high / value;
  if (value < 0) std::swap(from, to);
}

}  // namespace

double RangeMembership(const FapRange& range, double value) {
  return Trapezoid(range.low, range.high, RampOf(range.low, range.high), value);
}

int LipCounterpart(int fap) {
  if (fap >= 4 && fap <= 13) return fap + 47;
  if (fap >= 51 && fap <= 60) return fap - 47;
  return 0;
}

std::string_view LabelName(int label) { return label == kNone ? "none" : ExpressionName(label); }

int HysteresisFrames(double seconds, double fps) {
  const double frames = std::ceil(std::max(0.0, seconds) * std::max(fps, 0.0) - 1e-9);
  return static_cast<int>(std::clamp(frames, 2.0, 1e6));
}

Result<Recognizer> Recognizer::Create(const ProfileSet& profiles, const WordTable& words,
                                      const RecognizerOptions& options) {
  if (!(options.threshold >= 0 && options.threshold <= 1)) {
    char found[64];
    std::snprintf(found, sizeof found, "%g", options.threshold);
    return InvalidArgument(std::string("threshold: expected a belief in [0, 1], found ") + found);
  }
  if (!(options.min_measured_fraction > 0 && options.min_measured_fraction <= 1))
    return InvalidArgument("the share of a profile's FAPs that must be measured must be in (0, 1]");
  if (!(options.hysteresis_seconds >= 0 && options.hysteresis_seconds <= 60))
    return InvalidArgument("hysteresis must be 0..60 seconds");
  return Recognizer(profiles, words, options);
}

void Recognizer::Compile(const Profile& profile, Candidate candidate) {
  CompiledProfile compiled;
  compiled.archetype = candidate.archetype;
  compiled.activation = candidate.activation;
  for (const FapRange& range : profile.ranges) {
    CompiledRange c;
    c.fap = range.fap;
    // A counterpart stands in only when the profile does not hold it itself.
    const int counterpart = LipCounterpart(range.fap);
    c.stand_in = options_.lip_stand_ins && counterpart && !profile.find(counterpart) ? counterpart : 0;
    c.low = range.low;
    c.high = range.high;
    c.ramp = RampOf(range.low, range.high);
    c.centre = range.mid();
    const double length = std::max(range.length(), 1.0);
    c.inv_length_sq = 1.0 / (length * length);
    compiled.ranges.push_back(c);
    expressive_faps_.set(static_cast<size_t>(c.fap - 1));
    if (c.stand_in) expressive_faps_.set(static_cast<size_t>(c.stand_in - 1));
  }
  compiled_.push_back(std::move(compiled));
  candidates_.push_back(std::move(candidate));
}

Recognizer::Recognizer(const ProfileSet& profiles, const WordTable& words, const RecognizerOptions& options)
    : profiles_(profiles), words_(words), options_(options) {
  const auto& all = profiles_.all();
  for (size_t i = 0; i < all.size(); ++i) {
    Candidate candidate;
    candidate.name = all[i].name;
    candidate.archetype = all[i].archetype;
    candidate.profile = static_cast<int>(i);
    candidate.activation = all[i].activation;
    Compile(all[i], candidate);
  }
  if (options_.wheel_blends) {
    // Neighbouring archetypes in wheel order; each blend exactly as ResolveEmotion makes it for an
    // angle between them, per unit of activation: w_P (a / a_P) P + w_S (a / a_S) S at a = 1.
    std::array<int, kNumArchetypes> order = {1, 2, 3, 4, 5, 6};
    std::sort(order.begin(), order.end(),
              [&](int x, int y) { return ArchetypeAngle(x, options_.angles) < ArchetypeAngle(y, options_.angles); });
    for (size_t k = 0; k < order.size(); ++k) {
      const int below = order[k], above = order[(k + 1) % order.size()];
      const double from = ArchetypeAngle(below, options_.angles);
      double span = ArchetypeAngle(above, options_.angles) - from;
      if (span <= 0) span += 360;
      if (span <= 2 * kCategoryHalfBand) continue;  // the two bands touch: no blend between them
      const Profile& p = profiles_.Primary(below);
      const Profile& q = profiles_.Primary(above);
      for (int step = 1; step < kBlendSteps; ++step) {
        const double w = static_cast<double>(step) / kBlendSteps;
        Candidate candidate;
        candidate.primary = below;
        candidate.secondary = above;
        candidate.secondary_weight = w;
        candidate.archetype = w > 0.5 ? above : below;
        candidate.activation = 1;
        candidate.angle = std::fmod(from + kCategoryHalfBand + w * (span - 2 * kCategoryHalfBand), 360.0);
        char name[96];
        std::snprintf(name, sizeof name, "%s+%s %.2f", std::string(ExpressionName(below)).c_str(),
                      std::string(ExpressionName(above)).c_str(), w);
        candidate.name = name;
        Compile(BlendProfiles(ScaleProfile(p, 1 / p.activation), 1 - w, ScaleProfile(q, 1 / q.activation), w),
                candidate);
      }
    }
  }
  const auto& all_words = words_.all();
  for (size_t i = 0; i < all_words.size(); ++i) {
    const EmotionWord& word = all_words[i];
    if (!word.activation) continue;
    const WordCategories categories = CategoriesOf(word, options_.angles);
    if (categories.primary && !categories.secondary)
      category_words_[static_cast<size_t>(categories.primary)].emplace_back(*word.activation, static_cast<int>(i));
  }
  for (auto& list : category_words_) std::stable_sort(list.begin(), list.end(), [](const auto& a, const auto& b) {
      return a.first < b.first;
    });
}

int Recognizer::NearestWord(int archetype, double activation) const {
  if (!IsArchetype(archetype)) return -1;
  int best = -1;
  double best_distance = 1e300;
  for (const auto& [word_activation, index] : category_words_[static_cast<size_t>(archetype)]) {
    const double distance = std::abs(word_activation - activation);
    if (distance < best_distance) best = index, best_distance = distance;
  }
  return best;
}

ProfileMatch Recognizer::Match(size_t candidate, const FapFrame& frame) const {
  if (candidate >= compiled_.size()) return {};
  return MatchCompiled(compiled_[candidate], frame);
}

// The degree of a profile scaled to activation a is prod_j mu_j(G_j) with every range multiplied
// by a / a_p. The trapezoid scales with its range, so this equals prod_j mu_j(G_j * t) against the
// unscaled ranges, with t = a_p / a. As a function of t, each factor is a trapezoid (G_j > 0) or a
// mirrored one (G_j < 0), or a constant (G_j = 0). So:
//  * the degree is 1 (times the constant factors) exactly where t lies in every factor's core; on
//    that interval every scale fits the values as well, and the estimate is the scale that best
//    centres them: t minimising sum_j ((G_j t - c_j) / L_j)^2, clamped to the interval;
//  * otherwise the product is log-concave on the intersection of the supports (each trapezoid is
//    concave there), so a golden-section search finds its one maximum.
ProfileMatch Recognizer::MatchCompiled(const CompiledProfile& profile, const FapFrame& frame) const {
  ProfileMatch match;
  match.size = static_cast<int>(profile.ranges.size());
  const double t_min = profile.activation / kMaxRecognisedActivation;
  const double t_max = profile.activation / kMinRecognisedActivation;
  double constant = 1;
  double core_lo = t_min, core_hi = t_max, support_lo = t_min, support_hi = t_max;
  double centre_num = 0, centre_den = 0;
  // The varying factors, gathered for the search.
  struct Factor {
    double value, low, high, ramp;
  };
  std::array<Factor, kNumFaps> factors;
  size_t count = 0;
  for (const CompiledRange& range : profile.ranges) {
    double value = 0;
    if (frame.has(range.fap)) {
      value = frame.value(range.fap);
    } else if (range.stand_in && frame.has(range.stand_in)) {
      value = frame.value(range.stand_in);
    } else {
      continue;  // not measured: left out of the product
    }
    ++match.measured;
    if (value == 0) {
      constant *= Trapezoid(range.low, range.high, range.ramp, 0);
      continue;
    }
    double from = 0, to = 0;
    ScaleInterval(value, range.low, range.high, from, to);
    core_lo = std::max(core_lo, from);
    core_hi = std::min(core_hi, to);
    ScaleInterval(value, range.low - range.ramp, range.high + range.ramp, from, to);
    support_lo = std::max(support_lo, from);
    support_hi = std::min(support_hi, to);
    centre_num += value * range.centre * range.inv_length_sq;
    centre_den += value * value * range.inv_length_sq;
    factors[count++] = {value, range.low, range.high, range.ramp};
  }
  if (match.measured == 0) return match;
  const double centred = centre_den > 0 ? centre_num / centre_den : t_max;  // no varying factor: lowest activation
  auto degree_at = [&](double t) {
    double p = 1;
    for (size_t j = 0; j < count && p > 0; ++j)
      p *= Trapezoid(factors[j].low, factors[j].high, factors[j].ramp, factors[j].value * t);
    return p;
  };
  double t = 0;
  if (core_lo <= core_hi) {
    t = std::clamp(centred, core_lo, core_hi);
    match.degree = constant;
  } else if (constant > 0 && support_lo < support_hi) {
    // Golden-section search for the maximum of a log-concave function on [support_lo, support_hi].
    constexpr double kInvPhi = 0.6180339887498949;
    double a = support_lo, b = support_hi;
    double x1 = b - kInvPhi * (b - a), x2 = a + kInvPhi * (b - a);
    double f1 = degree_at(x1), f2 = degree_at(x2);
    for (int i = 0; i < kGoldenIterations; ++i) {
      if (f1 < f2) {
        a = x1, x1 = x2, f1 = f2;
        x2 = a + kInvPhi * (b - a), f2 = degree_at(x2);
      } else {
        b = x2, x2 = x1, f2 = f1;
        x1 = b - kInvPhi * (b - a), f1 = degree_at(x1);
      }
    }
    t = 0.5 * (a + b);
    match.degree = constant * degree_at(t);
  } else {
    t = std::clamp(centred, t_min, t_max);
    match.degree = 0;
  }
  t = std::clamp(t, t_min, t_max);
  match.activation = profile.activation / t;
  return match;
}

// The order of matches: the higher degree; on equal degrees a profile before a blend (the simpler
// explanation), then the one with more FAPs measured (the more evidence), then the earlier.
bool Recognizer::Better(const ProfileMatch& a, size_t a_index, const ProfileMatch& b, size_t b_index) const {
  if (a.degree != b.degree) return a.degree > b.degree;
  const bool a_profile = candidates_[a_index].profile >= 0, b_profile = candidates_[b_index].profile >= 0;
  if (a_profile != b_profile) return a_profile;
  if (a.measured != b.measured) return a.measured > b.measured;
  return a_index < b_index;
}

FrameRecognition Recognizer::Recognize(const FapFrame& frame, const FapNoise* noise) const {
  FrameRecognition out;
  std::array<ProfileMatch, kNumArchetypes + 1> best{};
  std::array<int, kNumArchetypes + 1> best_index;
  best_index.fill(-1);
  for (size_t k = 0; k < compiled_.size(); ++k) {
    const CompiledProfile& profile = compiled_[k];
    if (!IsArchetype(profile.archetype)) continue;
    const ProfileMatch match = MatchCompiled(profile, frame);
    if (match.measured == 0 ||
        static_cast<double>(match.measured) < options_.min_measured_fraction * static_cast<double>(match.size))
      continue;  // too little of the profile was measured to judge it
    const auto a = static_cast<size_t>(profile.archetype);
    if (best_index[a] < 0 || Better(match, k, best[a], static_cast<size_t>(best_index[a]))) {
      best[a] = match;
      best_index[a] = static_cast<int>(k);
    }
  }
  for (int a = 1; a <= kNumArchetypes; ++a) {
    const auto i = static_cast<size_t>(a);
    out.belief[i] = best[i].degree;
    if (best_index[i] < 0 || best[i].degree <= 0) continue;
    const auto top = static_cast<size_t>(out.top);
    if (out.top == 0 || Better(best[i], static_cast<size_t>(best_index[i]), best[top], static_cast<size_t>(best_index[top])))
      out.top = a;
  }
  if (out.top == 0) return out;
  const auto top = static_cast<size_t>(out.top);
  out.candidate = best_index[top];
  out.activation = best[top].activation;
  out.measured = best[top].measured;
  out.profile_size = best[top].size;
  out.word = NearestWord(out.top, out.activation);
  if (out.belief[top] >= options_.threshold) out.label = out.top;
  if (noise) {
    out.neutral = NeutralDegree(compiled_[static_cast<size_t>(out.candidate)], frame, *noise);
    if (out.neutral_won()) out.label = kNone;
  }
  return out;
}

// The neutral face profiled as Table 3 profiles are (mean ± one standard deviation, eqs. (1)(2)):
// range [-s, s] with the trapezoid of RangeMembership, on the profile's FAPs that the frame
// carries (stand-ins as in the match) and whose noise is known; -1 when there are none.
double Recognizer::NeutralDegree(const CompiledProfile& profile, const FapFrame& frame, const FapNoise& noise) {
  double degree = 1;
  bool tested = false;
  for (const CompiledRange& range : profile.ranges) {
    const int fap = frame.has(range.fap) ? range.fap : range.stand_in && frame.has(range.stand_in) ? range.stand_in : 0;
    if (!fap || !noise.known(fap)) continue;
    const double s = noise.stddev[static_cast<size_t>(fap - 1)];
    degree *= RangeMembership({fap, -s, s}, frame.value(fap));
    tested = true;
  }
  return tested ? degree : -1;
}

FapNoise EstimateFapNoise(const FapTrack& track, double reference_frames) {
  FapNoise noise;
  std::vector<double> steps;
  for (int fap = kFirstLowLevelFap; fap <= kNumFaps; ++fap) {
    steps.clear();
    for (size_t i = 1; i < track.frames.size(); ++i)
      if (track.frames[i].has(fap) && track.frames[i - 1].has(fap))
        steps.push_back(std::fabs(static_cast<double>(track.frames[i].value(fap)) - track.frames[i - 1].value(fap)));
    if (steps.size() < kMinNoisePairs) continue;
    const auto middle = steps.begin() + static_cast<ptrdiff_t>(steps.size() / 2);
    std::nth_element(steps.begin(), middle, steps.end());
    // 1.4826: the median absolute deviation of a normal distribution is 0.6745 of its deviation.
    const double per_frame = 1.4826 * *middle / std::sqrt(2.0);
    const double reference = reference_frames > 0 ? 1 / reference_frames : 0;
    noise.stddev[static_cast<size_t>(fap - 1)] = per_frame * std::sqrt(1 + reference);
  }
  return noise;
}

std::vector<RecognisedSegment> SegmentLabels(const std::vector<FrameRecognition>& frames, int min_frames,
                                             const Recognizer& recognizer) {
  std::vector<RecognisedSegment> segments;
  if (frames.empty()) return segments;
  min_frames = std::max(min_frames, 1);
  // Runs of equal per-frame labels.
  struct Run {
    size_t first, last;
    int label;
  };
  std::vector<Run> runs;
  for (size_t i = 0; i < frames.size(); ++i) {
    if (runs.empty() || runs.back().label != frames[i].label) runs.push_back({i, i, frames[i].label});
    else runs.back().last = i;
  }
  auto stable = [&](const Run& run) { return run.last - run.first + 1 >= static_cast<size_t>(min_frames); };
  const auto first_stable = std::find_if(runs.begin(), runs.end(), stable);
  if (first_stable == runs.end()) {
    // No label held long enough: one segment with the label of the longest run.
    const Run longest = *std::max_element(runs.begin(), runs.end(), [](const Run& a, const Run& b) {
      return a.last - a.first < b.last - b.first;
    });
    segments.push_back({0, frames.size() - 1, longest.label});
  } else {
    segments.push_back({0, first_stable->last, first_stable->label});
    for (auto run = first_stable + 1; run != runs.end(); ++run) {
      if (stable(*run) && run->label != segments.back().label) {
        segments.push_back({run->first, run->last, run->label});
      } else {
        segments.back().last = run->last;
      }
    }
  }
  // What each segment shows.
  for (RecognisedSegment& segment : segments) {
    double belief_sum = 0;
    std::vector<double> activations;
    std::map<int, int> profile_votes;
    for (size_t i = segment.first; i <= segment.last; ++i) {
      const FrameRecognition& f = frames[i];
      const int shown = segment.label == kNone ? f.top : segment.label;
      if (shown) belief_sum += f.belief[static_cast<size_t>(shown)];
      if (segment.label != kNone && f.label == segment.label) {
        activations.push_back(f.activation);
        ++profile_votes[f.candidate];
      }
    }
    segment.belief = belief_sum / static_cast<double>(segment.last - segment.first + 1);
    if (activations.empty()) continue;
    std::sort(activations.begin(), activations.end());
    const size_t n = activations.size();
    segment.activation = n % 2 ? activations[n / 2] : 0.5 * (activations[n / 2 - 1] + activations[n / 2]);
    segment.candidate = std::max_element(profile_votes.begin(), profile_votes.end(), [](const auto& a, const auto& b) {
                        return a.second < b.second;
                      })->first;
    segment.word = recognizer.NearestWord(segment.label, segment.activation);
  }
  return segments;
}

bool IsNeutralFrame(const FapFrame& frame, const Recognizer& recognizer) {
  for (int fap = kFirstLowLevelFap; fap <= kNumFaps; ++fap)
    if (recognizer.expressive_faps().test(static_cast<size_t>(fap - 1)) && frame.has(fap) && frame.value(fap) != 0)
      return false;
  return true;
}

LabelCounts CountLabels(const FapTrack& track, const TrackRecognition& recognition, const Recognizer& recognizer) {
  LabelCounts counts;
  const size_t n = std::min(track.frames.size(), recognition.frames.size());
  for (size_t i = 0; i < n; ++i) {
    if (IsNeutralFrame(track.frames[i], recognizer)) continue;
    ++counts.expressive_frames;
    ++counts.frames[static_cast<size_t>(recognition.frames[i].label)];
  }
  for (int label = 0; label <= kNumArchetypes; ++label)
    if (counts.frames[static_cast<size_t>(label)] > counts.frames[static_cast<size_t>(counts.majority)])
      counts.majority = label;
  for (int label = 1; label <= kNumArchetypes; ++label) {
    const size_t n = counts.frames[static_cast<size_t>(label)];
    counts.recognised_frames += n;
    if (n > (counts.recognised_majority ? counts.frames[static_cast<size_t>(counts.recognised_majority)] : 0))
      counts.recognised_majority = label;
  }
  return counts;
}

TrackRecognition RecognizeTrack(const FapTrack& track, const Recognizer& recognizer, const FapNoise* noise) {
  TrackRecognition result;
  result.fps = track.fps;
  result.threshold = recognizer.options().threshold;
  result.frames.reserve(track.frames.size());
  if (recognizer.options().neutral_hypothesis) result.noise = noise ? *noise : EstimateFapNoise(track);
  const FapNoise* used = result.noise ? &*result.noise : nullptr;
  for (const FapFrame& frame : track.frames) result.frames.push_back(recognizer.Recognize(frame, used));
  result.segments =
      SegmentLabels(result.frames, HysteresisFrames(recognizer.options().hysteresis_seconds, track.fps), recognizer);
  return result;
}

}  // namespace fba::synthesis
