// The model fit. Unknowns: a similarity head pose (rotation, translation, scale) and the values
// of every low-level FAP the tracked points observe. The model is posed by the rasterizer's own
// deformation (render::PointDeformer), so rotations and the lids' sliding over the eyeballs are
// modelled exactly; the update is a Gauss-Newton step with the Jacobian of the neutral pose,
// taken in the face's frame (observations are rotated back by the current head pose first, so
// the Jacobian stays valid however far the head turns). Its fixed point is the regularised
// least-squares solution; on the model's own points that is the true pose and FAP values.
#include "fba/analysis/model_fit.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>

namespace fba::analysis::detail {
namespace {

constexpr int kHeadFaps[] = {48, 49, 50};
bool IsHeadFap(int fap) { return fap >= 48 && fap <= 50; }

// A FAP is observed when a tracked point moves by at least this fraction of a FAP unit per unit
// of value (for angle FAPs: by 1 % of the pupil distance per radian).
constexpr double kObservableFraction = 0.2;
constexpr double kObservableLeverPerRadian = 0.01;

// Central-difference steps: large enough that float positions resolve them, small enough that
// the jaw's and eyeballs' rotations are still linear over them.
double StepOf(int fap) { return Fap(fap).unit == FapUnit::kAU ? 1000.0 : 16.0; }

struct Column {
  int fap;
  std::vector<Eigen::Vector3d> d;  // per point, d position / d value
};

// The Jacobian columns of every low-level FAP except head rotation, on the model's points.
std::vector<Column> NeutralJacobian(render::PointDeformer& deformer) {
  std::vector<Column> out;
  std::vector<render::Vec3f> plus, minus;
  for (int fap = kFirstLowLevelFap; fap <= kNumFaps; ++fap) {
    if (IsHeadFap(fap)) continue;
    render::FapValues values{};
    const double h = StepOf(fap);
    values[static_cast<size_t>(fap - 1)] = h;
    deformer.Pose(values, plus);
    values[static_cast<size_t>(fap - 1)] = -h;
    deformer.Pose(values, minus);
    Column c{fap, {}};
    for (size_t i = 0; i < plus.size(); ++i) {
      const render::Vec3f d = plus[i] - minus[i];
      c.d.emplace_back(d.x / (2 * h), d.y / (2 * h), d.z / (2 * h));
    }
    out.push_back(std::move(c));
  }
  return out;
}

// Which columns the fit estimates: the FAP's own feature point is tracked and some tracked
// point moves observably.
bool Observed(const Column& c, const std::vector<FeaturePointId>& points, const render::FaceModel& model, int dims) {
  const FapInfo& info = Fap(c.fap);
  // In a single view a nose tip that moves cannot be told from a head that turns (the tip is
  // the face's most forward point), and the turn is by far the likelier: 2-D fits leave the
  // nose FAPs out, so the nose anchors head pitch and yaw.
  if (dims == 2 && info.group == 9) return false;
  if (!info.feature_point.valid() ||
      std::find(points.begin(), points.end(), info.feature_point) == points.end())
    return false;
  const double unit = info.unit == FapUnit::kAU ? FapUnits::kAngleUnit * kObservableLeverPerRadian * model.units.es * 1024
                                                : model.units.of(info.unit);
  double largest = 0;
  for (const Eigen::Vector3d& d : c.d) largest = std::max(largest, dims == 2 ? d.head<2>().norm() : d.norm());
  return unit > 0 && largest >= kObservableFraction * unit;
}

std::vector<FeaturePointId> OnVertices(const render::FaceModel& model, const std::vector<FeaturePointId>& tracked,
                                       std::vector<uint32_t>& vertices) {
  std::vector<FeaturePointId> out;
  for (FeaturePointId id : tracked)
    if (const auto v = model.feature_vertex(id)) {
      out.push_back(id);
      vertices.push_back(*v);
    }
  return out;
}

Eigen::Matrix3d Exp(const Eigen::Vector3d& w) {
  const double angle = w.norm();
  if (angle < 1e-300) return Eigen::Matrix3d::Identity();
  return Eigen::AngleAxisd(angle, w / angle).toRotationMatrix();
}

}  // namespace

struct ModelFit::ImageJacobian {
  Subset subset{};
  Eigen::Matrix3d rotation;
  double scale = 1;
  Eigen::MatrixXd j;
  Eigen::LDLT<Eigen::MatrixXd> ldlt;
  Eigen::MatrixXd fap_selector;  // maps FAP values into the parameter vector
};

struct ModelFit::Solver {
  std::vector<int> points;    // indices into points_
  double lambda = 0;          // the ridge on the pose and on each FAP value
  Eigen::MatrixXd precision;  // the prior's precision on the FAP values: lambda I + the symmetry priors
  Eigen::MatrixXd j;          // 3-D: the Jacobian in the face's frame
  Eigen::MatrixXd gain;       // (H)^-1 J^T
  Eigen::MatrixXd prior;      // (H)^-1 Lambda, FAP columns
  // 3-D: the FAP block of (J^T J)^-1 (the covariance of an unbiased estimate per unit noise
  // variance, in the face's frame), once asked.
  std::optional<Eigen::MatrixXd> unit_covariance;
};

ModelFit::ModelFit(ModelFit&&) noexcept = default;
ModelFit& ModelFit::operator=(ModelFit&&) noexcept = default;
ModelFit::~ModelFit() = default;

std::optional<int> RightPartner(int fap) {
  if (fap < kFirstLowLevelFap || fap >= kNumFaps) return std::nullopt;
  // Token by token: "l" -> "r", "lm" -> "rm"; a pair when that names the next FAP.
  const std::string_view name = Fap(fap).name;
  std::string mirrored;
  bool changed = false;
  for (size_t start = 0; start <= name.size();) {
    size_t end = name.find('_', start);
    if (end == std::string_view::npos) end = name.size();
    std::string token(name.substr(start, end - start));
    if (token == "l" || token == "lm") {
      token[0] = 'r';
      changed = true;
    }
    mirrored += (start ? "_" : "") + token;
    start = end + 1;
  }
  if (changed && Fap(fap + 1).name == mirrored) return fap + 1;
  return std::nullopt;
}

std::optional<int> OuterPartner(int fap) {
  if (fap < kFirstLowLevelFap || fap > kNumFaps) return std::nullopt;
  const std::string outer = std::string(Fap(fap).name) + "_o";
  for (int other = kFirstLowLevelFap; other <= kNumFaps; ++other)
    if (Fap(other).name == outer) return other;
  return std::nullopt;
}

FapMask FitEstimable(const render::FaceModel& model, const std::vector<FeaturePointId>& tracked, int dims) {
  std::vector<uint32_t> vertices;
  const std::vector<FeaturePointId> points = OnVertices(model, tracked, vertices);
  FapMask mask;
  if (points.size() < 3) return mask;
  render::PointDeformer deformer(model, vertices);
  for (const Column& c : NeutralJacobian(deformer))
    if (Observed(c, points, model, dims)) mask.set(static_cast<size_t>(c.fap - 1));
  for (int fap : kHeadFaps) mask.set(static_cast<size_t>(fap - 1));
  return mask;
}

Result<ModelFit> ModelFit::Create(const render::FaceModel& model, const FeaturePointSet& neutral, const FapUnits& units,
                                  const std::vector<FeaturePointId>& tracked, int dims) {
  ModelFit fit;
  fit.dims_ = dims;
  fit.pose_params_ = dims == 2 ? 6 : 7;
  std::vector<uint32_t> vertices;
  std::vector<FeaturePointId> on_model = OnVertices(model, tracked, vertices);
  // Only points the neutral has.
  std::vector<uint32_t> kept_vertices;
  for (size_t i = 0; i < on_model.size(); ++i)
    if (neutral.get(on_model[i])) {
      fit.points_.push_back(on_model[i]);
      kept_vertices.push_back(vertices[i]);
    }
  if (fit.points_.size() < 4)
    return InvalidArgument("the model fit needs at least 4 tracked feature points that the face model '" + model.name +
                           "' has; found " + std::to_string(fit.points_.size()));
  fit.deformer_ = std::make_unique<render::PointDeformer>(model, kept_vertices);
  for (const render::Vec3f& p : fit.deformer_->rest()) fit.model_rest_.emplace_back(p.x, p.y, p.z);
  fit.model_es_ = model.units.es;
  fit.noise_ = kFitMinNoise * model.units.es * 1024;

  // The subject's neutral, brought onto the model by a similarity.
  FeaturePointSet model_points;
  for (size_t i = 0; i < fit.points_.size(); ++i) model_points.set(fit.points_[i], FromEigen(fit.model_rest_[i]));
  const auto to_model = AlignPoints(neutral, model_points, fit.points_, dims);
  if (!to_model) return InvalidArgument("the neutral face's tracked points coincide; no model fit is possible");
  fit.to_model_ = *to_model;
  for (size_t i = 0; i < fit.points_.size(); ++i) {
    Eigen::Vector3d p = fit.to_model_.Apply(ToEigen(*neutral.get(fit.points_[i])));
    if (dims == 2) p.z() = fit.model_rest_[i].z();  // 2-D: the model lends its depth
    fit.neutral_.push_back(p);
    fit.center_ += p;
  }
  fit.center_ /= static_cast<double>(fit.points_.size());
  for (const Eigen::Vector3d& p : fit.neutral_) fit.radius_ = std::max(fit.radius_, (p - fit.center_).norm());

  // Model-frame values are in the model's FAP units; the subject's differ by its proportions.
  const double s0 = fit.to_model_.scale;
  for (int fap = kFirstLowLevelFap; fap <= kNumFaps; ++fap) {
    const FapUnit unit = Fap(fap).unit;
    const double subject = unit == FapUnit::kAU ? FapUnits::kAngleUnit : units.of(unit) * s0;
    const double ratio = unit == FapUnit::kAU ? 1.0 : model.units.of(unit) / subject;
    fit.to_subject_[static_cast<size_t>(fap - 1)] = std::isfinite(ratio) ? ratio : 0.0;
  }

  for (const Column& c : NeutralJacobian(*fit.deformer_)) {
    if (!Observed(c, fit.points_, model, dims)) continue;
    fit.faps_.push_back(c.fap);
    fit.estimated_.set(static_cast<size_t>(c.fap - 1));
    fit.jacobian_.insert(fit.jacobian_.end(), c.d.begin(), c.d.end());
    double scale = 0;
    for (const Eigen::Vector3d& d : c.d) scale = std::max(scale, dims == 2 ? d.head<2>().norm() : d.norm());
    fit.column_scale_.push_back(scale);
  }
  for (int fap : kHeadFaps) fit.estimated_.set(static_cast<size_t>(fap - 1));
  for (size_t l = 0; l < fit.faps_.size(); ++l)
    for (const auto partner : {RightPartner(fit.faps_[l]), OuterPartner(fit.faps_[l])}) {
      if (!partner) continue;
      const auto r = std::find(fit.faps_.begin(), fit.faps_.end(), *partner);
      if (r != fit.faps_.end()) fit.pairs_.push_back({static_cast<int>(l), static_cast<int>(r - fit.faps_.begin())});
    }
  fit.v_ = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(fit.faps_.size()));
  return fit;
}

