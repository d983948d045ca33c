#include "fba/analysis/table2.h"

namespace fba::analysis {
namespace {

using U = FapUnit;
constexpr FeaturePointId P(int group, int index) {
  return {static_cast<uint8_t>(group), static_cast<uint8_t>(index)};
}

// Seed Table 2, in MPEG-4 feature points (analysis.md §1); the FAP each feature measures is in
// the comment and in kEstimates below.
constexpr Table2Feature kFeatures[] = {
    {1, P(4, 5), P(3, 11), false, U::kES},     // squeeze_l_eyebrow (37)
    {2, P(4, 6), P(3, 8), false, U::kES},      // squeeze_r_eyebrow (38)
    {3, P(9, 3), P(8, 1), true, U::kMNS},      // lower_t_midlip (4)
    {4, P(9, 3), P(8, 2), false, U::kMNS},     // raise_b_midlip (5)
    {5, P(4, 1), P(3, 11), true, U::kENS},     // raise_l_i_eyebrow (31)
    {6, P(4, 2), P(3, 8), true, U::kENS},      // raise_r_i_eyebrow (32)
    {7, P(4, 5), P(3, 7), true, U::kENS},      // raise_l_o_eyebrow (35)
    {8, P(4, 6), P(3, 12), true, U::kENS},     // raise_r_o_eyebrow (36)
    {9, P(4, 3), P(3, 7), true, U::kENS},      // raise_l_m_eyebrow (33)
    {10, P(4, 4), P(3, 12), true, U::kENS},    // raise_r_m_eyebrow (34)
    {11, P(8, 1), P(8, 2), true, U::kMNS},     // open_jaw (3)
    {12, P(3, 1), P(3, 3), true, U::kIRISD},   // close_t_l_eyelid - close_b_l_eyelid (19, 21)
    {13, P(3, 2), P(3, 4), true, U::kIRISD},   // close_t_r_eyelid - close_b_r_eyelid (20, 22)
    {14, P(8, 4), P(8, 3), true, U::kMW},      // stretch_l/r_cornerlip(_o) (6, 7, 53, 54)
    {15, P(4, 6), P(4, 5), false, U::kES},     // squeeze_l_eyebrow AND squeeze_r_eyebrow
};

constexpr Table2Estimate kEstimates[] = {
    {3, 11, 1.0, false},   {4, 3, 1.0, false},    {5, 4, 1.0, false},    {6, 14, 0.5, false},
    {7, 14, 0.5, false},   {19, 12, -0.5, false}, {20, 13, -0.5, false}, {21, 12, -0.5, false},
    {22, 13, -0.5, false}, {31, 5, 1.0, false},   {32, 6, 1.0, false},   {33, 9, 1.0, false},
    {34, 10, 1.0, false},  {35, 7, 1.0, false},   {36, 8, 1.0, false},   {37, 1, 1.0, false},
    {37, 15, 0.5, true},   {38, 2, 1.0, false},   {38, 15, 0.5, true},   {53, 14, 0.5, false},
    {54, 14, 0.5, false},
};

}  // namespace

std::span<const Table2Feature> Table2Features() { return kFeatures; }
std::span<const Table2Estimate> Table2Estimates() { return kEstimates; }

}  // namespace fba::analysis
