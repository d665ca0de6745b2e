#include "footfall/model/terrain.hpp"

#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

namespace footfall::model {
namespace {

[[noreturn]] void fail(std::string_view kind, std::string_view what, double got) {
  std::ostringstream msg;
  msg.precision(17);
  msg << kind << ": " << what << ", got " << got;
  throw std::invalid_argument(msg.str());
}

void require_finite(std::string_view kind, std::string_view name, double v) {
  if (!std::isfinite(v)) fail(kind, std::string(name) + " must be finite", v);
}

void require_non_negative(std::string_view kind, std::string_view name, double v) {
  if (!std::isfinite(v) || v < 0.0) fail(kind, std::string(name) + " must be finite and >= 0", v);
}

// Quintic smoothstep on [0, 1] (clamped outside): value and derivative. Zero first and second
// derivatives at both ends make the blended height C2.
double smoothstep(double xi) {
  if (xi <= 0.0) return 0.0;
  if (xi >= 1.0) return 1.0;
  return xi * xi * xi * (10.0 + xi * (-15.0 + 6.0 * xi));
}
double smoothstep_slope(double xi) {
  if (xi <= 0.0 || xi >= 1.0) return 0.0;
  const double a = xi * (1.0 - xi);
  return 30.0 * a * a;
}

// SplitMix64: a tiny generator fully specified here, so the rough terrain does not depend on
// implementation-defined std:: distributions (bit-identical across standard libraries).
class SplitMix64 {
 public:
  explicit SplitMix64(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
  }
  // Uniform on [0, 1) with 53 random bits.
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