ModelFit::Solver& ModelFit::SolverFor(const Subset& subset) {
  auto& slot = solvers_[subset];
  if (slot) return *slot;
  auto solver = std::make_unique<Solver>();
  for (size_t i = 0; i < points_.size(); ++i)
    if (subset[i / 64] >> (i % 64) & 1) solver->points.push_back(static_cast<int>(i));
  const int d = dims_, np = pose_params_, m = static_cast<int>(faps_.size());
  const auto rows = static_cast<Eigen::Index>(d * solver->points.size());
  Eigen::MatrixXd j = Eigen::MatrixXd::Zero(rows, np + m);
  const size_t n = points_.size();
  for (size_t k = 0; k < solver->points.size(); ++k) {
    const auto i = static_cast<size_t>(solver->points[k]);
    const Eigen::Vector3d y = neutral_[i] - center_;
    // d(w x y)/dw, translation, log-scale.
    Eigen::Matrix3d rot;
    rot << 0, y.z(), -y.y(), -y.z(), 0, y.x(), y.y(), -y.x(), 0;
    for (int a = 0; a < d; ++a) {
      const auto row = static_cast<Eigen::Index>(d * k + static_cast<size_t>(a));
      j.block(row, 0, 1, 3) = rot.row(a);
      j(row, 3 + a) = 1;
      j(row, np - 1) = y(a);
      for (int c = 0; c < m; ++c) j(row, np + c) = jacobian_[static_cast<size_t>(c) * n + i](a);
    }
  }
  const double lambda = std::pow(noise_ / kFitPriorStddev, 2);
  solver->lambda = lambda;
  solver->precision = lambda * Eigen::MatrixXd::Identity(m, m);
  for (size_t k = 0; k < pairs_.size() && k < pair_stddev_.size(); ++k) {
    const auto [l, r] = pairs_[k];
    const double symmetry = std::pow(noise_ / pair_stddev_[k], 2);
    solver->precision(l, l) += symmetry;
    solver->precision(r, r) += symmetry;
    solver->precision(l, r) -= symmetry;
    solver->precision(r, l) -= symmetry;
  }
  Eigen::MatrixXd h = j.transpose() * j;
  Eigen::MatrixXd ridge = Eigen::MatrixXd::Zero(np + m, m);
  for (int c = 0; c < np; ++c) h(c, c) += lambda;
  h.bottomRightCorner(m, m) += solver->precision;
  ridge.bottomRows(m) = solver->precision;
  const Eigen::LDLT<Eigen::MatrixXd> ldlt(h);
  solver->gain = ldlt.solve(j.transpose());
  solver->prior = ldlt.solve(ridge);
  if (d == 3) solver->j = std::move(j);
  slot = std::move(solver);
  return *slot;
}

