// SPDX-License-Identifier: Apache-2.0
#include "pawprint/calibration/intrinsics_fit.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace pawprint::calibration {

IntrinsicsFit fit_intrinsics(const std::vector<IntrinsicsObservation>& observations) {
  std::vector<Eigen::Vector2d> normalised;  // x/z, y/z in the camera frame
  std::vector<Eigen::Vector2d> pixels;
  for (const IntrinsicsObservation& o : observations) {
    const Eigen::Vector3d c = o.camera.axes.transpose() * (o.point_m - o.camera.position_m);
    if (c.z() <= 1e-6) continue;
    normalised.emplace_back(c.x() / c.z(), c.y() / c.z());
    pixels.push_back(o.pixel_px);
  }
  const auto n = static_cast<Eigen::Index>(pixels.size());
  if (n < 3) {
    throw std::invalid_argument(
        "calibration needs at least 3 observations in front of the "
        "camera, got " +
        std::to_string(n));
  }
  // Two independent problems: u = fx·a + cx, v = fy·b + cy.
  Eigen::MatrixXd au(n, 2), av(n, 2);
  Eigen::VectorXd bu(n), bv(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    au.row(i) << normalised[i].x(), 1.0;
    av.row(i) << normalised[i].y(), 1.0;
    bu(i) = pixels[i].x();
    bv(i) = pixels[i].y();
  }
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qu(au), qv(av);
  if (qu.rank() < 2 || qv.rank() < 2) {
    throw std::invalid_argument("calibration observations all lie on one image row or column");
  }
  const Eigen::Vector2d su = qu.solve(bu), sv = qv.solve(bv);
  IntrinsicsFit fit;
  fit.fx_px = su(0);
  fit.cx_px = su(1);
  fit.fy_px = sv(0);
  fit.cy_px = sv(1);
  fit.used = static_cast<int>(n);
  double sum2 = 0.0;
  for (Eigen::Index i = 0; i < n; ++i) {
    const Eigen::Vector2d r(au.row(i).dot(su) - bu(i), av.row(i).dot(sv) - bv(i));
    sum2 += r.squaredNorm();
    fit.max_reprojection_px = std::max(fit.max_reprojection_px, r.norm());
  }
  fit.rms_reprojection_px = std::sqrt(sum2 / static_cast<double>(n));
  return fit;
}

}  // namespace pawprint::calibration
