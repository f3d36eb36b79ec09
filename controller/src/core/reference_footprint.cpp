#include "lf/core/reference_footprint.h"

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "lf/core/spot_target.h"

namespace lf {
namespace {

// Readings nearer the reference spot than this count for neither side.
constexpr double kSideClearanceMm = 0.5;

std::string sentence(const char* fmt, double a, double b = 0.0) {
  char buf[200];
  std::snprintf(buf, sizeof buf, fmt, a, b);
  return buf;
}

// Each reading's spot relative to the reference's, and the surface's height there relative to
// the reference's (as prerun_tilt.h places them: Z stands still), for the spots within the span.
struct Placed {
  std::vector<double> us, zs;
  std::size_t before = 0, after = 0;  ///< more than kSideClearanceMm before / after the spot
};

Placed place(const std::vector<BackMoveReading>& readings, double reference_distance_mm,
             double reference_spot_mm, double laser_offset_mm, double tilt_deg,
             double half_span_mm) {
  const double tilt = tilt_deg * std::numbers::pi / 180.0;
  const double sin_t = std::sin(tilt), cos_t = std::cos(tilt);
  Placed p;
  for (const auto& r : readings) {
    const double beyond_mm = r.distance_mm - reference_distance_mm;
    const double u = spot_scan_mm(r.scan_mm, beyond_mm, laser_offset_mm, sin_t) - reference_spot_mm;
    if (std::abs(u) > half_span_mm) continue;
    p.us.push_back(u);
    p.zs.push_back(-beyond_mm * cos_t);
    if (u < -kSideClearanceMm) ++p.before;
    if (u > kSideClearanceMm) ++p.after;
  }
  return p;
}

}  // namespace

double footprint_bias_mm(double curvature_per_mm, double slope, double tilt_deg,
                         double spot_radius_mm) {
  const double tilt = tilt_deg * std::numbers::pi / 180.0;
  const double foreshortening = std::cos(tilt) - slope * std::sin(tilt);
  return -curvature_per_mm * spot_radius_mm * spot_radius_mm /
         (8.0 * foreshortening * foreshortening * foreshortening);
}

ReferenceFootprint reference_footprint(const std::vector<BackMoveReading>& readings,
                                       double reference_distance_mm, double reference_spot_mm,
                                       double laser_offset_mm, double tilt_deg,
                                       double spot_radius_mm,
                                       const ReferenceFootprintParams& params) {
  const double cos_t = std::cos(tilt_deg * std::numbers::pi / 180.0);
  const Placed placed = place(readings, reference_distance_mm, reference_spot_mm, laser_offset_mm,
                              tilt_deg, params.half_span_mm);
  const std::vector<double>& us = placed.us;
  const std::vector<double>& zs = placed.zs;
  const std::size_t before = placed.before, after = placed.after;
  ReferenceFootprint out;
  out.readings = us.size();
  if (before < params.min_readings_per_side || after < params.min_readings_per_side) {
    out.rejected = sentence(
        "too few laser readings around the reference spot to see the surface's curvature "
        "(%.0f before it, %.0f after it)",
        static_cast<double>(before), static_cast<double>(after));
    return out;
  }
  const auto n = static_cast<Eigen::Index>(us.size());
  Eigen::MatrixXd design(n, 3);
  Eigen::VectorXd heights(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double u = us[static_cast<std::size_t>(i)];
    design(i, 0) = 1.0;
    design(i, 1) = u;
    design(i, 2) = u * u;
    heights(i) = zs[static_cast<std::size_t>(i)];
  }
  const Eigen::Vector3d c = design.colPivHouseholderQr().solve(heights);
  out.distance_mm = reference_distance_mm - c[0] / cos_t;
  out.slope = c[1];
  out.curvature_per_mm = 2.0 * c[2];
  out.residual_mm = std::sqrt((design * c - heights).squaredNorm() / static_cast<double>(n));
  if (out.residual_mm > params.max_residual_mm) {
    out.rejected = sentence(
        "the laser readings around the reference spot scatter by %.2f mm about a smooth "
        "surface (an edge or print under the spot)",
        out.residual_mm);
    return out;
  }
  const double bias = footprint_bias_mm(out.curvature_per_mm, out.slope, tilt_deg, spot_radius_mm);
  if (std::abs(bias) > params.max_bias_mm) {
    out.rejected = sentence(
        "the surface around the reference spot is curved by %.2f / mm, too tightly to correct "
        "the reading for the spot's size (%.2f mm)",
        out.curvature_per_mm, bias);
    return out;
  }
  out.bias_mm = bias;
  return out;
}

}  // namespace lf