// The Jacobian of the image-plane residuals at the current pose (the FAP columns are the
// neutral pose's, turned and scaled with the head), and its regularised normal equations.
Eigen::MatrixXd ModelFit::ImageJacobianAtPose(const Solver& solver, const std::vector<Eigen::Vector3d>& y) const {
  const int np = pose_params_, m = static_cast<int>(faps_.size());
  const size_t n = points_.size();
  Eigen::MatrixXd j = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(2 * solver.points.size()), np + m);
  const Eigen::Matrix3d sr = scale_ * rotation_;
  for (size_t k = 0; k < solver.points.size(); ++k) {
    const auto i = static_cast<size_t>(solver.points[k]);
    const Eigen::Vector3d yc = y[i] - center_;
    Eigen::Matrix3d cross;
    cross << 0, -yc.z(), yc.y(), yc.z(), 0, -yc.x(), -yc.y(), yc.x(), 0;
    const Eigen::Matrix3d turn = -sr * cross;
    const Eigen::Vector3d grow = sr * yc;
    for (int a = 0; a < 2; ++a) {
      const auto row = static_cast<Eigen::Index>(2 * k + static_cast<size_t>(a));
      j.block(row, 0, 1, 3) = turn.row(a);
      j(row, 3 + a) = 1;
      j(row, np - 1) = grow(a);
    }
    for (int c = 0; c < m; ++c) {
      const Eigen::Vector3d g = sr * jacobian_[static_cast<size_t>(c) * n + i];
      j(2 * static_cast<Eigen::Index>(k), np + c) = g.x();
      j(2 * static_cast<Eigen::Index>(k) + 1, np + c) = g.y();
    }
  }
  return j;
}

