// The seed's Table 2 (Raouzaiou, Tsapatsoulis, Kollias, "Parameterized facial expression
// synthesis for videoconferencing applications"): fifteen distances between feature points,
// each minus its neutral value and in FAP units, and the FAPs they stand for. Feature points
// are MPEG-4's (analysis.md §1 maps the seed's Figure 2 numbers to them). One table in code.
#pragma once

#include <span>

#include "fba/fap_table.h"

namespace fba::analysis {

struct Table2Feature {
  int number;            // f1 .. f15
  FeaturePointId a, b;   // D = s(a, b), the Euclidean distance
  bool grows;            // f = D - D_neutral (true) or D_neutral - D (false)
  FapUnit unit;          // f is (D - D_neutral) / FAPU
};
std::span<const Table2Feature> Table2Features();

// How the features become FAP values: FAP = factor * f_feature. Written once here, beside the
// table ([choice] of analysis.md §1):
//  * f12 / f13 are the change of an eye's opening, positive when it opens wider, and the lid
//    FAPs are positive when a lid closes; both lids share the change: F19 = F21 = -f12 / 2,
//    F20 = F22 = -f13 / 2 (the inverse of the synthesis layer's F19 = F21 = -f12 / 2 for a
//    Table 3 row, synthesis/profile.cpp).
//  * f14 is the mouth's width change in MW; each corner moves half of it: F6 = F7 = F53 = F54
//    = f14 / 2.
//  * f1 / f2 give the squeeze of each brow; f15 (both brows) is used only where f1 or f2 cannot
//    be measured (F37 = f15 / 2, F38 = f15 / 2), and otherwise reported as a consistency check.
struct Table2Estimate {
  int fap;
  int feature;    // f number
  double factor;
  bool fallback;  // used only when the feature of the primary rule for this FAP is missing
};
std::span<const Table2Estimate> Table2Estimates();

}  // namespace fba::analysis
