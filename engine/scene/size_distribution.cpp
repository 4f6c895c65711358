// Particle sizes of a scene (see size_distribution.hpp).
#include "scene/size_distribution.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <sstream>

#include "scene/diameter_moments.hpp"
#include "scene/random.hpp"

namespace packsim {
namespace {

[[noreturn]] void fail(const std::string& key, const std::string& what) {
  throw SceneError("scene: " + key + ": " + what);
}

std::string text(double v) { return format_double(v); }

const char* name_of(SizeDistribution d) {
  switch (d) {
    case SizeDistribution::lognormal: return "lognormal";
    case SizeDistribution::discrete: return "discrete";
    default: return "monosized";
  }
}

// The fractions normalised to sum to one (their sum is checked to be 1 within 1e-6).
std::vector<double> normalised_fractions(const Scene& s) {
  const auto& f = s.discrete_number_fractions;
  const double sum = std::accumulate(f.begin(), f.end(), 0.0);
  std::vector<double> out(f.size());
  for (std::size_t k = 0; k < f.size(); ++k) out[k] = f[k] / sum;
  return out;
}

// ⟨(D/d)^k⟩ of the truncated lognormal: with s = ln σ_g, E[e^{k s z}] over |z| ≤ t is
// e^{k²s²/2} [Φ(t − k s) − Φ(−t − k s)] / [Φ(t) − Φ(−t)].
double lognormal_moment(const Scene& s, double k) {
  const double sg = std::log(s.lognormal_geometric_std), t = s.lognormal_truncation_std;
  const double mass = std::erf(t / std::sqrt(2.0));
  return std::exp(0.5 * k * k * sg * sg) * (normal_cdf(t - k * sg) - normal_cdf(-t - k * sg)) / mass;
}

}  // namespace

double normal_cdf(double x) { return 0.5 * std::erfc(-x / std::sqrt(2.0)); }

double inverse_normal_cdf(double p) {
  // Acklam's rational approximation (relative error 1.2e-9), then one Halley step on
  // Φ(x) − p with erfc: close to double precision over (0, 1).
  static const double a[] = {-3.969683028665376e+01, 2.209460984245205e+02, -2.759285104469687e+02,
                             1.383577518672690e+02, -3.066479806614716e+01, 2.506628277459239e+00};
  static const double b[] = {-5.447609879822406e+01, 1.615858368580409e+02, -1.556989798598866e+02,
                             6.680131188771972e+01, -1.328068155288572e+01};
  static const double c[] = {-7.784894002430293e-03, -3.223964580411365e-01, -2.400758277161838e+00,
                             -2.549732539343734e+00, 4.374664141464968e+00, 2.938163982698783e+00};
  static const double d[] = {7.784695709041462e-03, 3.224671290700398e-01, 2.445134137142996e+00,
                             3.754408661907416e+00};
  constexpr double p_low = 0.02425;
  double x;
  if (p < p_low) {
    const double q = std::sqrt(-2.0 * std::log(p));
    x = (((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
        ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1.0);
  } else if (p <= 1.0 - p_low) {
    const double q = p - 0.5, r = q * q;
    x = (((((a[0] * r + a[1]) * r + a[2]) * r + a[3]) * r + a[4]) * r + a[5]) * q /
        (((((b[0] * r + b[1]) * r + b[2]) * r + b[3]) * r + b[4]) * r + 1.0);
  } else {
    const double q = std::sqrt(-2.0 * std::log1p(-p));
    x = -(((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
        ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1.0);
  }
  const double e = normal_cdf(x) - p;
  const double u = e * std::sqrt(2.0 * M_PI) * std::exp(0.5 * x * x);
  return x - u / (1.0 + 0.5 * x * u);
}

namespace {

// The end of the distribution's support, m: the largest diameter (largest) or the smallest.
// A discrete class of fraction 0 is no part of it (a fraction beyond the list's end counts).
double support_end_m(const Scene& s, bool largest) {
  const double sign = largest ? 1.0 : -1.0;
  switch (s.size_distribution) {
    case SizeDistribution::lognormal:
      return s.diameter_m * std::exp(sign * s.lognormal_truncation_std * std::log(s.lognormal_geometric_std));
    case SizeDistribution::discrete: {
      double r = largest ? 0.0 : INFINITY;
      for (std::size_t k = 0; k < s.discrete_diameter_ratios.size(); ++k)
        if (k >= s.discrete_number_fractions.size() || s.discrete_number_fractions[k] > 0.0)
          r = largest ? std::max(r, s.discrete_diameter_ratios[k]) : std::min(r, s.discrete_diameter_ratios[k]);
      return r * s.diameter_m;
    }
    default: return s.diameter_m;
  }
}

}  // namespace

double smallest_diameter_m(const Scene& s) { return support_end_m(s, false); }
double largest_diameter_m(const Scene& s) { return support_end_m(s, true); }

void check_size_distribution(const Scene& s) {
  const Scene defaults;
  const std::string kind = std::string("particles.size_distribution is ") + name_of(s.size_distribution);
  if (s.size_distribution != SizeDistribution::lognormal) {
    // A width given without the distribution it belongs to would silently run monosized.
    if (s.lognormal_geometric_std != defaults.lognormal_geometric_std)
      fail("particles.lognormal.geometric_std", "given, but " + kind + " (set particles.size_distribution: lognormal)");
    if (s.lognormal_truncation_std != defaults.lognormal_truncation_std)
      fail("particles.lognormal.truncation_std", "given, but " + kind + " (set particles.size_distribution: lognormal)");
  }
  if (s.size_distribution != SizeDistribution::discrete) {
    if (s.discrete_diameter_ratios != defaults.discrete_diameter_ratios)
      fail("particles.discrete.diameter_ratios", "given, but " + kind + " (set particles.size_distribution: discrete)");
    if (s.discrete_number_fractions != defaults.discrete_number_fractions)
      fail("particles.discrete.number_fractions", "given, but " + kind + " (set particles.size_distribution: discrete)");
  }
  if (s.size_distribution == SizeDistribution::discrete) {
    const auto& r = s.discrete_diameter_ratios;
    const auto& f = s.discrete_number_fractions;
    if (r.size() != f.size())
      fail("particles.discrete.number_fractions", std::to_string(f.size()) + " fractions for " +
                                                      std::to_string(r.size()) +
                                                      " diameters in particles.discrete.diameter_ratios");
    for (std::size_t a = 0; a < r.size(); ++a)
      for (std::size_t b = a + 1; b < r.size(); ++b)
        if (r[a] == r[b])
          fail("particles.discrete.diameter_ratios", "the diameter " + text(r[a]) + " d is listed twice");
    const double sum = std::accumulate(f.begin(), f.end(), 0.0);
    if (!(std::fabs(sum - 1.0) <= 1e-6))
      fail("particles.discrete.number_fractions", "the fractions sum to " + text(sum) + ", not 1");
  }
  const double ratio = largest_diameter_m(s) / smallest_diameter_m(s);
  if (ratio > kMaxSizeRatio) {
    const std::string key = s.size_distribution == SizeDistribution::lognormal ? "particles.lognormal.truncation_std"
                                                                               : "particles.discrete.diameter_ratios";
    std::ostringstream m;
    m << "the largest and smallest diameter differ by a factor " << ratio << ", more than the " << kMaxSizeRatio
      << " the neighbour search serves (its cells are sized from the largest sphere)";
    if (s.size_distribution == SizeDistribution::lognormal)
      m << "; the lognormal's sizes span σ_g^(2t): lower particles.lognormal.truncation_std or geometric_std";
    fail(key, m.str());
  }
}

SizeSummary distribution_summary(const Scene& s) {
  SizeSummary out;
  out.min_m = smallest_diameter_m(s);
  out.max_m = largest_diameter_m(s);
  const double d = s.diameter_m;
  if (s.size_distribution == SizeDistribution::lognormal) {
    const double m1 = lognormal_moment(s, 1.0), m2 = lognormal_moment(s, 2.0), m3 = lognormal_moment(s, 3.0);
    out.number_mean_m = d * m1;
    out.median_m = d;
    out.sauter_mean_m = d * m3 / m2;
    out.mean_cube_m3 = d * d * d * m3;
    // Var z of the truncated normal: 1 − 2 t φ(t) / (Φ(t) − Φ(−t)).
    const double t = s.lognormal_truncation_std;
    const double var = 1.0 - 2.0 * t * std::exp(-0.5 * t * t) / std::sqrt(2.0 * M_PI) / std::erf(t / std::sqrt(2.0));
    out.geometric_std = std::exp(std::log(s.lognormal_geometric_std) * std::sqrt(var));
    return out;
  }
  if (s.size_distribution == SizeDistribution::discrete) {
    const std::vector<double> f = normalised_fractions(s);
    const auto& r = s.discrete_diameter_ratios;
    double m1 = 0.0, m2 = 0.0, m3 = 0.0, l1 = 0.0, l2 = 0.0;
    for (std::size_t k = 0; k < r.size(); ++k) {
      m1 += f[k] * r[k];
      m2 += f[k] * r[k] * r[k];
      m3 += f[k] * r[k] * r[k] * r[k];
      l1 += f[k] * std::log(r[k]);
      l2 += f[k] * std::log(r[k]) * std::log(r[k]);
    }
    std::vector<std::size_t> order(r.size());
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return r[a] < r[b]; });
    double cumulative = 0.0;
    for (std::size_t k : order) {
      cumulative += f[k];
      if (cumulative >= 0.5) {
        out.median_m = d * r[k];
        break;
      }
    }
    out.number_mean_m = d * m1;
    out.sauter_mean_m = d * m3 / m2;
    out.mean_cube_m3 = d * d * d * m3;
    out.geometric_std = std::exp(std::sqrt(std::max(0.0, l2 - l1 * l1)));
    return out;
  }
  out.number_mean_m = out.median_m = out.sauter_mean_m = d;
  out.mean_cube_m3 = d * d * d;
  return out;
}

SizeSummary diameters_summary(const std::vector<double>& D) {
  SizeSummary out;
  if (D.empty()) return out;
  std::vector<double> sorted = D;
  std::sort(sorted.begin(), sorted.end());
  const std::size_t n = sorted.size();
  if (sorted.front() == sorted.back()) {  // equal sizes: exact, not a rounded sum
    const double x = sorted.front();
    out.min_m = out.max_m = out.number_mean_m = out.median_m = out.sauter_mean_m = x;
    out.mean_cube_m3 = x * x * x;
    return out;
  }
  const finepack::DiameterMoments m = finepack::diameter_moments(sorted);
  out.min_m = sorted.front();
  out.max_m = sorted.back();
  out.number_mean_m = m.number_mean;
  out.median_m = n % 2 ? sorted[n / 2] : 0.5 * (sorted[n / 2 - 1] + sorted[n / 2]);
  out.sauter_mean_m = m.sauter_mean;
  out.mean_cube_m3 = m.mean_cube;
  out.geometric_std = m.geometric_std;
  return out;
}

std::vector<double> particle_diameters(const Scene& s) {
  check_size_distribution(s);
  const auto n = static_cast<std::size_t>(s.count);
  if (s.size_distribution == SizeDistribution::monosized) return std::vector<double>(n, s.diameter_m);
  std::vector<double> D;
  D.reserve(n);
  if (s.size_distribution == SizeDistribution::discrete) {
    const std::vector<double> f = normalised_fractions(s);
    const std::size_t m = f.size();
    std::vector<std::size_t> count(m);
    std::vector<double> remainder(m);
    std::size_t given = 0;
    for (std::size_t k = 0; k < m; ++k) {
      const double exact = f[k] * static_cast<double>(n);
      count[k] = static_cast<std::size_t>(std::floor(exact));
      remainder[k] = exact - std::floor(exact);
      given += count[k];
    }
    std::vector<std::size_t> order(m);
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return remainder[a] > remainder[b]; });
    for (std::size_t q = 0; given < n; q = (q + 1) % m, ++given) ++count[order[q]];
    for (std::size_t k = 0; k < m; ++k) D.insert(D.end(), count[k], s.discrete_diameter_ratios[k] * s.diameter_m);
  } else {
    std::mt19937_64 rng(s.seed ^ kSizeStreamKey);
    const double sg = std::log(s.lognormal_geometric_std), t = s.lognormal_truncation_std;
    // z = Φ⁻¹(p), p uniform in [Φ(−t), Φ(t)]; the upper half by symmetry (−Φ⁻¹ of the
    // mirrored p), so that both tails keep their precision.
    const double low = normal_cdf(-t), mass = std::erf(t / std::sqrt(2.0));
    for (std::size_t k = 0; k < n; ++k) {
      const double v = uniform01(rng) * mass;
      double z = v < 0.5 * mass ? inverse_normal_cdf(low + v) : -inverse_normal_cdf(low + (mass - v));
      z = std::clamp(z, -t, t);
      D.push_back(s.diameter_m * std::exp(sg * z));
    }
  }
  std::sort(D.begin(), D.end(), std::greater<double>());
  return D;
}

std::string size_distribution_yaml(const Scene& s) {
  const SizeSummary want = distribution_summary(s), got = diameters_summary(particle_diameters(s));
  std::ostringstream o;
  const auto block = [&o](const char* name, const SizeSummary& x) {
    o << "  " << name << ":\n"
      << "    min_m: " << text(x.min_m) << "\n"
      << "    max_m: " << text(x.max_m) << "\n"
      << "    number_mean_m: " << text(x.number_mean_m) << "\n"
      << "    median_m: " << text(x.median_m) << "\n"
      << "    sauter_mean_m: " << text(x.sauter_mean_m) << "\n"
      << "    geometric_std: " << text(x.geometric_std) << "\n";
  };
  o << "size_distribution:\n  kind: " << name_of(s.size_distribution) << "\n"
    << "  size_ratio: " << text(want.max_m / want.min_m) << "\n";
  block("requested", want);
  block("drawn", got);
  o << "  rest_criterion_diameter_m: " << text(smallest_diameter_m(s)) << "\n";
  return o.str();
}

}  // namespace packsim