void ModelFit::FactorImageJacobian(const Solver& solver, const Subset& subset, const std::vector<Eigen::Vector3d>& y) {
  const int np = pose_params_, m = static_cast<int>(faps_.size());
  auto f = std::make_unique<ImageJacobian>();
  f->subset = subset;
  f->rotation = rotation_;
  f->scale = scale_;
  f->j = ImageJacobianAtPose(solver, y);
  const double ridge = solver.lambda * scale_ * scale_;
  Eigen::MatrixXd h = Eigen::MatrixXd::Zero(np + m, np + m);
  h.selfadjointView<Eigen::Lower>().rankUpdate(f->j.transpose());
  h = h.selfadjointView<Eigen::Lower>();
  for (int c = 0; c < np; ++c) h(c, c) += ridge;
  h.bottomRightCorner(m, m) += (scale_ * scale_) * solver.precision;
  f->ldlt.compute(h);
  f->fap_selector = Eigen::MatrixXd::Zero(np + m, m);
  for (int c = 0; c < m; ++c) f->fap_selector(np + c, c) = 1;
  image_jacobian_ = std::move(f);
}

void ModelFit::PoseModel(const Solver& solver, std::vector<Eigen::Vector3d>& y) {
  const int m = static_cast<int>(faps_.size());
  render::FapValues values{};
  for (int c = 0; c < m; ++c) values[static_cast<size_t>(faps_[static_cast<size_t>(c)] - 1)] = v_(c);
  deformer_->Pose(values, posed_);
  for (int i : solver.points) {
    const auto k = static_cast<size_t>(i);
    y[k] = neutral_[k] + (Eigen::Vector3d(posed_[k].x, posed_[k].y, posed_[k].z) - model_rest_[k]);
  }
}

