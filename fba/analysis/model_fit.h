// Internal to fba_analysis: the model fit of `--method fit` (analyze.h describes the method).
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <vector>

#include "fba/analysis/geometry.h"
#include "fba/fap_track.h"
#include "fba/fapu.h"
#include "fba/render/deform.h"
#include "fba/render/face_model.h"
#include "fba/status.h"

namespace fba::analysis::detail {

// The regularisation is a Gaussian prior on every FAP value, N(0, kFitPriorStddev^2): expressive
// FAP values are a few hundred units (the seed's Table 3 has standard deviations up to 316 and
// means up to 885). Its weight against the points is (landmark noise / kFitPriorStddev)^2, with
// the noise estimated from the track itself (analyze.cpp: the fit's residuals on a first pass),
// so exact points (the model's own) are fitted exactly and noisy ones are held to plausible
// faces where they constrain a movement little (in 2-D: head pitch against the lower lip).
inline constexpr double kFitPriorStddev = 300;
// The least landmark noise assumed, in pupil distances: keeps the normal equations positive
// definite when two FAPs move the tracked points almost alike.
inline constexpr double kFitMinNoise = 1e-6;
inline constexpr int kFitMaxIterations = 40;
inline constexpr int kFitMaxHalvings = 12;  // per step that worsened the objective
// Also converged when a full step improves the objective by less than this fraction.
inline constexpr double kFitStationary = 1e-6;
// A warm start that ends with this many times the usual objective is retried from a rigid
// alignment (the better of the two is kept).
inline constexpr double kFitRetryFactor = 4;
// 2-D: the Jacobian is factorised anew when the head turned by more than this since, or scaled.
inline constexpr double kRefactorRadians = 0.03;
inline constexpr double kRefactorScale = 0.02;
// Converged when a step moves no point by more than this fraction of the pupil distance: about
// 1/1000 of a FAP unit, and above the rounding noise of the model's float positions.
inline constexpr double kFitTolerance = 1e-6;

struct FitFrame {
  std::array<double, kNumFaps> values{};  // subject FAP values at [n - 1], head 48-50 included
  double residual = 0;                    // RMS point distance, ES units of the model
  double noise_variance = -1;             // residual variance per coordinate (model units^2), -1 if unknown
  // With SetBoundNoise(sigma > 0): per estimated FAP the Cramer-Rao lower bound of the standard
  // deviation of any unbiased estimate from these points at that landmark noise, head pose
  // included as nuisance and no prior (sigma sqrt(diag (J^T J)^-1) at the fitted pose; subject
  // FAP units, infinite where the points do not determine the FAP). 0 otherwise.
  std::array<double, kNumFaps> bound{};
  bool converged = true;
};

class ModelFit {
 public:
  // `neutral` holds the subject's neutral points in its face frame (FaceFrame), `units` its FAP
  // units; `tracked` are the points that measure FAPs (stand-ins excluded); dims 3 or 2.
  static Result<ModelFit> Create(const render::FaceModel& model, const FeaturePointSet& neutral, const FapUnits& units,
                                 const std::vector<FeaturePointId>& tracked, int dims);

  const FapMask& estimated() const { return estimated_; }
  // One frame's points in the subject's face frame. Starts from the previous frame's solution.
  FitFrame Fit(const FeaturePointSet& frame);
  void Restart() { have_previous_ = false; }
  // The landmark noise (standard deviation per coordinate, model units) the ridge assumes.
  void SetNoise(double noise);
  // The landmark noise (per coordinate, in the units of the points given to Fit) at which Fit
  // reports FitFrame::bound; 0 (the default) leaves it out.
  void SetBoundNoise(double noise) { bound_noise_ = noise; }
  // The prior on left-right differences (analyze.h kDefaultSymmetryStddev), measured on the
  // track like the noise: SampleSymmetry() before the frames of the first pass (fitted without
  // it), then after SetNoise, SetSymmetryFloor(floor) sets each pair's scale to the RMS
  // difference of the sample less what the noise explains, and never below floor; floor 0: none.
  void SampleSymmetry();
  void SetSymmetryFloor(double floor);
  // Per pair (left FAP): the scale set by SetSymmetryFloor, in the model's FAP units.
  std::vector<std::pair<int, double>> SymmetryScales() const;

