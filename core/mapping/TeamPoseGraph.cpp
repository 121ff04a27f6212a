#include "core/mapping/TeamPoseGraph.h"

#include <ceres/ceres.h>

#include <chrono>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

namespace ghostlab {

const char* toString(ConstraintKind k) {
  switch (k) {
    case ConstraintKind::Odometry: return "odometry";
    case ConstraintKind::Sighting: return "sighting";
    case ConstraintKind::Mutual: return "mutual";
    case ConstraintKind::ScanMatch: return "scan_match";
    case ConstraintKind::LoopClosure: return "loop_closure";
  }
  return "?";
}

Eigen::Matrix2d sightingInformation(double range, double bearing, double rangeSigma, double bearingSigma) {
  const double c = std::cos(bearing), s = std::sin(bearing);
  Eigen::Matrix2d rot;
  rot << c, -s, s, c;
  const double tangential = std::max(range * bearingSigma, 1e-6);
  const Eigen::Matrix2d cov =
      rot * Eigen::Vector2d(rangeSigma * rangeSigma, tangential * tangential).asDiagonal() * rot.transpose();
  return cov.inverse();
}

namespace {

template <typename T>
T wrap(const T& a) {
  using std::floor;
  const T twoPi = T(2.0 * M_PI);
  return a - twoPi * floor((a + T(M_PI)) / twoPi);
}

/// Upper-triangular W with W^T W = information: whitened residual = W * error.
Eigen::Matrix3d sqrtInformation(const Eigen::Matrix3d& info) {
  const Eigen::Matrix3d sym = 0.5 * (info + info.transpose());
  Eigen::LLT<Eigen::Matrix3d> llt(sym);
  if (llt.info() != Eigen::Success) throw std::invalid_argument("constraint information is not positive definite");
  return llt.matrixU();
}
Eigen::Matrix2d sqrtInformation2(const Eigen::Matrix2d& info) {
  const Eigen::Matrix2d sym = 0.5 * (info + info.transpose());
  Eigen::LLT<Eigen::Matrix2d> llt(sym);
  if (llt.info() != Eigen::Success) throw std::invalid_argument("sighting information is not positive definite");
  return llt.matrixU();
}

/// Where pose b's position lies in pose a's frame (poses as x, y, heading).
template <typename T>
void positionInFrameOf(const T* a, const T* b, T out[2]) {
  using std::cos;
  using std::sin;
  const T c = cos(a[2]), s = sin(a[2]);
  const T dx = b[0] - a[0], dy = b[1] - a[1];
  out[0] = c * dx + s * dy;
  out[1] = -s * dx + c * dy;
}

/// b in a's frame against the measured increment.
struct BetweenCost {
  Pose2 z;
  Eigen::Matrix3d w;
  template <typename T>
  bool operator()(const T* a, const T* b, T* r) const {
    T p[2];
    positionInFrameOf(a, b, p);
    const T e[3] = {p[0] - T(z.x), p[1] - T(z.y), wrap(b[2] - a[2] - T(z.theta))};
    for (int i = 0; i < 3; ++i) r[i] = T(w(i, 0)) * e[0] + T(w(i, 1)) * e[1] + T(w(i, 2)) * e[2];
    return true;
  }
};

/// a's pose against an absolute measurement.
struct PriorCost {
  Pose2 z;
  Eigen::Matrix3d w;
  template <typename T>
  bool operator()(const T* a, T* r) const {
    const T e[3] = {a[0] - T(z.x), a[1] - T(z.y), wrap(a[2] - T(z.theta))};
    for (int i = 0; i < 3; ++i) r[i] = T(w(i, 0)) * e[0] + T(w(i, 1)) * e[1] + T(w(i, 2)) * e[2];
    return true;
  }
};

/// b's body centre seen from a.
struct SightingCost {
  Eigen::Vector2d z;
  Eigen::Matrix2d w;
  template <typename T>
  bool operator()(const T* a, const T* b, T* r) const {
    T p[2];
    positionInFrameOf(a, b, p);
    const T e[2] = {p[0] - T(z.x()), p[1] - T(z.y())};
    for (int i = 0; i < 2; ++i) r[i] = T(w(i, 0)) * e[0] + T(w(i, 1)) * e[1];
    return true;
  }
};

}  // namespace

GraphSolveResult solve(const TeamPoseGraph& g, const GraphSolveOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  const std::size_t n = g.poses.size();
  if (g.fixed.size() != n) throw std::invalid_argument("pose graph: one fixed flag per node");
  GraphSolveResult out;
  out.poses = g.poses;
  out.residual.assign(g.constraints.size(), 0.0);
  out.weight.assign(g.constraints.size(), 0.0);
  if (n == 0) return out;

  std::vector<double> x(3 * n);
  for (std::size_t i = 0; i < n; ++i) {
    x[3 * i] = g.poses[i].x;
    x[3 * i + 1] = g.poses[i].y;
    x[3 * i + 2] = g.poses[i].theta;
  }
  ceres::Problem::Options po;
  po.loss_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  ceres::Problem problem(po);
  ceres::CauchyLoss cauchy(o.robustScale);
  std::vector<bool> used(n, false);
  std::vector<ceres::ResidualBlockId> blocks(g.constraints.size(), nullptr);
  for (std::size_t k = 0; k < g.constraints.size(); ++k) {
    const PoseConstraint& c = g.constraints[k];
    if (c.a >= n || c.b >= n)
      throw std::invalid_argument("pose graph: constraint " + std::to_string(k) + " names a node out of range");
    if (!c.enabled) continue;
    ceres::LossFunction* loss = o.robust && c.kind != ConstraintKind::Odometry ? &cauchy : nullptr;
    double* pa = &x[3 * c.a];
    used[c.a] = true;
    switch (c.kind) {
      case ConstraintKind::Odometry:
      case ConstraintKind::LoopClosure:
        blocks[k] = problem.AddResidualBlock(new ceres::AutoDiffCostFunction<BetweenCost, 3, 3, 3>(
                                                 new BetweenCost{c.relative, sqrtInformation(c.information)}),
                                             loss, pa, &x[3 * c.b]);
        used[c.b] = true;
        break;
      case ConstraintKind::Sighting:
      case ConstraintKind::Mutual:
        blocks[k] = problem.AddResidualBlock(
            new ceres::AutoDiffCostFunction<SightingCost, 2, 3, 3>(
                new SightingCost{c.seen, sqrtInformation2(c.information.topLeftCorner<2, 2>())}),
            loss, pa, &x[3 * c.b]);
        used[c.b] = true;
        break;
      case ConstraintKind::ScanMatch:
        if (c.b != c.a) {  // a scan matched on one other scan: relative
          blocks[k] = problem.AddResidualBlock(new ceres::AutoDiffCostFunction<BetweenCost, 3, 3, 3>(
                                                   new BetweenCost{c.relative, sqrtInformation(c.information)}),
                                               loss, pa, &x[3 * c.b]);
          used[c.b] = true;
          break;
        }
        blocks[k] = problem.AddResidualBlock(new ceres::AutoDiffCostFunction<PriorCost, 3, 3>(
                                                 new PriorCost{c.relative, sqrtInformation(c.information)}),
                                             loss, pa);
        break;
    }
  }
  bool anyFixed = false;
  for (std::size_t i = 0; i < n; ++i)
    if (g.fixed[i] && used[i]) {
      problem.SetParameterBlockConstant(&x[3 * i]);
      anyFixed = true;
    }
  if (!anyFixed) {
    for (std::size_t i = 0; i < n; ++i)
      if (used[i]) {
        problem.SetParameterBlockConstant(&x[3 * i]);
        break;
      }
  }
  if (problem.NumResidualBlocks() > 0) {
    ceres::Solver::Options so;
    so.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
    so.max_num_iterations = o.maxIterations;
    so.num_threads = std::max(1, o.threads);
    so.logging_type = ceres::SILENT;
    so.minimizer_progress_to_stdout = false;
    so.function_tolerance = 1e-10;
    so.parameter_tolerance = 1e-10;
    ceres::Solver::Summary summary;
    ceres::Solve(so, &problem, &summary);
    out.initialCost = summary.initial_cost;
    out.finalCost = summary.final_cost;
    out.iterations = int(summary.iterations.size());
    out.converged = summary.termination_type == ceres::CONVERGENCE;
    for (std::size_t k = 0; k < g.constraints.size(); ++k) {
      if (!blocks[k]) continue;
      double cost = 0;
      problem.EvaluateResidualBlock(blocks[k], /*apply_loss_function=*/false, &cost, nullptr, nullptr);
      const double s = 2 * cost;  // squared whitened norm
      out.residual[k] = std::sqrt(s);
      const bool robust = o.robust && g.constraints[k].kind != ConstraintKind::Odometry;
      out.weight[k] = robust ? 1.0 / (1.0 + s / (o.robustScale * o.robustScale)) : 1.0;
    }
  }
  for (std::size_t i = 0; i < n; ++i)
    out.poses[i] = {x[3 * i], x[3 * i + 1], Pose2::wrapAngle(x[3 * i + 2])};
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace ghostlab