void ModelFit::ColdStart(const std::vector<Eigen::Vector3d>& obs, const Solver& solver) {
  FeaturePointSet observed, neutral_points;
  for (int i : solver.points) {
    const auto k = static_cast<size_t>(i);
    observed.set(points_[k], FromEigen(obs[k]));
    neutral_points.set(points_[k], FromEigen(neutral_[k]));
  }
  // The similarity that best aligns the neutral onto the frame, no expression.
  v_.setZero();
  const auto start = AlignPoints(neutral_points, observed, points_, dims_);
  rotation_ = start ? start->rotation : Eigen::Matrix3d::Identity();
  scale_ = start ? start->scale : 1.0;
  const Eigen::Vector3d shift = start ? start->translation : Eigen::Vector3d::Zero();
  // q = s R p + shift  <=>  q = s R (p - c) + c + t with t = shift - c + s R c.
  translation_ = shift - center_ + scale_ * (rotation_ * center_);
  if (dims_ == 2) translation_.z() = 0;
}

// Gauss-Newton from the current state. In 3-D the observations are turned back into the face's
// frame by the current head pose, where the neutral pose's Jacobian holds and its solver (gain)
// is precomputed. In 2-D the view direction matters, so the Jacobian is that of the current
// pose, factorised anew only when the head has turned (or scaled) noticeably since. A step that
// makes the regularised objective worse is taken back and halved. Returns the objective (sum
// of squared point errors plus the ridge, in observation units).
double ModelFit::Iterate(const std::vector<Eigen::Vector3d>& obs, const Solver& solver, const Subset& subset,
                         bool& converged) {
  const int d = dims_, np = pose_params_, m = static_cast<int>(faps_.size());
  Eigen::VectorXd r(static_cast<Eigen::Index>(d * solver.points.size()));
  std::vector<Eigen::Vector3d> y(points_.size());
  struct State {
    Eigen::Matrix3d rotation;
    Eigen::Vector3d translation;
    double scale;
    Eigen::VectorXd v;
  };
  auto apply = [&](const Eigen::VectorXd& step) {
    Eigen::Vector3d dt = Eigen::Vector3d::Zero();
    for (int a = 0; a < d; ++a) dt(a) = step(3 + a);
    translation_ += d == 2 ? dt : Eigen::Vector3d(scale_ * (rotation_ * dt));
    rotation_ = rotation_ * Exp(step.head<3>());
    scale_ *= std::exp(step(np - 1));
    v_ += step.tail(m);
  };
  converged = false;
  double best = std::numeric_limits<double>::infinity();
  State saved{rotation_, translation_, scale_, v_};
  Eigen::VectorXd last_step;
  int halvings = 0;
  for (int iteration = 0; iteration < kFitMaxIterations; ++iteration) {
    PoseModel(solver, y);
    double objective = scale_ * scale_ * v_.dot(solver.precision * v_);
    for (size_t k = 0; k < solver.points.size(); ++k) {
      const auto i = static_cast<size_t>(solver.points[k]);
      const Eigen::Vector3d pred = scale_ * (rotation_ * (y[i] - center_)) + center_ + translation_;
      Eigen::Vector3d e = obs[i] - pred;
      if (d == 2) e.z() = 0;
      objective += e.squaredNorm();
      if (d == 3) e = rotation_.transpose() * e / scale_;  // into the face's frame
      for (int a = 0; a < d; ++a) r(static_cast<Eigen::Index>(d * k) + a) = e(a);
    }
    if (!(objective <= best) && last_step.size() > 0) {
      rotation_ = saved.rotation;
      translation_ = saved.translation;
      scale_ = saved.scale;
      v_ = saved.v;
      if (halvings == kFitMaxHalvings) {
        // No step along the Gauss-Newton direction improves: the objective is stationary (its
        // remaining slope lies in directions the points hardly constrain).
        converged = true;
        break;
      }
      last_step *= 0.5;
      apply(last_step);
      ++halvings;
      continue;
    }
    halvings = 0;
    const bool stalled = objective >= best - kFitStationary * best;
    best = std::min(best, objective);
    saved = {rotation_, translation_, scale_, v_};
    if (stalled) {
      converged = true;
      break;
    }
    Eigen::VectorXd step;
    if (d == 3) {
      step = solver.gain * r - solver.prior * v_;
    } else {
      if (!image_jacobian_ || image_jacobian_->subset != subset ||
          Eigen::AngleAxisd(image_jacobian_->rotation.transpose() * rotation_).angle() > kRefactorRadians ||
          std::fabs(std::log(scale_ / image_jacobian_->scale)) > kRefactorScale)
        FactorImageJacobian(solver, subset, y);
      const ImageJacobian& f = *image_jacobian_;
      step = f.ldlt.solve(f.j.transpose() * r - (scale_ * scale_) * f.fap_selector * (solver.precision * v_));
    }
    if (!step.allFinite()) break;
    apply(step);
    last_step = step;
    // How far the step moved any point, in pupil distances.
    double moved = (step.head<3>().norm() + std::fabs(step(np - 1))) * radius_ + step.segment(3, d).norm() / scale_;
    for (int c = 0; c < m; ++c) moved = std::max(moved, std::fabs(step(np + c)) * column_scale_[static_cast<size_t>(c)]);
    if (moved < kFitTolerance * model_es_ * 1024) {
      converged = true;
      PoseModel(solver, y);  // the objective of the state after this last, small step
      double after = scale_ * scale_ * v_.dot(solver.precision * v_);
      for (int i : solver.points) {
        const auto k = static_cast<size_t>(i);
        Eigen::Vector3d e = obs[k] - (scale_ * (rotation_ * (y[k] - center_)) + center_ + translation_);
        if (d == 2) e.z() = 0;
        after += e.squaredNorm();
      }
      return after;
    }
  }
  // Stationary, out of iterations, or a step that is not finite: the best state evaluated.
  rotation_ = saved.rotation;
  translation_ = saved.translation;
  scale_ = saved.scale;
  v_ = saved.v;
  return best;
}

