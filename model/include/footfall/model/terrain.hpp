// Height-field terrains for the plant: ground height h(x, y) and its upward unit normal.
//
// Every terrain is an immutable value after construction: all queries are const, pure and
// thread-safe (no caches, no global state). Heights are in metres in the World frame W
// (z up); (x, y) are World coordinates. No Simbody here: the contact force element
// (contact.hpp) is the only consumer that talks to Simbody.
//
// Kinds: flat, step (up or down at x = x_edge, smoothed), axis-aligned blocks on a base,
// plane slope, seeded random rough ground, and composites (sum of terrains, e.g. rough + step).
// A TerrainSpec (plain parameters) builds any of them through make_terrain(), so a scenario file
// can describe the ground. Bad parameters throw std::invalid_argument naming the parameter.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <string_view>
#include <variant>
#include <vector>

namespace footfall::model {

// Height and gradient at one (x, y), returned together because rough terrain shares the work.
struct TerrainSample {
  double height = 0.0;                                 // h [m]
  Eigen::Vector2d gradient = Eigen::Vector2d::Zero();  // (dh/dx, dh/dy) [-]

  // Upward unit normal of the surface z = h(x, y): (-h_x, -h_y, 1) / sqrt(1 + h_x^2 + h_y^2).
  Eigen::Vector3d normal() const;
};

class Terrain {
 public:
  virtual ~Terrain() = default;

  // Ground height h(x, y) [m].
  virtual double height(double x, double y) const = 0;
  // (dh/dx, dh/dy). Where the height is not differentiable (a sharp step or block edge, the
  // crease where two overlapping blocks meet) this returns the one-sided value documented
  // by the kind.
  virtual Eigen::Vector2d gradient(double x, double y) const = 0;
  // Height and gradient in one call (default: both of the above).
  virtual TerrainSample sample(double x, double y) const;

  // Upward unit normal (n_z > 0), derived from gradient() so that every kind, including
  // composites, has a normal consistent with its height.
  Eigen::Vector3d normal(double x, double y) const;
};

// ---------------------------------------------------------------------------------------------
// Parameters of each kind (also the fields of a scenario's terrain section).

struct FlatParams {
  double height = 0.0;  // [m]
};

// h = height_before for x well before x_edge, height_after well after (up if after > before).
// smoothing_width w > 0 replaces the jump by a quintic smoothstep over
// [x_edge - w/2, x_edge + w/2]: height C2 (normal C1, so the contact force has a continuous
// Jacobian for the implicit integrator), peak slope 15/8 * |dh| / w at x_edge, height at
// x_edge the mean of both levels. w = 0 gives a sharp step: h = height_after for x >= x_edge,
// gradient 0 everywhere (the normal is undefined on the edge; the contact force then jumps
// when a foot centre crosses x_edge, which an implicit integrator handles badly).
// Default w = 2 cm, i.e. the edge rounded at the scale of the 2 cm foot sphere.
struct StepParams {
  double x_edge = 0.0;            // [m]
  double height_before = 0.0;     // [m], for x < x_edge
  double height_after = 0.05;     // [m], for x > x_edge
  double smoothing_width = 0.02;  // [m], >= 0
};

// One axis-aligned block: its footprint [x_min, x_max] x [y_min, y_max] and its top height.
struct Block {
  double x_min = 0.0, x_max = 0.0;  // [m]
  double y_min = 0.0, y_max = 0.0;  // [m]
  double top = 0.0;                 // [m], >= the base height
};

// h = max(base_height, tops of the blocks covering (x, y)); blocks only raise the ground.
// edge_width w > 0 rounds each block's edges with the same quintic smoothstep as StepParams,
// centred on the edge (so a block reaches its top w/2 inside its footprint and meets the base
// w/2 outside); every extent must be >= w. Overlaps take the higher block, which leaves a crease
// (continuous height, gradient of the higher block) where two smoothed profiles cross.
// w = 0: sharp edges, footprint closed (edge points belong to the block), gradient 0.
struct BoxesParams {
  double base_height = 0.0;  // [m]
  std::vector<Block> blocks;
  double edge_width = 0.02;  // [m], >= 0
};

// A plane through (0, 0, height_at_origin) with upward normal `normal` (normalized on use,
// n_z > 0 required): h = height_at_origin - (n_x x + n_y y) / n_z.
struct SlopeParams {
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  double height_at_origin = 0.0;  // [m]

