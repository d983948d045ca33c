// Internals of the procedural default face, shared by the mesh generator
// (default_face_mesh.cpp, default_face_parts.cpp) and the rig builder (default_face_rig.cpp).
// Not part of the library API.
#pragma once

#include <cstdint>
#include <vector>

#include "fba/render/face_model.h"

namespace fba::render::detail {

// The skin is a grid over (s, t): s is the longitude around the head (0 = the front, + toward the
// face's own left), t the latitude. Feature outlines (lid edges, the lip line and lip borders)
// are grid lines pulled into shape by "lens" warps, so they stay crisp at any resolution.
struct FaceLayout {
  double eye_s_inner = 0.21, eye_s_outer = 0.60;  // eye corners (columns)
  double eye_t = 0.09;                            // eye centre line (row)
  double lid_top = 0.060, lid_bottom = 0.048;     // opening above/below eye_t at its widest
  double mouth_s = 0.39;                          // mouth corners (columns)
  double mouth_t = -0.57;                         // the lip line (row)
  int upper_lip_rows = 3, lower_lip_rows = 4;     // rows from the lip line to each lip border
  double lip_top = 0.068, lip_bottom = 0.088;     // lip heights at the middle
  double brow_s_inner = 0.13, brow_s_outer = 0.67;  // brow ends (columns)
  double brow_t = 0.27;                           // the brow's grid row
  double eye_radius = 0.138;                      // eyeball radius (model units)
};
const FaceLayout& Layout();

// Smooth 0..1 ramp between a and b (a may exceed b for a falling ramp).
double SmoothStep(double a, double b, double x);
// Raised-cosine bump: 1 at 0, 0 at |u| >= 1.
double Bump(double u);

// Where a skin vertex sits in the grid, kept for the rig.
struct SkinVertex {
  uint32_t vertex = 0;
  int row = 0, col = 0;     // grid indices (col wraps around the head)
  double s = 0, t = 0;      // parameters after the lens warps
  bool lower_lip = false;   // the lower copy of a lip-line vertex (the mouth's slit)
};

// Everything the rig builder needs to know about the generated mesh.
struct HeadGrid {
  std::vector<double> s_knots;  // column parameters, increasing, wrapping at 2*pi
  std::vector<double> t_knots;  // row parameters, increasing (bottom to top)
  int eye_row = 0;              // row of eye_t (the lids' edges are eye_row +- 1)
  int mouth_row = 0;            // row of the lip line
  int brow_row = 0;             // row pulled onto the brows' centre lines
  int mouth_left_col = 0, mouth_right_col = 0;          // corner columns
  int eye_cols[2][2] = {};      // [eye: 0 left, 1 right][inner, outer]
  std::vector<SkinVertex> skin;
  std::vector<uint32_t> skin_index;  // row * cols + col -> vertex (upper copy on the lip line)
  int cols() const { return static_cast<int>(s_knots.size()); }
  int rows() const { return static_cast<int>(t_knots.size()); }
};

// Vertices of the parts inside the head and of the ears, for the rig.
struct PartVertices {
  std::vector<uint32_t> eyeball[2];
  Vec3f eye_center[2];
  uint32_t pupil_center[2] = {};
  std::vector<uint32_t> pupil_rim[2];  // vertices of the pupil's outline (dilation moves them)
  Vec3f pupil_rim_tangent_origin[2];
  std::vector<uint32_t> mouth_interior, upper_teeth, lower_teeth, tongue, neck;
  std::vector<uint32_t> ear[2];
  uint32_t tongue_tip = 0, tongue_top = 0, tongue_left = 0, tongue_right = 0;
  uint32_t ear_top[2] = {}, ear_back[2] = {}, ear_lobe[2] = {};
  Vec3f jaw_hinge;
  Vec3f neck_top_center;
  float neck_top_y = 0, neck_bottom_y = 0;
};

// A mesh under construction.
class MeshBuilder {
 public:
  explicit MeshBuilder(FaceModel& model) : model_(model) {}
  uint32_t AddVertex(Vec3f p, ColorF c, Part part);
  void AddTriangle(uint32_t a, uint32_t b, uint32_t c);
  // Quad a-b-c-d counter-clockwise seen from outside, split along a-c.
  void AddQuad(uint32_t a, uint32_t b, uint32_t c, uint32_t d);
  FaceModel& model() { return model_; }

 private:
  FaceModel& model_;
};

// Feature outlines in grid parameters (offsets in t from the centre line, 0 outside/at corners).
double LidTopOffset(double abs_s);
double LidBottomOffset(double abs_s);
double UpperLipHeight(double s);
double LowerLipHeight(double s);
double BrowCenterT(double abs_s);
double BrowHalfHeight(double abs_s);

// Skin surface position (neutral) for grid parameters, including all sculpting except the
// drape of the lids over the eyeballs.
Vec3f SkinSurface(double s, double t);
// Eyeball centres ([0] the face's left eye) and the drape that keeps skin outside them.
Vec3f EyeballCenter(int eye);
Vec3f DrapeOverEyes(Vec3f skin);
// The skin point in front of (x, y) (searching the front half of the head).
Vec3f SkinPointAt(double x, double y);

HeadGrid BuildSkin(MeshBuilder& mesh);
PartVertices BuildParts(MeshBuilder& mesh, const HeadGrid& grid);
// Fills feature points, FAP units and the rig (influences, jaw, eyes, head).
void BuildRig(FaceModel& model, const HeadGrid& grid, const PartVertices& parts);

}  // namespace fba::render::detail