namespace {

// The last m rows and columns of (J^T J)^-1: the covariance, per unit noise variance, of an
// unbiased estimate of those parameters. Where J^T J is singular (to the precision of doubles)
// the pseudo-inverse, with rows and columns of infinities for the parameters the null space
// reaches (the points do not determine them; the others they still do).
Eigen::MatrixXd UnitCovariance(const Eigen::MatrixXd& j, int m) {
  const Eigen::Index p = j.cols();
  // Columns scaled to unit length first: the parameters' units differ by orders of magnitude
  // (angles in 1e-5 rad, distances in FAP units), which would otherwise swamp the rank test.
  Eigen::VectorXd norm = j.colwise().norm().transpose();
  for (Eigen::Index c = 0; c < p; ++c) norm(c) = norm(c) > 0 ? 1 / norm(c) : 0.0;
  const Eigen::MatrixXd scaled = j * norm.asDiagonal();
  Eigen::MatrixXd h = Eigen::MatrixXd::Zero(p, p);
  h.selfadjointView<Eigen::Lower>().rankUpdate(scaled.transpose());
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(h.selfadjointView<Eigen::Lower>());
  constexpr double kInf = std::numeric_limits<double>::infinity();
  if (eigen.info() != Eigen::Success) return Eigen::MatrixXd::Constant(m, m, kInf);
  const Eigen::VectorXd& values = eigen.eigenvalues();  // ascending
  const Eigen::MatrixXd vectors = eigen.eigenvectors().bottomRows(m);
  Eigen::Index null = 0;
  while (null < p && !(values(null) > 1e-12 * values(p - 1))) ++null;
  const Eigen::Index rank = p - null;
  const Eigen::VectorXd fap_norm = norm.tail(m);
  Eigen::MatrixXd out = fap_norm.asDiagonal() * vectors.rightCols(rank) * values.tail(rank).cwiseInverse().asDiagonal() *
                        vectors.rightCols(rank).transpose() * fap_norm.asDiagonal();
  for (int c = 0; c < m; ++c)
    if (fap_norm(c) == 0 || (null > 0 && vectors.row(c).head(null).squaredNorm() > 1e-9)) {
      out.row(c).setConstant(kInf);
      out.col(c).setConstant(kInf);
    }
  return out;
}

}  // namespace