 private:
  std::uint64_t state_;
};

}  // namespace

// ---------------------------------------------------------------------------------------------

Eigen::Vector3d TerrainSample::normal() const {
  const Eigen::Vector3d n(-gradient.x(), -gradient.y(), 1.0);
  return n / n.norm();
}

TerrainSample Terrain::sample(double x, double y) const { return {height(x, y), gradient(x, y)}; }

Eigen::Vector3d Terrain::normal(double x, double y) const {
  TerrainSample s;
  s.gradient = gradient(x, y);
  return s.normal();
}

// ---------------------------------------------------------------------------------------------

FlatTerrain::FlatTerrain(const FlatParams& params) : height_(params.height) {
  require_finite("FlatTerrain", "height", params.height);
}
double FlatTerrain::height(double, double) const { return height_; }
Eigen::Vector2d FlatTerrain::gradient(double, double) const { return Eigen::Vector2d::Zero(); }

// ---------------------------------------------------------------------------------------------

StepTerrain::StepTerrain(const StepParams& params) : params_(params) {
  require_finite("StepTerrain", "x_edge", params.x_edge);
  require_finite("StepTerrain", "height_before", params.height_before);
  require_finite("StepTerrain", "height_after", params.height_after);
  require_non_negative("StepTerrain", "smoothing_width", params.smoothing_width);
}

double StepTerrain::height(double x, double) const {
  const auto& p = params_;
  if (p.smoothing_width == 0.0) return x >= p.x_edge ? p.height_after : p.height_before;
  const double xi = (x - p.x_edge) / p.smoothing_width + 0.5;
  return p.height_before + (p.height_after - p.height_before) * smoothstep(xi);
}

Eigen::Vector2d StepTerrain::gradient(double x, double) const {
  const auto& p = params_;
  if (p.smoothing_width == 0.0) return Eigen::Vector2d::Zero();
  const double xi = (x - p.x_edge) / p.smoothing_width + 0.5;
  return {(p.height_after - p.height_before) * smoothstep_slope(xi) / p.smoothing_width, 0.0};
}

// ---------------------------------------------------------------------------------------------

BoxesTerrain::BoxesTerrain(BoxesParams params) : params_(std::move(params)) {
  constexpr std::string_view kind = "BoxesTerrain";
  require_finite(kind, "base_height", params_.base_height);
  require_non_negative(kind, "edge_width", params_.edge_width);
  const double w = params_.edge_width;
  for (std::size_t i = 0; i < params_.blocks.size(); ++i) {
    const Block& b = params_.blocks[i];
    const std::string at = "blocks[" + std::to_string(i) + "].";
    require_finite(kind, at + "x_min", b.x_min);
    require_finite(kind, at + "x_max", b.x_max);
    require_finite(kind, at + "y_min", b.y_min);
    require_finite(kind, at + "y_max", b.y_max);
    require_finite(kind, at + "top", b.top);
    if (!(b.x_max > b.x_min) || b.x_max - b.x_min < w)
      fail(kind, at + "x_max - x_min must be > 0 and >= edge_width (" + std::to_string(w) + ")",
           b.x_max - b.x_min);
    if (!(b.y_max > b.y_min) || b.y_max - b.y_min < w)
      fail(kind, at + "y_max - y_min must be > 0 and >= edge_width (" + std::to_string(w) + ")",
           b.y_max - b.y_min);
    if (b.top < params_.base_height)
      fail(kind,
           at + "top must be >= base_height (" + std::to_string(params_.base_height) +
               "); blocks only raise the ground",
           b.top);
  }
}

TerrainSample BoxesTerrain::sample(double x, double y) const {
  const double base = params_.base_height;
  const double w = params_.edge_width;
  TerrainSample best{base, Eigen::Vector2d::Zero()};
  for (const Block& b : params_.blocks) {
    if (w == 0.0) {
      if (x >= b.x_min && x <= b.x_max && y >= b.y_min && y <= b.y_max && b.top > best.height)
        best = {b.top, Eigen::Vector2d::Zero()};
      continue;
    }
    const double h = 0.5 * w;
    if (x <= b.x_min - h || x >= b.x_max + h || y <= b.y_min - h || y >= b.y_max + h) continue;
    // Separable plateau: rising edge times falling edge, in x and in y.
    const double ax = (x - b.x_min) / w + 0.5, bx = (b.x_max - x) / w + 0.5;
    const double ay = (y - b.y_min) / w + 0.5, by = (b.y_max - y) / w + 0.5;
    const double px = smoothstep(ax) * smoothstep(bx);
    const double py = smoothstep(ay) * smoothstep(by);
    const double dpx =
        (smoothstep_slope(ax) * smoothstep(bx) - smoothstep(ax) * smoothstep_slope(bx)) / w;
    const double dpy =
        (smoothstep_slope(ay) * smoothstep(by) - smoothstep(ay) * smoothstep_slope(by)) / w;
    const double rise = b.top - base;
    const double hb = base + rise * px * py;
    if (hb > best.height) best = {hb, Eigen::Vector2d(rise * dpx * py, rise * px * dpy)};
  }
  return best;
}

double BoxesTerrain::height(double x, double y) const { return sample(x, y).height; }
Eigen::Vector2d BoxesTerrain::gradient(double x, double y) const { return sample(x, y).gradient; }

// ---------------------------------------------------------------------------------------------

SlopeParams SlopeParams::incline_along_x(double angle, double height_at_origin) {
  if (!std::isfinite(angle) || !(std::abs(angle) < 0.5 * std::numbers::pi))
    fail("SlopeParams::incline_along_x", "angle must be finite with |angle| < pi/2 [rad]", angle);
  SlopeParams p;
  p.normal = Eigen::Vector3d(-std::sin(angle), 0.0, std::cos(angle));
  p.height_at_origin = height_at_origin;
  return p;
}

SlopeTerrain::SlopeTerrain(const SlopeParams& params) : height_at_origin_(params.height_at_origin) {
  constexpr std::string_view kind = "SlopeTerrain";
  require_finite(kind, "height_at_origin", params.height_at_origin);
  for (int i = 0; i < 3; ++i) require_finite(kind, "normal", params.normal[i]);
  const double len = params.normal.norm();
  if (!(len > 0.0)) fail(kind, "normal must be non-zero", len);
  n_ = params.normal / len;
  // A near-vertical plane has an unbounded height field; 1e-3 is about 89.94 degrees.
  if (!(n_.z() > 1e-3)) fail(kind, "normal must point up (normalized n_z > 1e-3)", n_.z());
}

double SlopeTerrain::height(double x, double y) const {
  return height_at_origin_ - (n_.x() * x + n_.y() * y) / n_.z();
}
Eigen::Vector2d SlopeTerrain::gradient(double, double) const {
  return {-n_.x() / n_.z(), -n_.y() / n_.z()};
}

// ---------------------------------------------------------------------------------------------

RoughTerrain::RoughTerrain(const RoughParams& params) : params_(params) {
  constexpr std::string_view kind = "RoughTerrain";
  require_non_negative(kind, "amplitude", params.amplitude);
  require_finite(kind, "mean_height", params.mean_height);
  if (!std::isfinite(params.correlation_length) || !(params.correlation_length > 0.0))
    fail(kind, "correlation_length must be finite and > 0 [m]", params.correlation_length);
  if (params.num_waves < kDirectionsPerBand || params.num_waves > 4096 ||
      params.num_waves % kDirectionsPerBand != 0)
    fail(kind, "num_waves must be a multiple of 8 in [8, 4096]", params.num_waves);

  const int n = params.num_waves;
  scale_ = params.amplitude * std::sqrt(2.0 / n);
  // Per-axis std of the wave-vector density: E[cos(k.r)] = exp(-sigma^2 |r|^2 / 2) must equal
  // exp(-|r|^2 / l^2).
  const double sigma_k = std::sqrt(2.0) / params.correlation_length;
  constexpr double kPi = std::numbers::pi;

  SplitMix64 rng(params.seed);
  // Stratified spectrum: the N waves form N / 8 radial bands (equal-probability bands of |k|)
  // of 8 waves each. Within a band the directions are evenly spaced over [0, pi) with a random
  // rotation, which cancels the direction-dependent part of the covariance up to the 16th
  // angular harmonic (isotropy), and each wave gets its own jittered sub-quantile of |k|.
  kx_.resize(n);
  ky_.resize(n);
  phase_.resize(n);
  const int bands = n / kDirectionsPerBand;
  for (int band = 0; band < bands; ++band) {
    int sub[kDirectionsPerBand];
    for (int j = 0; j < kDirectionsPerBand; ++j) sub[j] = j;
    for (int j = kDirectionsPerBand - 1; j > 0; --j)
      std::swap(sub[j], sub[rng.next() % static_cast<std::uint64_t>(j + 1)]);
    const double rotation = kPi / kDirectionsPerBand * rng.uniform();
    for (int j = 0; j < kDirectionsPerBand; ++j) {
      const int i = band * kDirectionsPerBand + j;
      // Jitter within the central half of each sub-quantile keeps |k| away from 0 (no
      // near-constant wave) and from the far tail.
      const double q = (band * kDirectionsPerBand + sub[j] + 0.25 + 0.5 * rng.uniform()) / n;
      const double k = sigma_k * std::sqrt(-2.0 * std::log1p(-q));  // inverse Rayleigh CDF
      const double theta = rotation + kPi * j / kDirectionsPerBand;
      kx_[i] = k * std::cos(theta);
      ky_[i] = k * std::sin(theta);
      phase_[i] = 2.0 * kPi * rng.uniform();
    }
  }
}

TerrainSample RoughTerrain::sample(double x, double y) const {
  double sum_cos = 0.0, sum_kx_sin = 0.0, sum_ky_sin = 0.0;
  for (std::size_t i = 0; i < kx_.size(); ++i) {
    const double arg = kx_[i] * x + ky_[i] * y + phase_[i];
    const double s = std::sin(arg);
    sum_cos += std::cos(arg);
    sum_kx_sin += kx_[i] * s;
    sum_ky_sin += ky_[i] * s;
  }
  return {params_.mean_height + scale_ * sum_cos,
          Eigen::Vector2d(-scale_ * sum_kx_sin, -scale_ * sum_ky_sin)};
}

double RoughTerrain::height(double x, double y) const {
  double sum_cos = 0.0;
  for (std::size_t i = 0; i < kx_.size(); ++i)
    sum_cos += std::cos(kx_[i] * x + ky_[i] * y + phase_[i]);
  return params_.mean_height + scale_ * sum_cos;
}

Eigen::Vector2d RoughTerrain::gradient(double x, double y) const { return sample(x, y).gradient; }

// ---------------------------------------------------------------------------------------------

CompositeTerrain::CompositeTerrain(std::vector<std::shared_ptr<const Terrain>> parts)
    : parts_(std::move(parts)) {
  if (parts_.empty()) fail("CompositeTerrain", "parts must not be empty (size)", 0.0);
  for (std::size_t i = 0; i < parts_.size(); ++i)
    if (!parts_[i])
      fail("CompositeTerrain", "parts[" + std::to_string(i) + "] must not be null (index)",
           static_cast<double>(i));
}

TerrainSample CompositeTerrain::sample(double x, double y) const {
  TerrainSample sum;
  for (const auto& part : parts_) {
    const TerrainSample s = part->sample(x, y);
    sum.height += s.height;
    sum.gradient += s.gradient;
  }
  return sum;
}

double CompositeTerrain::height(double x, double y) const {
  double h = 0.0;
  for (const auto& part : parts_) h += part->height(x, y);
  return h;
}

Eigen::Vector2d CompositeTerrain::gradient(double x, double y) const {
  Eigen::Vector2d g = Eigen::Vector2d::Zero();
  for (const auto& part : parts_) g += part->gradient(x, y);
  return g;
}

// ---------------------------------------------------------------------------------------------

namespace {
struct KindName {
  std::string_view operator()(const FlatParams&) const { return "flat"; }
  std::string_view operator()(const StepParams&) const { return "step"; }
  std::string_view operator()(const BoxesParams&) const { return "boxes"; }
  std::string_view operator()(const SlopeParams&) const { return "slope"; }
  std::string_view operator()(const RoughParams&) const { return "rough"; }
  std::string_view operator()(const CompositeParams&) const { return "composite"; }
};

struct Builder {
  std::shared_ptr<const Terrain> operator()(const FlatParams& p) const {
    return std::make_shared<FlatTerrain>(p);
  }
  std::shared_ptr<const Terrain> operator()(const StepParams& p) const {
    return std::make_shared<StepTerrain>(p);
  }
  std::shared_ptr<const Terrain> operator()(const BoxesParams& p) const {
    return std::make_shared<BoxesTerrain>(p);
  }
  std::shared_ptr<const Terrain> operator()(const SlopeParams& p) const {
    return std::make_shared<SlopeTerrain>(p);
  }
  std::shared_ptr<const Terrain> operator()(const RoughParams& p) const {
    return std::make_shared<RoughTerrain>(p);
  }
  std::shared_ptr<const Terrain> operator()(const CompositeParams& p) const {
    std::vector<std::shared_ptr<const Terrain>> parts;
    parts.reserve(p.parts.size());
    for (std::size_t i = 0; i < p.parts.size(); ++i) {
      try {
        parts.push_back(make_terrain(p.parts[i]));
      } catch (const std::invalid_argument& e) {
        throw std::invalid_argument("CompositeTerrain: parts[" + std::to_string(i) +
                                    "]: " + e.what());
      }
    }
    return std::make_shared<CompositeTerrain>(std::move(parts));
  }
};
}  // namespace

std::string_view terrain_kind_name(const TerrainSpec& spec) {
  return std::visit(KindName{}, spec.params);
}

std::shared_ptr<const Terrain> make_terrain(const TerrainSpec& spec) {
  return std::visit(Builder{}, spec.params);
}

}  // namespace footfall::model
