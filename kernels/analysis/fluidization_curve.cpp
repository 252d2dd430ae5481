#include "kernels/analysis/fluidization_curve.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <sstream>
#include <cmath>
#include <limits>

namespace fluidize {

namespace {

struct Moments {
  double mean = 0, standard_deviation = 0;
};

Moments moments_of(const std::vector<double>& v) {
  Moments m;
  if (v.empty()) return m;
  for (double x : v) m.mean += x;
  m.mean /= v.size();
  double sum = 0;
  for (double x : v) sum += (x - m.mean) * (x - m.mean);
  m.standard_deviation = v.size() > 1 ? std::sqrt(sum / (v.size() - 1)) : 0;
  return m;
}

// A batch mean of fewer samples makes the standard error itself too uncertain: with two or three
// per batch the test passed on a bed still falling.
constexpr int min_batch_samples = 4;

// The moments of the samples in [begin, end) (or [begin, end] with `closed`) and their
// batch-means standard error; false (the moments still set) when a batch has fewer than
// min_batch_samples.
bool window_statistics(const std::vector<double>& t, const std::vector<double>& x, double begin, double end,
                       bool closed, int batches, Moments& all, double& standard_error, int& samples) {
  std::vector<double> values;
  std::vector<std::vector<double>> batch(batches);
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i] < begin || t[i] > end || (t[i] == end && !closed)) continue;
    values.push_back(x[i]);
    const int b = std::min(batches - 1, static_cast<int>((t[i] - begin) / (end - begin) * batches));
    batch[b].push_back(x[i]);
  }
  all = moments_of(values);
  samples = static_cast<int>(values.size());
  std::vector<double> means;
  for (const auto& b : batch) {
    if (static_cast<int>(b.size()) < min_batch_samples) return false;
    means.push_back(moments_of(b).mean);
  }
  standard_error = moments_of(means).standard_deviation / std::sqrt(static_cast<double>(batches));
  return true;
}

// The positive U with a U + b U^2 = y (a > 0).
double branch_velocity(double a, double b, double y) {
  const double discriminant = a * a + 4 * b * y;
  if (b == 0) return y / a;
  if (discriminant < 0) return std::numeric_limits<double>::quiet_NaN();
  return 2 * y / (a + std::sqrt(discriminant));
}

// Least squares y = a U (+ b U^2) through the origin over the first k points.
void fit_fixed_bed(const std::vector<CurvePoint>& p, const std::vector<double>& y, std::size_t k, double& a,
                   double& b) {
  if (k >= 3) {
    Eigen::MatrixXd m(k, 2);
    Eigen::VectorXd r(k);
    for (std::size_t i = 0; i < k; ++i) m(i, 0) = p[i].velocity, m(i, 1) = p[i].velocity * p[i].velocity, r(i) = y[i];
    const Eigen::Vector2d c = m.colPivHouseholderQr().solve(r);
    a = c(0), b = c(1);
  } else {
    double uu = 0, uy = 0;
    for (std::size_t i = 0; i < k; ++i) uu += p[i].velocity * p[i].velocity, uy += p[i].velocity * y[i];
    a = uy / uu, b = 0;
  }
}

// The least-squares slope of the points from k on [1/(m/s)].
double plateau_slope(const std::vector<CurvePoint>& p, const std::vector<double>& y, std::size_t k) {
  double mu = 0, my = 0;
  const double n = static_cast<double>(p.size() - k);
  for (std::size_t i = k; i < p.size(); ++i) mu += p[i].velocity / n, my += y[i] / n;
  double uu = 0, uy = 0;
  for (std::size_t i = k; i < p.size(); ++i) {
    uu += (p[i].velocity - mu) * (p[i].velocity - mu);
    uy += (p[i].velocity - mu) * (y[i] - my);
  }
  return uy / uu;
}

// A plateau rises at most this share of the fixed-bed branch's slope at U_mf.
constexpr double flat_share = 0.25;

void sort_by_velocity(std::vector<CurvePoint>& points) {
  std::sort(points.begin(), points.end(),
            [](const CurvePoint& l, const CurvePoint& r) { return l.velocity < r.velocity; });
}

}  // namespace

SteadyWindow steady_window(const std::vector<double>& t, const std::vector<double>& x, const SteadyCriterion& c) {
  SteadyWindow w;
  if (t.size() != x.size() || t.empty() || !(c.window > 0) || c.batches < 2) {
    w.note = "no series, or no window";
    return w;
  }
  const double end = t.back();
  const double middle = t.back() - c.window, begin = middle - c.window;
  // The statistics are over the last window whatever the verdict; the verdict needs two windows.
  Moments first, second;
  double se1 = 0, se2 = 0;
  int n1 = 0, n2 = 0;
  const bool last_batched = window_statistics(t, x, std::max(middle, t.front()), end, true, c.batches, second, se2, n2);
  const bool first_batched = window_statistics(t, x, begin, middle, false, c.batches, first, se1, n1);
  const bool batched = last_batched && first_batched;
  w.begin = std::max(middle, t.front());
  w.end = end;
  w.mean = second.mean;
  w.standard_deviation = second.standard_deviation;
  w.earlier_mean = first.mean;
  w.samples = n2;
  if (t.front() > begin) {
    w.note = "the series is shorter than two windows";
    return w;
  }
  if (!batched) {
    w.note = "too few samples for the batches";
    return w;
  }
  w.difference_bound = c.z * std::sqrt(se1 * se1 + se2 * se2);
  const double difference = std::abs(second.mean - first.mean);
  w.steady = difference <= w.difference_bound || difference <= c.absolute_tolerance;
  return w;
}