// Per unit noise variance (of the points in the face's frame for 3-D, of the observations for
// 2-D): the covariance of an unbiased estimate of the FAP values (model units) at this pose.
Eigen::MatrixXd ModelFit::CovarianceAtPose(Solver& solver, const std::vector<Eigen::Vector3d>& y) const {
  const int m = static_cast<int>(faps_.size());
  if (dims_ == 2) return UnitCovariance(ImageJacobianAtPose(solver, y), m);
  if (!solver.unit_covariance) solver.unit_covariance = UnitCovariance(solver.j, m);
  return *solver.unit_covariance;
}

std::array<double, kNumFaps> ModelFit::BoundOf(Solver& solver, const std::vector<Eigen::Vector3d>& y) {
  const int m = static_cast<int>(faps_.size());
  // The landmark noise in the model's frame; in 3-D the solver's Jacobian is in the face's frame,
  // where the observations are divided by the head's scale.
  const double sigma = bound_noise_ * to_model_.scale / (dims_ == 3 ? scale_ : 1.0);
  const Eigen::VectorXd variance = CovarianceAtPose(solver, y).diagonal();
  std::array<double, kNumFaps> out{};
  for (int c = 0; c < m; ++c) {
    const auto k = static_cast<size_t>(faps_[static_cast<size_t>(c)] - 1);
    out[k] = sigma * std::sqrt(variance(c)) * std::fabs(to_subject_[k]);
  }
  return out;
}

void ModelFit::SampleSymmetry() {
  pair_stddev_.clear();
  pair_sum_sq_.assign(pairs_.size(), 0.0);
  pair_noise_sum_.assign(pairs_.size(), 0.0);
  pair_frames_.assign(pairs_.size(), 0);
  sampling_ = true;
  solvers_.clear();
  image_jacobian_.reset();
}

std::vector<std::pair<int, double>> ModelFit::SymmetryScales() const {
  std::vector<std::pair<int, double>> out;
  for (size_t k = 0; k < pairs_.size() && k < pair_stddev_.size(); ++k)
    out.push_back({faps_[static_cast<size_t>(pairs_[k][0])], pair_stddev_[k]});
  return out;
}

void ModelFit::SetSymmetryFloor(double floor) {
  sampling_ = false;
  pair_stddev_.clear();
  if (floor > 0) {
    for (size_t k = 0; k < pairs_.size(); ++k) {
      double spread = 0;
      if (k < pair_frames_.size() && pair_frames_[k] > 0) {
        // The mean square of the estimated difference, less what the noise explains.
        const auto n = static_cast<double>(pair_frames_[k]);
        spread = std::sqrt(std::max(0.0, pair_sum_sq_[k] / n - noise_ * noise_ * pair_noise_sum_[k] / n));
      }
      pair_stddev_.push_back(std::max(floor, spread));
    }
  }
  solvers_.clear();
  image_jacobian_.reset();
}

void ModelFit::SetNoise(double noise) {
  noise_ = std::max(noise, kFitMinNoise * model_es_ * 1024);
  solvers_.clear();
  image_jacobian_.reset();
}