  // Ground rising along +x at `angle` [rad] (|angle| < pi/2), i.e. the flat ground rotated by
  // -angle about +y: normal (-sin a, 0, cos a), h = height_at_origin + x tan a.
  static SlopeParams incline_along_x(double angle, double height_at_origin = 0.0);
};

// Random rough ground, deterministic from `seed`: a sum of num_waves cosines
//   h(x, y) = mean_height + amplitude * sqrt(2 / N) * sum_i cos(k_i . (x, y) + phi_i)
// with phases phi_i uniform on [0, 2 pi) and wave vectors k_i a stratified sample (N / 8
// equal-probability bands of |k|, 8 evenly spaced directions per band, see terrain.cpp) of the
// isotropic Gaussian spectrum whose covariance is
//   C(r) = amplitude^2 * exp(-|r|^2 / correlation_length^2)      (1/e at |r| = correlation_length).
// Guaranteed for every seed: C-infinity surface with exact gradient; spatial mean over a large
// area = mean_height and spatial RMS of h - mean_height = amplitude (exact in the large-area
// limit: the waves are distinct); |h - mean_height| <= amplitude * sqrt(2 N). Approximate, as
// checked by tests/model/terrain_test.cpp for N = 64: the realization's own covariance
// amplitude^2 / N * sum_i cos(k_i . r), averaged over directions, is within 0.01 amplitude^2 of
// C(r) at every lag (measured 0.0024); the correlation at a lag of one correlation_length along
// x or y is 1/e +- 0.04 (measured 0.013); RMS slope per axis is sqrt(2) amplitude /
// correlation_length +- 10 % (measured 4 %).
// Bit-identical for a given seed and N on one binary and machine (own generator, no
// implementation-defined std distributions). Cost: N sin/cos pairs per sample.
struct RoughParams {
  double amplitude = 0.01;          // RMS height [m], >= 0
  double correlation_length = 0.2;  // [m], > 0
  std::uint64_t seed = 1;
  int num_waves = 64;        // N, a multiple of 8 in [8, 4096]
  double mean_height = 0.0;  // [m]
};

struct TerrainSpec;

// Sum of the parts' heights (and gradients), e.g. rough + step. At least one part.
struct CompositeParams {
  std::vector<TerrainSpec> parts;
};

// Value-type description of any terrain; make_terrain() builds it.
struct TerrainSpec {
  std::variant<FlatParams, StepParams, BoxesParams, SlopeParams, RoughParams, CompositeParams>
      params = FlatParams{};
};

// "flat", "step", "boxes", "slope", "rough", "composite".
std::string_view terrain_kind_name(const TerrainSpec& spec);

// Builds the terrain described by spec (validating every parameter, recursively for
// composites). Throws std::invalid_argument naming the terrain kind and the parameter.
std::shared_ptr<const Terrain> make_terrain(const TerrainSpec& spec);

// ---------------------------------------------------------------------------------------------
// The kinds. Constructors validate their parameters (std::invalid_argument).

class FlatTerrain final : public Terrain {
 public:
  explicit FlatTerrain(const FlatParams& params = {});
  double height(double x, double y) const override;
  Eigen::Vector2d gradient(double x, double y) const override;

 private:
  double height_;
};

class StepTerrain final : public Terrain {
 public:
  explicit StepTerrain(const StepParams& params);
  double height(double x, double y) const override;
  Eigen::Vector2d gradient(double x, double y) const override;
  const StepParams& params() const { return params_; }

 private:
  StepParams params_;
};

class BoxesTerrain final : public Terrain {
 public:
  explicit BoxesTerrain(BoxesParams params);
  double height(double x, double y) const override;
  Eigen::Vector2d gradient(double x, double y) const override;
  TerrainSample sample(double x, double y) const override;
  const BoxesParams& params() const { return params_; }

 private:
  BoxesParams params_;
};

class SlopeTerrain final : public Terrain {
 public:
  explicit SlopeTerrain(const SlopeParams& params);
  double height(double x, double y) const override;
  Eigen::Vector2d gradient(double x, double y) const override;
  // The plane's unit normal (normalized from the parameters).
  const Eigen::Vector3d& plane_normal() const { return n_; }

 private:
  Eigen::Vector3d n_;
  double height_at_origin_;
};

class RoughTerrain final : public Terrain {
 public:
  explicit RoughTerrain(const RoughParams& params);
  double height(double x, double y) const override;
  Eigen::Vector2d gradient(double x, double y) const override;
  TerrainSample sample(double x, double y) const override;
  const RoughParams& params() const { return params_; }

  // The drawn waves (for tests and diagnostics): wave vectors [rad/m] and phases [rad].
  const std::vector<double>& wave_kx() const { return kx_; }
  const std::vector<double>& wave_ky() const { return ky_; }
  const std::vector<double>& wave_phase() const { return phase_; }

 private:
  static constexpr int kDirectionsPerBand = 8;
  RoughParams params_;
  double scale_;  // amplitude * sqrt(2 / N)
  std::vector<double> kx_, ky_, phase_;
};

class CompositeTerrain final : public Terrain {
 public:
  explicit CompositeTerrain(std::vector<std::shared_ptr<const Terrain>> parts);
  double height(double x, double y) const override;
  Eigen::Vector2d gradient(double x, double y) const override;
  TerrainSample sample(double x, double y) const override;

 private:
  std::vector<std::shared_ptr<const Terrain>> parts_;
};

}  // namespace footfall::model