MinimumFluidization minimum_fluidization(std::vector<CurvePoint> points, double weight_per_area,
                                         double weight_level) {
  MinimumFluidization out;
  if (points.size() < 2 || !(weight_per_area > 0)) {
    out.note = "needs two points or more and a positive weight per area";
    return out;
  }
  sort_by_velocity(points);
  std::vector<double> y;
  for (const CurvePoint& p : points) y.push_back(p.pressure_drop / weight_per_area);

  double best = std::numeric_limits<double>::infinity();
  for (std::size_t k = 1; k + 2 <= points.size(); ++k) {  // first k fixed bed, the rest (two or more) plateau
    double a = 0, b = 0;
    fit_fixed_bed(points, y, k, a, b);
    if (!(a > 0)) continue;
    double plateau = 0;
    for (std::size_t i = k; i < points.size(); ++i) plateau += y[i];
    plateau /= points.size() - k;
    const double u = branch_velocity(a, b, plateau);
    if (!(u >= points[k - 1].velocity && u <= points[k].velocity)) continue;
    if (!(plateau_slope(points, y, k) < flat_share * (a + 2 * b * u))) continue;
    double residual = 0;
    for (std::size_t i = 0; i < points.size(); ++i) {
      const double model = i < k ? a * points[i].velocity + b * points[i].velocity * points[i].velocity : plateau;
      residual += (y[i] - model) * (y[i] - model);
    }
    if (residual >= best) continue;
    best = residual;
    out.found = true;
    out.velocity = u;
    out.bracket_low = points[k - 1].velocity;
    out.bracket_high = points[k].velocity;
    out.plateau = plateau;
    out.fixed_bed_linear = a;
    out.fixed_bed_quadratic = b;
  }
  if (!out.found)
    out.note = "no split into a rising fixed-bed branch and a flat plateau of two points or more meets between its points";

  for (std::size_t i = 0; i < points.size(); ++i) {
    if (y[i] < weight_level) continue;
    out.reaches_weight = true;
    if (i == 0) {
      out.weight_velocity = points[0].velocity;
    } else {
      const double f = (weight_level - y[i - 1]) / (y[i] - y[i - 1]);
      out.weight_velocity = points[i - 1].velocity + f * (points[i].velocity - points[i - 1].velocity);
    }
    break;
  }
  return out;
}

MinimumBubbling threshold_onset(std::vector<OnsetSample> samples, double threshold) {
  MinimumBubbling out;
  std::sort(samples.begin(), samples.end(),
            [](const OnsetSample& a, const OnsetSample& b) { return a.velocity < b.velocity; });
  if (samples.empty() || samples.back().value < threshold) {
    out.note = samples.empty() ? "no points" : "the highest point is below the threshold";
    return out;
  }
  std::size_t first = samples.size() - 1;  // the onset: every point from it on is at or above
  while (first > 0 && samples[first - 1].value >= threshold) --first;
  out.found = true;
  const OnsetSample& above = samples[first];
  if (first == 0) {
    out.velocity = out.bracket_low = out.bracket_high = above.velocity;
    out.note = "the lowest point is already above the threshold";
    return out;
  }
  const OnsetSample& below = samples[first - 1];
  out.velocity = below.velocity + (threshold - below.value) / (above.value - below.value) *
                                      (above.velocity - below.velocity);
  out.bracket_low = below.velocity;
  out.bracket_high = above.velocity;
  for (std::size_t i = 0; i + 1 < first; ++i)
    if (samples[i].value >= threshold) {
      std::ostringstream note;
      note << "a lone point at " << samples[i].velocity << " m/s crosses the threshold below the onset";
      out.note = note.str();
      break;
    }
  return out;
}

MinimumBubbling minimum_bubbling(std::vector<CurvePoint> points, double threshold) {
  std::vector<OnsetSample> samples;
  for (const CurvePoint& p : points) samples.push_back({p.velocity, relative_fluctuation(p)});
  return threshold_onset(samples, threshold);
}

PowerLawFit fit_power_law_umf(const std::vector<UmfSample>& samples) {
  PowerLawFit fit;
  const int n = static_cast<int>(samples.size());
  if (n < 5) {
    fit.note = "needs five U_mf values or more";
    return fit;
  }
  Eigen::MatrixXd m(n, 4);
  Eigen::VectorXd r(n);
  for (int i = 0; i < n; ++i) {
    const UmfSample& s = samples[i];
    m(i, 0) = 1, m(i, 1) = std::log(s.porosity), m(i, 2) = std::log(s.aspect_ratio), m(i, 3) = std::log(s.diameter);
    r(i) = std::log(s.umf * (1 - s.porosity) * s.viscosity / (s.density_difference * s.gravity));
  }
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(m);
  if (qr.rank() < 4) {
    fit.note = "too little spread in porosity, aspect ratio or diameter to fit their exponents";
    return fit;
  }
  const Eigen::Vector4d c = qr.solve(r);
  fit.found = true;
  fit.constant = std::exp(-c(0));
  fit.porosity_exponent = c(1);
  fit.aspect_exponent = c(2);
  fit.diameter_exponent = c(3);
  fit.rms_log_residual = std::sqrt((m * c - r).squaredNorm() / n);
  return fit;
}

}  // namespace fluidize