FitFrame ModelFit::Fit(const FeaturePointSet& frame) {
  const int d = dims_, m = static_cast<int>(faps_.size());
  std::vector<Eigen::Vector3d> obs(points_.size(), Eigen::Vector3d::Zero());
  Subset subset{};
  int present = 0;
  for (size_t i = 0; i < points_.size(); ++i) {
    const auto p = frame.get(points_[i]);
    if (!p) continue;
    subset[i / 64] |= uint64_t{1} << (i % 64);
    ++present;
    obs[i] = to_model_.Apply(ToEigen(*p));
    if (d == 2) obs[i].z() = 0;
  }
  FitFrame out;
  if (present < 4) {
    out.converged = false;
    return out;
  }
  Solver& solver = SolverFor(subset);
  auto healthy = [&] { return v_.allFinite() && rotation_.allFinite() && scale_ > 0 && std::isfinite(scale_); };
  // From the previous frame's solution when there is one; from a rigid alignment when there is
  // none, or when the warm start ends far worse than frames usually do (a local minimum after a
  // fast head turn), keeping the better of the two.
  bool converged = false;
  double objective = std::numeric_limits<double>::infinity();
  const bool warm = have_previous_;
  if (warm) {
    objective = Iterate(obs, solver, subset, converged);
    if (!healthy()) objective = std::numeric_limits<double>::infinity();
  }
  const double per_point = objective / present;
  if (!warm || !(per_point <= kFitRetryFactor * typical_objective_ + 1e-300)) {
    const Eigen::Matrix3d r = rotation_;
    const Eigen::Vector3d t = translation_;
    const double sc = scale_;
    const Eigen::VectorXd v = v_;
    const bool warm_converged = converged;
    ColdStart(obs, solver);
    bool cold_converged = false;
    const double cold = Iterate(obs, solver, subset, cold_converged);
    if (healthy() && cold <= objective) {
      objective = cold;
      converged = cold_converged;
    } else {
      rotation_ = r;
      translation_ = t;
      scale_ = sc;
      v_ = v;
      converged = warm_converged;
    }
  }
  if (!healthy() || !std::isfinite(objective)) {
    have_previous_ = false;
    v_.setZero();
    out.converged = false;
    return out;
  }
  have_previous_ = true;
  const double this_point = objective / present;
  typical_objective_ = typical_objective_ > 0 ? 0.9 * typical_objective_ + 0.1 * this_point : this_point;
  out.converged = converged;
  std::vector<Eigen::Vector3d> y(points_.size());
  PoseModel(solver, y);
  double sum = 0;
  for (int i : solver.points) {
    const auto k = static_cast<size_t>(i);
    Eigen::Vector3d e = obs[k] - (scale_ * (rotation_ * (y[k] - center_)) + center_ + translation_);
    if (d == 2) e.z() = 0;
    sum += e.squaredNorm();
  }
  out.residual = std::sqrt(sum / static_cast<double>(solver.points.size())) / scale_ / model_es_;
  const int dof = d * present - pose_params_ - m;
  if (dof > 0) out.noise_variance = sum / (scale_ * scale_) / dof;
  for (int c = 0; c < m; ++c) {
    const int fap = faps_[static_cast<size_t>(c)];
    out.values[static_cast<size_t>(fap - 1)] = v_(c) * to_subject_[static_cast<size_t>(fap - 1)];
  }
  if (bound_noise_ > 0) out.bound = BoundOf(solver, y);
  if (sampling_ && !pairs_.empty() && converged) {
    // Per unit noise variance in the face's frame (2-D: the observations' noise is the face
    // frame's times the head's scale).
    const Eigen::MatrixXd covariance = CovarianceAtPose(solver, y) * (d == 2 ? scale_ * scale_ : 1.0);
    for (size_t k = 0; k < pairs_.size(); ++k) {
      const auto [l, r] = pairs_[k];
      const double noise = covariance(l, l) + covariance(r, r) - 2 * covariance(l, r);
      if (!std::isfinite(noise)) continue;  // the points do not determine the pair
      pair_sum_sq_[k] += std::pow(v_(l) - v_(r), 2);
      pair_noise_sum_[k] += noise;
      ++pair_frames_[k];
    }
  }
  // Head rotation in the subject's face frame: undo the neutral's alignment onto the model.
  const Eigen::Matrix3d r0 = to_model_.rotation;
  const HeadAngles angles = AnglesOf(r0.transpose() * rotation_ * r0);
  const double head[3] = {angles.pitch, angles.yaw, angles.roll};
  for (int k = 0; k < 3; ++k) {
    const int fap = kHeadFaps[k];
    out.values[static_cast<size_t>(fap - 1)] = head[k] / (FapUnits::kAngleUnit * Fap(fap).sign);
  }
  return out;
}

}  // namespace fba::analysis::detail
