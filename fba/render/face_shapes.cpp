#include "fba/render/face_shapes.h"

#include <initializer_list>
#include <utility>

namespace fba::render {
namespace {

using Entry = std::pair<int, double>;

FapValues Shape(std::initializer_list<Entry> entries) {
  FapValues v{};
  for (const auto& [fap, value] : entries) v[static_cast<size_t>(fap - 1)] = value;
  return v;
}

// Expressions, from synthesis.md §1 (the paper's Tables 1 and 3, rounded to their means where
// the paper gives one) and checked on renders of the default face:
//   joy      stretched, raised lip corners, cheeks lifted, eyes narrowed by the cheeks;
//   sadness  raised inner brows, slightly closed lids, lowered lip corners;
//   anger    lowered, squeezed brows, pressed lips, tensed lower lids;
//   fear     raised brows drawn together, wide-open eyes, slightly open, stretched mouth;
//   disgust  raised upper lip, wrinkled (raised, widened) nose, lowered brows;
//   surprise wide-open eyes, raised brows, open jaw.
// Eyelids: Table 3 gives the change of the eye opening (positive = wider); MPEG-4 lid FAPs are
// positive when closing, so an opening change f becomes F19 = F21 = -f / 2 (synthesis.md §1).
const FapValues kExpressions[kNumExpressions] = {
    {},
    Shape({{3, 70},   {4, -70},  {51, -70}, {5, -30},  {52, -30}, {6, 270},  {7, 270},  {53, 270}, {54, 270},
           {12, 400}, {13, 400}, {59, 400}, {60, 400}, {19, 120}, {20, 120}, {21, 190}, {22, 190}, {41, 280},
           {42, 280}, {33, 25},  {34, 25}}),
    Shape({{31, 150}, {32, 150}, {33, 20},  {34, 20},   {35, -70}, {36, -70}, {37, 30},  {38, 30},  {19, 260},
           {20, 260}, {21, 40},  {22, 40},  {12, -170}, {13, -170}, {59, -170}, {60, -170}, {5, 60}, {52, 60}}),
    Shape({{31, -130}, {32, -130}, {33, -160}, {34, -160}, {35, -70}, {36, -70}, {37, 120}, {38, 120},
           {4, 80},    {51, 80},   {5, 110},   {52, 110},  {16, 40},  {17, 40},  {19, -60}, {20, -60},
           {21, 140},  {22, 140},  {6, -40},   {7, -40},   {53, -40}, {54, -40}}),
    Shape({{31, 200}, {32, 200}, {33, 110}, {34, 110}, {35, 40}, {36, 40}, {37, 60}, {38, 60}, {19, -170},
           {20, -170}, {21, -60}, {22, -60}, {3, 290}, {6, 110}, {7, 110}, {53, 110}, {54, 110}, {12, -60},
           {13, -60}, {59, -60}, {60, -60}}),
    Shape({{4, -240}, {51, -240}, {8, -200}, {9, -200}, {55, -200}, {56, -200}, {5, -120}, {52, -120},
           {63, 160}, {61, 90},   {62, 90},   {33, -90}, {34, -90},  {31, -60}, {32, -60}, {37, 50},
           {38, 50},  {19, 110},  {20, 110},  {21, 130}, {22, 130},  {41, 120}, {42, 120}, {12, -60},
           {13, -60}, {59, -60},  {60, -60},  {3, 40}}),
    Shape({{3, 880},  {31, 230}, {32, 230}, {33, 200}, {34, 200}, {35, 140}, {36, 140}, {19, -200},
           {20, -200}, {21, -110}, {22, -110}, {6, -80}, {7, -80}, {53, -80}, {54, -80}}),
};

// Visemes (fba-bitstream.md §4.1 numbering): jaw opening, lip rounding (negative stretch plus
// protrusion), spreading, lip contact and tongue position for each phoneme group.
const FapValues kVisemes[kNumVisemes] = {
    {},
    Shape({{4, 60}, {51, 40}, {5, 120}, {52, 100}, {16, 30}, {17, 30}}),                             // p b m
    Shape({{3, 100}, {5, 260}, {52, 200}, {16, -80}, {4, -50}, {51, -50}}),                          // f v
    Shape({{3, 160}, {45, 320}, {44, 120}, {4, -40}, {51, -40}}),                                    // th dh
    Shape({{3, 170}, {44, 450}, {6, 40}, {7, 40}}),                                                  // t d
    Shape({{3, 260}, {46, 350}}),                                                                    // k g
    Shape({{3, 150}, {16, 220}, {17, 220}, {6, -130}, {7, -130}, {53, -130}, {54, -130}, {4, -40}}),  // ch j sh
    Shape({{3, 70}, {6, 110}, {7, 110}, {53, 110}, {54, 110}, {4, -60}, {51, -40}}),                 // s z
    Shape({{3, 200}, {44, 420}}),                                                                    // n l
    Shape({{3, 200}, {6, -90}, {7, -90}, {53, -90}, {54, -90}, {16, 110}, {17, 110}}),                // r
    Shape({{3, 650}, {4, -70}, {51, -50}, {5, -40}}),                                                // A: (car)
    Shape({{3, 360}, {6, 170}, {7, 170}, {53, 170}, {54, 170}}),                                     // e (bed)
    Shape({{3, 210}, {6, 260}, {7, 260}, {53, 260}, {54, 260}, {12, 60}, {13, 60}}),                 // I (tip)
    Shape({{3, 480}, {6, -170}, {7, -170}, {53, -170}, {54, -170}, {16, 100}, {17, 100}}),           // Q (top)
    Shape({{3, 210}, {6, -300}, {7, -300}, {53, -300}, {54, -300}, {16, 300}, {17, 300}}),           // U (book)
};

const FapValues kNeutral{};

}  // namespace

const FapValues& ExpressionShape(int expression) {
  if (expression < 0 || expression >= kNumExpressions) return kNeutral;
  return kExpressions[expression];
}

const FapValues& VisemeShape(int viseme) {
  if (viseme < 0 || viseme >= kNumVisemes) return kNeutral;
  return kVisemes[viseme];
}

FapValues EffectiveFapValues(const FapFrame& frame) {
  FapValues out{};
  for (int n = kFirstLowLevelFap; n <= kNumFaps; ++n)
    if (frame.has(n)) out[static_cast<size_t>(n - 1)] = frame.value(n);
  if (frame.has(1)) {
    const double k = frame.viseme.blend / 63.0;
    const FapValues& a = VisemeShape(frame.viseme.select1);
    const FapValues& b = VisemeShape(frame.viseme.select2);
    for (size_t i = 0; i < out.size(); ++i) out[i] += a[i] * k + b[i] * (1 - k);
  }
  if (frame.has(2)) {
    const double k1 = frame.expression.intensity1 / 63.0, k2 = frame.expression.intensity2 / 63.0;
    const FapValues& a = ExpressionShape(frame.expression.select1);
    const FapValues& b = ExpressionShape(frame.expression.select2);
    for (size_t i = 0; i < out.size(); ++i) out[i] += a[i] * k1 + b[i] * k2;
  }
  return out;
}

const FapFrame& FapHold::Apply(const FapFrame& next) {
  for (int n = 1; n <= kNumFaps; ++n)
    if (next.has(n)) state_.set(n, next.value(n));
  if (next.has(1)) state_.viseme = next.viseme;
  if (next.has(2)) state_.expression = next.expression;
  state_.frame_number = next.frame_number;
  return state_;
}

}  // namespace fba::render
