// Internal to fba_analysis: the model fit of `--method fit` (analyze.h describes the method).
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <memory>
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

  ModelFit(ModelFit&&) noexcept;
  ModelFit& operator=(ModelFit&&) noexcept;
  ~ModelFit();

 private:
  struct Solver;
  ModelFit() = default;
  using Subset = std::array<uint64_t, 2>;  // bit i: points_[i] is present (MPEG-4 has 84 points)
  struct ImageJacobian;
  const Solver& SolverFor(const Subset& subset);
  void FactorImageJacobian(const Solver& solver, const Subset& subset, const std::vector<Eigen::Vector3d>& y);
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
FapMask FitEstimable(const render::FaceModel& model, const std::vector<FeaturePointId>& tracked, int dims);

}  // namespace fba::analysis::detail