  ModelFit(ModelFit&&) noexcept;
  ModelFit& operator=(ModelFit&&) noexcept;
  ~ModelFit();

 private:
  struct Solver;
  ModelFit() = default;
  using Subset = std::array<uint64_t, 2>;  // bit i: points_[i] is present (MPEG-4 has 84 points)
  struct ImageJacobian;
  Solver& SolverFor(const Subset& subset);
  void FactorImageJacobian(const Solver& solver, const Subset& subset, const std::vector<Eigen::Vector3d>& y);
  std::array<double, kNumFaps> BoundOf(Solver& solver, const std::vector<Eigen::Vector3d>& y);
  Eigen::MatrixXd CovarianceAtPose(Solver& solver, const std::vector<Eigen::Vector3d>& y) const;
  Eigen::MatrixXd ImageJacobianAtPose(const Solver& solver, const std::vector<Eigen::Vector3d>& y) const;
  void PoseModel(const Solver& solver, std::vector<Eigen::Vector3d>& y);
  void ColdStart(const std::vector<Eigen::Vector3d>& obs, const Solver& solver);
  double Iterate(const std::vector<Eigen::Vector3d>& obs, const Solver& solver, const Subset& subset, bool& converged);

  int dims_ = 3;
  int pose_params_ = 7;
  std::vector<FeaturePointId> points_;  // tracked points on model vertices
  std::unique_ptr<render::PointDeformer> deformer_;
  std::vector<Eigen::Vector3d> model_rest_;    // the model's neutral positions of points_
  std::vector<Eigen::Vector3d> neutral_;       // the subject's neutral in the model's frame
  std::vector<Eigen::Vector3d> jacobian_;      // [fap column * points + i]: d position / d value
  std::vector<int> faps_;                      // estimated low-level FAPs, column order
  std::vector<double> column_scale_;           // per column: largest point movement per unit
  std::array<double, kNumFaps> to_subject_{};  // model-frame value -> subject FAP units
  FapMask estimated_;
  Similarity to_model_;                        // subject face frame -> model frame
  Eigen::Vector3d center_ = Eigen::Vector3d::Zero();
  double radius_ = 0;                          // farthest neutral point from center_
  double model_es_ = 1;
  double noise_ = 0;
  double bound_noise_ = 0;
  // The coupling prior: per pair (left/right, inner/outer lip) its scale (empty: none) and the
  // first pass's sums.
  std::vector<double> pair_stddev_, pair_sum_sq_, pair_noise_sum_;
  std::vector<int64_t> pair_frames_;
  bool sampling_ = false;
  std::vector<std::array<int, 2>> pairs_;      // coupled FAP column pairs (both estimated)
  std::map<Subset, std::unique_ptr<Solver>> solvers_;
  std::unique_ptr<ImageJacobian> image_jacobian_;  // 2-D: the factorised Jacobian of a recent pose
  // Warm start.
  bool have_previous_ = false;
  double typical_objective_ = 0;  // running mean of the objective per point of recent frames
  Eigen::Matrix3d rotation_ = Eigen::Matrix3d::Identity();
  Eigen::Vector3d translation_ = Eigen::Vector3d::Zero();
  double scale_ = 1;
  Eigen::VectorXd v_;
  std::vector<render::Vec3f> posed_;
};

// The low-level FAPs the fit observes with these points (its FAP's own feature point tracked,
// the rig moving a tracked point observably in the input's dimensions), plus head rotation.
// The right-side partner of a left-side FAP (stretch_l_cornerlip -> stretch_r_cornerlip, 8 -> 9),
// from the FAP table's names; nullopt for FAPs that are not the left one of a pair.
std::optional<int> RightPartner(int fap);
// The outer-lip partner of an inner-lip FAP (lower_t_midlip -> lower_t_midlip_o, 4 -> 51).
std::optional<int> OuterPartner(int fap);

FapMask FitEstimable(const render::FaceModel& model, const std::vector<FeaturePointId>& tracked, int dims);

}  // namespace fba::analysis::detail
